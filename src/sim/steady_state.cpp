#include "ftsim/sim/steady_state.hpp"

#include <cmath>
#include <limits>

#include "ftsim/core/error.hpp"
#include "ftsim/sim/dynamics.hpp"

namespace ftsim {

namespace {
Actuators actuators_at(const ShipModel& m, double rps) {
  Actuators a;
  a.rudder.assign(m.rudders.size(), 0.0);
  a.rps.assign(m.propellers.size(), 0.0);
  m.set_main_rps(a.rps, rps);  // lateral thrusters idle
  return a;
}

Vec6 accelerations(const ShipModel& m, const Environment& env, const RigidState& s, double rps) {
  ShipDynamics dyn(m, env);
  StateVector xd;
  dyn.derivative(0.0, pack(s), actuators_at(m, rps), xd);
  return xd.tail<6>();
}

/// Heave and pitch in equilibrium (w_dot = q_dot = 0) by Newton iteration on (z, theta).
void settle_vertical(const ShipModel& m, const Environment& env, RigidState& s, double rps) {
  const double L = m.particulars.lpp;
  for (int it = 0; it < 30; ++it) {
    const Vec6 a0 = accelerations(m, env, s, rps);
    const Eigen::Vector2d f(a0[kHeave], a0[kPitch]);
    if (std::abs(f[0]) < 1e-10 * m.units_g() && std::abs(f[1]) < 1e-10 * m.units_g() / L) break;
    Eigen::Matrix2d J;
    const double dz = 1e-4 * m.particulars.draft, dth = 1e-6;
    RigidState sz = s, st = s;
    sz.eta[kHeave] += dz;
    st.eta[kPitch] += dth;
    const Vec6 az = accelerations(m, env, sz, rps), at = accelerations(m, env, st, rps);
    J << (az[kHeave] - a0[kHeave]) / dz, (at[kHeave] - a0[kHeave]) / dth,
        (az[kPitch] - a0[kPitch]) / dz, (at[kPitch] - a0[kPitch]) / dth;
    if (std::abs(J.determinant()) < 1e-300) break;
    const Eigen::Vector2d d = J.partialPivLu().solve(-f);
    s.eta[kHeave] += d[0];
    s.eta[kPitch] += d[1];
  }
}
}  // namespace

double surge_acceleration(const ShipModel& m, const Environment& env, const RigidState& s,
                          double rps) {
  return accelerations(m, env, s, rps)[kSurge];
}

double self_propulsion_rps(const ShipModel& m, const Environment& env, double u, double heading,
                           double x0, double y0) {
  if (m.propellers.empty()) throw InputError("ship has no propellers: no self-propulsion rate");
  RigidState s;
  s.eta[0] = x0;  // the local depth (and current) at the start position matter
  s.eta[1] = y0;
  s.eta[kYaw] = heading;
  s.nu[kSurge] = u;
  // u is the speed through the water (as in steady_approach): add the current's body components.
  const EnvironmentSample e = env.sample(0.0, s.eta, s.nu, m.particulars);
  s.nu.head<3>() += rotation_body_to_earth(0, 0, heading).transpose() * e.current;
  double n_max = std::numeric_limits<double>::infinity();
  for (const auto& p : m.propellers)
    if (p.is_main()) n_max = std::min(n_max, p.max_rps);
  if (!std::isfinite(n_max))
    throw InputError("ship has no main propeller: no self-propulsion rate");
  // Bisection + secant on the surge acceleration (monotone increasing in n for n >= 0).
  double lo = 0.0, hi = n_max;
  for (int outer = 0; outer < 3; ++outer) {
    settle_vertical(m, env, s, 0.5 * (lo + hi));
    double flo = surge_acceleration(m, env, s, lo), fhi = surge_acceleration(m, env, s, hi);
    if (fhi < 0)
      throw SimulationError("speed " + std::to_string(u) +
                            " m/s cannot be reached: thrust at max_rps is too small");
    if (flo > 0) return 0.0;
    for (int it = 0; it < 100 && hi - lo > 1e-10 * n_max; ++it) {
      const double mid = 0.5 * (lo + hi);
      const double fm = surge_acceleration(m, env, s, mid);
      (fm > 0 ? hi : lo) = mid;
      (fm > 0 ? fhi : flo) = fm;
    }
    const double n = 0.5 * (lo + hi);
    lo = std::max(0.0, n - 0.05 * n_max);
    hi = std::min(n_max, n + 0.05 * n_max);
    if (outer == 2) return n;
  }
  return 0.5 * (lo + hi);
}

SteadyApproach steady_approach(const ShipModel& m, const Environment& env, double u,
                               std::optional<double> rps, double heading, double x0, double y0) {
  SteadyApproach a;
  const double n = rps ? *rps : self_propulsion_rps(m, env, u, heading, x0, y0);
  RigidState s;
  s.eta[0] = x0;
  s.eta[1] = y0;
  s.eta[kYaw] = heading;
  s.nu[kSurge] = u;
  // Current: the given speed is through the water; add the current's body components.
  const EnvironmentSample e = env.sample(0.0, s.eta, s.nu, m.particulars);
  const Mat3 R = rotation_body_to_earth(0, 0, heading);
  s.nu.head<3>() += R.transpose() * e.current;
  s.nu[kHeave] = 0.0;
  settle_vertical(m, env, s, n);
  a.rps = n;
  a.sinkage = s.eta[kHeave];
  a.trim_angle = s.eta[kPitch];
  a.init.state = s;
  a.init.actuators = actuators_at(m, n);
  return a;
}

}  // namespace ftsim
