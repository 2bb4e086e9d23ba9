// Force component `squat` for hull models without heave/pitch hydrodynamics (the MMG ships): a
// heave force and pitch moment whose equilibrium with the hydrostatic restoring reproduces the
// Tuck / Huuska squat of model/bank_model.hpp:
//   Z = rho g A_w s,  M = rho g volume GM_L theta   (so z = s, theta = trim at equilibrium
//   with Z_hs = -rho g A_w z, M_hs = -rho g volume GM_L theta).
// With restoring="true" the component also adds that hydrostatic restoring itself (for ships
// without a hydrostatics component), and heave/pitch damping `damping_ratio` (critical
// fraction, default 0.5) so the equilibrium is reached without ringing.
//
//   <component type="squat">
//     <coeff name="c_sinkage" value="1.46"/> <coeff name="c_trim" value="0"/>
//     <coeff name="channel_factor" type="string" value="true"/>
//     <coeff name="restoring" type="string" value="false"/>
//   </component>
#include <cmath>

#include "ftsim/model/bank_model.hpp"
#include "ftsim/model/force_components.hpp"

namespace ftsim {
namespace {

class SquatComponent : public ForceComponent {
 public:
  SquatComponent(SquatCoefficients c, bool restoring, double zeta, const ShipModel& m)
      : c_(c), restoring_(restoring), p_(m.particulars) {
    const Mat6 mrb = m.rigid_body_mass();
    const double kz = p_.rho * ShipModel::units_g() * p_.waterplane_area;
    const double km = p_.rho * ShipModel::units_g() * p_.volume * p_.gm_l;
    // Damping against the rigid-body mass only (the added mass roughly doubles it: still damped).
    bz_ = 2.0 * zeta * std::sqrt(kz * 2.0 * mrb(kHeave, kHeave));
    bm_ = 2.0 * zeta * std::sqrt(km * 2.0 * mrb(kPitch, kPitch));
  }
  std::string_view name() const override { return "squat"; }
  bool reads_bank_profile() const override { return c_.channel_factor; }  // the blockage
  Vec6 forces(const ForceInput& in, ForceScratch&) const override {
    Vec6 tau = Vec6::Zero();
    if (!in.env) return tau;
    const double speed = std::hypot(in.nu_r[kSurge], in.nu_r[kSway]);
    const Squat s = squat(c_, *in.env, p_.lpp, p_.beam, p_.draft, p_.volume, speed);
    const double rg = in.env->rho * in.env->g;
    tau[kHeave] = rg * p_.waterplane_area * s.sinkage;
    tau[kPitch] = rg * p_.volume * p_.gm_l * s.trim;
    if (restoring_) {
      tau[kHeave] -= rg * p_.waterplane_area * in.eta[kHeave] + bz_ * in.nu[kHeave];
      tau[kPitch] -= rg * p_.volume * p_.gm_l * in.eta[kPitch] + bm_ * in.nu[kPitch];
    }
    return tau;
  }

 private:
  SquatCoefficients c_;
  bool restoring_;
  Particulars p_;
  double bz_ = 0, bm_ = 0;
};

}  // namespace

std::unique_ptr<ForceComponent> make_squat_component(const SquatCoefficients& c, bool restoring,
                                                     double damping_ratio, const ShipModel& m) {
  return std::make_unique<SquatComponent>(c, restoring, damping_ratio, m);
}

}  // namespace ftsim
