// MMG propeller thrust, Yasukawa & Yoshimura (2015) eq. (10)-(16).
#include <algorithm>
#include <cmath>

#include "ftsim/core/units.hpp"
#include "ftsim/model/mmg.hpp"

namespace ftsim {

MmgPropeller::MmgPropeller(MmgPropellerCoefficients c, const ShipModel& m, std::size_t index)
    : c_(c),
      spec_(m.propellers.at(index)),
      index_(index),
      name_("propeller" + std::to_string(m.propellers.at(index).id)),
      lpp_(m.particulars.lpp),
      u_floor_(kMmgSpeedFloor * std::sqrt(units::g * m.particulars.lpp)) {}

double MmgPropeller::one_minus_wake(double beta_p) const {
  // Y&Y eq. (16): (1 - w_P) / (1 - w_P0) = 1 + [1 - exp(-C1 |beta_P|)] (C2 - 1), C2 by the sign
  // of beta_P. The bracket multiplies (C2 - 1) only, and the whole right side multiplies
  // (1 - w_P0); see docs/kvlcc2.md for the misplaced-parenthesis variant found in open code.
  const double c2 = beta_p > 0 ? c_.c2_pos : c_.c2_neg;
  return (1.0 - c_.w_p0) * (1.0 + (1.0 - std::exp(-c_.c1 * std::abs(beta_p))) * (c2 - 1.0));
}

double MmgPropeller::thrust(double n, double u_p, double rho) const {
  // rho n^2 D^4 K_T(J), J = u_p / (n D), written dimensionally so that n = 0 is finite:
  //   T = rho D^4 (k0 n^2 + k1 n u_p / D + k2 u_p^2 / D^2)                 (Y&Y eq. 11-13)
  // First quadrant (n >= 0, u_p >= 0): exactly Y&Y. Other quadrants (not in Y&Y; a documented
  // fallback, not measured data): n^2 -> n|n|, n u_p -> |n| u_p, u_p^2 -> u_p|u_p|. This is
  // continuous, odd under (n, u_p) -> (-n, -u_p) (astern mirrors ahead), gives a locked
  // propeller a drag k2 rho D^2 u_p|u_p| (k2 < 0), and a strong braking thrust in a crash stop.
  const double D = spec_.diameter;
  return rho * D * D * D * D *
         (c_.k0 * n * std::abs(n) + c_.k1 * std::abs(n) * u_p / D +
          c_.k2 * u_p * std::abs(u_p) / (D * D));
}

Vec6 MmgPropeller::forces(const ForceInput& in, ForceScratch& scratch) const {
  const double rho = in.env->rho;
  const double u = in.nu_r[kSurge], v = in.nu_r[kSway], r = in.nu_r[kYaw];
  const double n = in.act->rps[index_];
  const double U = std::hypot(u, v);
  const double Ue = std::max(U, u_floor_);
  // Drift angle at midship beta = atan(-v/u) (Y&Y eq. 5); |u| keeps it in [-90, 90] deg astern.
  const double beta = std::atan2(-v, std::abs(u));
  const double beta_p = beta - (spec_.x / lpp_) * (r * lpp_ / Ue);  // (15), x'_P = x_P / L
  const double u_p = u * one_minus_wake(beta_p);                    // (13)
  const double T = thrust(n, u_p, rho);
  const double X = (1.0 - c_.t_p) * T;  // (10)
  scratch.thrust[index_] = T;
  scratch.inflow_speed[index_] = u_p;
  scratch.advance_angle[index_] = std::atan2(u_p, 0.7 * units::pi * n * spec_.diameter);
  Vec6 f = Vec6::Zero();
  f[kSurge] = X;
  f[kPitch] = spec_.z * X;  // thrust line z_P below the origin
  f[kYaw] = -spec_.y * X;   // off-centre propeller (twin screw)
  return f;
}

}  // namespace ftsim
