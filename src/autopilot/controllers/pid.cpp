#include <algorithm>
#include <cmath>

#include "ftsim/autopilot/controllers/heading_controller.hpp"

namespace ftsim::autopilot {

double PidController::step(const PidGains& g, const ControlInput& in) {
  // thesis (5.1): delta = Kp e + Ki int e dt - Kd psi_dot
  const double trial = integral_ + in.error * in.dt;
  const double u = g.kp * in.error + g.ki * trial - g.kd * in.r;
  const double sat = std::clamp(u, -delta_max_, delta_max_);
  // Conditional integration: keep the new integral unless saturated in the error's direction,
  // or the steering gear reports it cannot follow in that direction (its limit flag).
  const bool saturated = u != sat && u * in.error > 0;
  const bool gear_limited = in.limit != 0 && in.limit * in.error > 0;
  if (!saturated && !gear_limited) integral_ = trial;
  return std::clamp(g.kp * in.error + g.ki * integral_ - g.kd * in.r, -delta_max_, delta_max_);
}

double PidController::update(const ControlInput& in) { return step(g_, in); }

PidGains AdaptivePidController::gains(double n) const {
  const double a = std::abs(n);
  // thesis (5.24)-(5.26); Kd limited below n_min (5.4.2)
  return {gn_.kp, gn_.ki * a, gn_.kd / std::max(a, n_min_)};
}

double AdaptivePidController::update(const ControlInput& in) { return pid_.step(gains(in.n), in); }

}  // namespace ftsim::autopilot
