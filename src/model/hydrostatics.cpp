// Hydrostatic restoring, thesis (3.54)-(3.56), with heave/roll/pitch added mass and damping.
#include "ftsim/model/hydrostatics.hpp"

#include <cmath>

namespace ftsim {

Hydrostatics::Hydrostatics(HydrostaticsCoefficients c, const ShipModel& m) : c_(c) {
  const Particulars& p = m.particulars;
  waterplane_area_ = p.waterplane_area;
  c33_ = p.rho * ShipModel::units_g() * p.waterplane_area;  // (3.54)
  c44_ = m.weight() * p.gm_t;                               // (3.55)
  c55_ = m.weight() * p.gm_l;                               // (3.56)
  added_ = Vec3(c.heave_added_mass * p.mass, c.roll_added_inertia * p.ixx,
                c.pitch_added_inertia * p.iyy);
  const Vec3 rigid(p.mass, p.ixx, p.iyy);
  const Vec3 stiff(c33_, c44_, c55_);
  const Vec3 zeta(c.heave_damping, c.roll_damping, c.pitch_damping);
  for (int i = 0; i < 3; ++i)
    damping_[i] = 2.0 * zeta[i] * std::sqrt(stiff[i] * (rigid[i] + added_[i]));
}

unsigned Hydrostatics::provides() const { return c_.given; }

void Hydrostatics::add_mass(const ForceInput&, Mat6& mass) const {
  mass(kHeave, kHeave) += added_[0];
  mass(kRoll, kRoll) += added_[1];
  mass(kPitch, kPitch) += added_[2];
}

Vec6 Hydrostatics::forces(const ForceInput& in, ForceScratch&) const {
  // The heave stiffness follows the water density of the environment; the weight (and so the
  // moment stiffnesses Delta GM) is the ship's.
  const double c33 = in.env ? in.env->rho * in.env->g * waterplane_area_ : c33_;
  Vec6 f = Vec6::Zero();
  f[kHeave] = -c33 * in.eta[kHeave] - damping_[0] * in.nu_r[kHeave];
  f[kRoll] = -c44_ * in.eta[kRoll] - damping_[1] * in.nu_r[kRoll];
  f[kPitch] = -c55_ * in.eta[kPitch] - damping_[2] * in.nu_r[kPitch];
  return f;
}

}  // namespace ftsim
