#include "ftsim/sim/steady_state.hpp"

#include <cmath>
#include <limits>

#include "ftsim/core/error.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/sim/dynamics.hpp"
#include "ftsim/sim/unreachable_speed.hpp"

namespace ftsim {

namespace {
/// The propulsion setting x: the rate of every main propeller (fixed pitch), or the pitch ratio
/// of every main propeller at its shaft rate (a ship with controllable-pitch propellers).
Actuators actuators_at(const ShipModel& m, double x) {
  Actuators a;
  a.rudder.assign(m.rudders.size(), 0.0);
  a.rps.assign(m.propellers.size(), 0.0);
  if (m.has_cpp()) {
    a.pitch = m.design_pitch();
    for (std::size_t i = 0; i < m.propellers.size(); ++i)
      if (m.propellers[i].is_main()) {
        a.rps[i] = m.propellers[i].shaft_rps;
        a.pitch[i] = x;
      }
  } else {
    m.set_main_rps(a.rps, x);  // lateral thrusters idle
  }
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

namespace {
/// The setting in [lo, hi] (rate or pitch ratio, see actuators_at) at which the ship holds u.
double self_propulsion_setting(const ShipModel& m, const Environment& env, double u, double heading,
                               double x0, double y0, double lo0, double hi0, const char* what) {
  RigidState s;
  s.eta[0] = x0;  // the local depth (and current) at the start position matter
  s.eta[1] = y0;
  s.eta[kYaw] = heading;
  s.nu[kSurge] = u;
  // u is the speed through the water (as in steady_approach): add the current's body components.
  const EnvironmentSample e = env.sample(0.0, s.eta, s.nu, m.particulars);
  s.nu.head<3>() += rotation_body_to_earth(0, 0, heading).transpose() * e.current;
  // Bisection on the surge acceleration (monotone increasing in the setting from lo0 up).
  const double span = hi0 - lo0;
  double lo = lo0, hi = hi0;
  for (int outer = 0; outer < 3; ++outer) {
    settle_vertical(m, env, s, 0.5 * (lo + hi));
    double flo = surge_acceleration(m, env, s, lo), fhi = surge_acceleration(m, env, s, hi);
    if (fhi < 0)
      throw UnreachableSpeedError("speed " + std::to_string(u) + " m/s (" +
                                  std::to_string(units::to_kn(u)) +
                                  " kn) cannot be reached: thrust at " + what + " is too small");
    if (flo > 0) return lo0;
    for (int it = 0; it < 100 && hi - lo > 1e-10 * span; ++it) {
      const double mid = 0.5 * (lo + hi);
      const double fm = surge_acceleration(m, env, s, mid);
      (fm > 0 ? hi : lo) = mid;
      (fm > 0 ? fhi : flo) = fm;
    }
    const double n = 0.5 * (lo + hi);
    lo = std::max(lo0, n - 0.05 * span);
    hi = std::min(hi0, n + 0.05 * span);
    if (outer == 2) return n;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

double self_propulsion_rps(const ShipModel& m, const Environment& env, double u, double heading,
                           double x0, double y0) {
  if (m.propellers.empty()) throw InputError("ship has no propellers: no self-propulsion rate");
  if (m.has_cpp())
    throw InputError(
        "the ship's main propellers are controllable-pitch at a constant shaft "
        "rate: its self-propulsion is a pitch (self_propulsion_pitch), not a rate");
  double n_max = std::numeric_limits<double>::infinity();
  for (const auto& p : m.propellers)
    if (p.is_main()) n_max = std::min(n_max, p.max_rps);
  if (!std::isfinite(n_max))
    throw InputError("ship has no main propeller: no self-propulsion rate");
  return self_propulsion_setting(m, env, u, heading, x0, y0, 0.0, n_max, "max_rps");
}

double self_propulsion_pitch(const ShipModel& m, const Environment& env, double u, double heading,
                             double x0, double y0) {
  if (!m.has_cpp())
    throw InputError("the ship has no controllable-pitch propellers: no self-propulsion pitch");
  // Search from zero pitch (or the most astern telegraph pitch, if below) to the largest
  // telegraph pitch: the pitch range the ship file declares.
  double lo = 0.0, hi = -std::numeric_limits<double>::infinity();
  for (const auto& t : m.telegraph) {
    lo = std::min(lo, t.pitch_ratio);
    hi = std::max(hi, t.pitch_ratio);
  }
  if (!(hi > lo))
    throw InputError(
        "the telegraph table's largest pitch_ratio must be > 0 for a "
        "self-propulsion pitch");
  return self_propulsion_setting(m, env, u, heading, x0, y0, lo, hi,
                                 "the largest telegraph pitch_ratio");
}

SteadyApproach steady_approach(const ShipModel& m, const Environment& env, double u,
                               std::optional<double> rps, double heading, double x0, double y0) {
  SteadyApproach a;
  const bool cpp = m.has_cpp();
  if (cpp && rps)
    throw InputError(
        "a propeller rate is given, but the ship's main propellers are "
        "controllable-pitch at their constant shaft rate (" +
        std::to_string(m.propellers[0].shaft_rps) +
        " rps): the approach is set by the self-propulsion pitch; drop the rate");
  // n: the propulsion setting (rate, or a CPP ship's pitch ratio; actuators_at)
  const double n = cpp   ? self_propulsion_pitch(m, env, u, heading, x0, y0)
                   : rps ? *rps
                         : self_propulsion_rps(m, env, u, heading, x0, y0);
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
  a.init.actuators = actuators_at(m, n);
  a.rps = n;
  if (cpp) {
    a.rps = m.mean_main_rps(a.init.actuators.rps);
    a.pitch_ratio = n;
  }
  a.sinkage = s.eta[kHeave];
  a.trim_angle = s.eta[kPitch];
  a.init.state = s;
  return a;
}

}  // namespace ftsim
