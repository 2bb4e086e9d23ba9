// Force component `bank`: ship-bank interaction sway force and yaw moment, formulas (B1)-(B5) of
// model/bank_model.hpp (docs/bank_model.md). Must come after the propellers in the ship file so
// their thrust (for V_T) is known.
//
//   <component type="bank">
//     <coeff name="a_y0" value="..."/> a_y1 a_yT a_n0 a_n1 a_nT  (dimensionless; required)
//     <coeff name="c_infl0" value="5"/> <coeff name="c_infl1" value="5"/>  (optional)
//   </component>
#include <cmath>
#include <numbers>

#include "ftsim/model/bank_model.hpp"
#include "ftsim/model/force_components.hpp"

namespace ftsim {
namespace {

class BankComponent : public ForceComponent {
 public:
  BankComponent(BankCoefficients c, const ShipModel& m) : c_(c), p_(m.particulars) {
    for (const auto& pr : m.propellers) diameters_.push_back(pr.diameter);
  }
  std::string_view name() const override { return "bank"; }
  bool reads_bank_profile() const override { return true; }  // (B2)
  Vec6 forces(const ForceInput& in, ForceScratch& scratch) const override {
    Vec6 tau = Vec6::Zero();
    if (!in.env || !in.env->bank.present) return tau;
    const double speed = std::hypot(in.nu_r[kSurge], in.nu_r[kSway]);
    double vt2 = 0.0;  // V_T^2 = sum sign(T) 8|T| / (rho pi D^2)
    for (std::size_t i = 0; i < diameters_.size() && i < scratch.thrust.size(); ++i) {
      const double t = scratch.thrust[i];
      vt2 += std::copysign(
          8.0 * std::abs(t) / (in.env->rho * std::numbers::pi * diameters_[i] * diameters_[i]), t);
    }
    const BankForce f = bank_force(c_, *in.env, p_.lpp, p_.beam, p_.draft, speed, vt2);
    tau[kSway] = f.y;
    tau[kYaw] = f.n;
    return tau;
  }

 private:
  BankCoefficients c_;
  Particulars p_;
  std::vector<double> diameters_;
};

}  // namespace

std::unique_ptr<ForceComponent> make_bank_component(const BankCoefficients& c, const ShipModel& m) {
  return std::make_unique<BankComponent>(c, m);
}

}  // namespace ftsim
