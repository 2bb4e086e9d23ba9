// MMG rudder forces, Yasukawa & Yoshimura (2015) eq. (17)-(25).
#include <algorithm>
#include <cmath>

#include "ftsim/core/units.hpp"
#include "ftsim/model/mmg.hpp"

namespace ftsim {

MmgRudder::MmgRudder(MmgRudderCoefficients c, const ShipModel& m, std::size_t rudder,
                     std::size_t propeller)
    : c_(c),
      spec_(m.rudders.at(rudder)),
      rudder_(rudder),
      propeller_(propeller),
      name_("rudder" + std::to_string(m.rudders.at(rudder).id)),
      lpp_(m.particulars.lpp),
      eta_(m.propellers.at(propeller).diameter / m.rudders.at(rudder).span),
      prop_diameter_(m.propellers.at(propeller).diameter) {}

namespace {
/// sign(x) sqrt(|x|): the signed root used to continue the inflow formulas to negative flow.
double signed_sqrt(double x) { return std::copysign(std::sqrt(std::abs(x)), x); }
}  // namespace

MmgRudder::Inflow MmgRudder::inflow(const ForceInput& in, const ForceScratch& scratch) const {
  const double rho = in.env->rho;
  const double u = in.nu_r[kSurge], v = in.nu_r[kSway], r = in.nu_r[kYaw];
  const double delta = in.act->rudder[rudder_];
  const double U = std::hypot(u, v);
  const double beta = std::atan2(-v, std::abs(u));  // Y&Y eq. (5), |u| astern (fallback)

  // Longitudinal inflow, Y&Y eq. (23) with eta = D_P / H_R:
  //   u_R = eps u_P sqrt(eta {1 + kappa (sqrt(1 + 8 K_T / (pi J^2)) - 1)}^2 + 1 - eta).
  // With K_T / J^2 = T / (rho D^2 u_P^2) the slipstream part is
  //   u_P {1 + kappa (...)} = (1 - kappa) u_P + kappa sqrt(u_P^2 + 8 T / (pi rho D^2)),
  // finite at u_P = 0 (bollard pull) and n = 0. Outside the first quadrant (T < 0 or u_P < 0)
  // the squares are replaced by signed squares (x|x|) and the roots by signed roots: continuous,
  // exact where Y&Y applies, a documented fallback elsewhere.
  const double u_p = scratch.inflow_speed[propeller_];
  const double T = scratch.thrust[propeller_];
  const double D = prop_diameter_;
  const double jet = signed_sqrt(u_p * std::abs(u_p) + 8.0 * T / (units::pi * rho * D * D));
  const double slip = c_.epsilon * ((1.0 - c_.kappa) * u_p + c_.kappa * jet);
  const double free = c_.epsilon * u_p;
  const double u_r =
      signed_sqrt(eta_ * slip * std::abs(slip) + (1.0 - eta_) * free * std::abs(free));

  // Lateral inflow, Y&Y eq. (24)-(25): v_R = U gamma_R beta_R, beta_R = beta - l'_R r'. In
  // dimensional form U beta_R = U beta - l'_R L r, finite as U -> 0. gamma_R by the sign of
  // beta_R (KVLCC2: 0.640 for beta_R > 0, i.e. starboard turns; 0.395 for beta_R < 0).
  const double u_beta_r = U * beta - c_.l_r * lpp_ * r;
  const double gamma = u_beta_r > 0 ? c_.gamma_pos : c_.gamma_neg;
  const double v_r = gamma * u_beta_r;

  // Effective angle of attack, Y&Y eq. (22): alpha_R = delta - atan(v_R / u_R). atan2 continues
  // it to u_R < 0 (flow from behind reverses the normal force, as for a flat plate).
  Inflow f;
  f.u_r = u_r;
  f.v_r = v_r;
  f.alpha_r = delta - std::atan2(v_r, u_r);
  f.f_n = 0.5 * rho * spec_.area * (u_r * u_r + v_r * v_r) * c_.f_alpha * std::sin(f.alpha_r);
  return f;
}

Vec6 MmgRudder::forces(const ForceInput& in, ForceScratch& scratch) const {
  const double delta = in.act->rudder[rudder_];
  const Inflow fl = inflow(in, scratch);
  // Y&Y eq. (17)-(19). delta > 0 = starboard helm in both Y&Y and ftsim: F_N > 0 gives
  // Y_R < 0 (force to port at the stern) and N_R > 0 (bow to starboard), since the lever
  // x_R + a_H x_H is negative (rudder and hull-interaction force aft of midship).
  const double x_r = spec_.x;        // dimensional x_R (KVLCC2: -0.5 L)
  const double x_h = c_.x_h * lpp_;  // dimensional x_H
  Vec6 f = Vec6::Zero();
  f[kSurge] = -(1.0 - c_.t_r) * fl.f_n * std::sin(delta);
  f[kSway] = -(1.0 + c_.a_h) * fl.f_n * std::cos(delta);
  f[kYaw] = -(x_r + c_.a_h * x_h) * fl.f_n * std::cos(delta) - spec_.y * f[kSurge];
  // Roll moment of the side force acting at the rudder's depth z_R (not in the 3-DOF Y&Y).
  f[kRoll] = -spec_.z * f[kSway];
  return f;
}

}  // namespace ftsim
