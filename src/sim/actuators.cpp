#include "ftsim/sim/actuators.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "ftsim/core/error.hpp"

namespace ftsim {

namespace {

/// Move a value towards its target at a limited rate over one tick.
double slew(double value, double target, double max_rate, double dt) {
  const double step = max_rate * dt;
  return value + std::clamp(target - value, -step, step);
}

/// The sign of what is not delivered, ignoring round-off.
int shortfall(double wanted, double got, double scale) {
  const double d = wanted - got;
  if (std::abs(d) <= 1e-9 * std::max(1.0, scale)) return 0;
  return d > 0 ? 1 : -1;
}

}  // namespace

SteeringGear::SteeringGear(const RudderSpec& spec, double initial_angle)
    : spec_(spec),
      initial_(std::clamp(initial_angle, -spec.max_angle, spec.max_angle)),
      angle_(initial_angle) {}

double SteeringGear::step(double t0, double dt, double order, int status) {
  const double rate = SteeringGear::rate(spec_, status);
  const double clamped = std::clamp(order, -spec_.max_angle, spec_.max_angle);
  double acting = clamped;
  if (spec_.delay > 0) {
    orders_.emplace_back(t0, clamped);
    while (orders_.size() > 1 && orders_[1].first <= t0 - spec_.delay + 1e-9) orders_.pop_front();
    acting = orders_.front().first <= t0 - spec_.delay + 1e-9 ? orders_.front().second : initial_;
  }
  angle_ = slew(angle_, acting, rate, dt);
  limit_ = shortfall(order, angle_, spec_.max_angle);
  return angle_;
}

Engine::Engine(const PropellerSpec& spec, double initial_rps) : spec_(spec), rps_(initial_rps) {}

double Engine::step(double dt, double order) {
  const double clamped = std::clamp(order, -spec_.max_rps, spec_.max_rps);
  rps_ = spec_.max_rps_rate > 0 ? slew(rps_, clamped, spec_.max_rps_rate, dt) : clamped;
  limit_ = shortfall(order, rps_, spec_.max_rps);
  return rps_;
}

PitchActuator::PitchActuator(const PropellerSpec& spec, double initial_pitch_ratio)
    : rate_(spec.max_pitch_rate), pitch_(initial_pitch_ratio) {}

double PitchActuator::step(double dt, double order) {
  pitch_ = rate_ > 0 ? slew(pitch_, order, rate_, dt) : order;
  return pitch_;
}

ActuatorLayer::ActuatorLayer(const ShipModel& m, const Actuators& initial) {
  for (std::size_t i = 0; i < m.rudders.size(); ++i)
    gears_.emplace_back(m.rudders[i], initial.rudder.at(i));
  for (std::size_t i = 0; i < m.propellers.size(); ++i)
    engines_.emplace_back(m.propellers[i], initial.rps.at(i));
  props_ = m.propellers;
  has_pitch_ = !initial.pitch.empty();
  for (std::size_t i = 0; i < m.propellers.size(); ++i) {
    if (m.propellers[i].is_cpp() && !has_pitch_)
      throw SimulationError("propeller " + std::to_string(m.propellers[i].id) +
                            " is controllable-pitch: the initial actuator state has no pitch");
    pitch_.emplace_back(m.propellers[i], has_pitch_ ? initial.pitch.at(i) : 0.0);
  }
}

Actuators ActuatorLayer::step(double t0, double dt, const std::vector<double>& rudder_orders,
                              const std::vector<int>& rudder_status,
                              const std::vector<double>& rps_orders,
                              const std::vector<double>& pitch_orders) {
  Actuators a;
  step(t0, dt, rudder_orders, rudder_status, rps_orders, pitch_orders, a);
  return a;
}

void ActuatorLayer::step(double t0, double dt, const std::vector<double>& rudder_orders,
                         const std::vector<int>& rudder_status,
                         const std::vector<double>& rps_orders,
                         const std::vector<double>& pitch_orders, Actuators& a) {
  a.rudder.clear();
  a.rps.clear();
  a.pitch.clear();
  for (std::size_t i = 0; i < gears_.size(); ++i)
    a.rudder.push_back(gears_[i].step(t0, dt, rudder_orders.at(i),
                                      i < rudder_status.size() ? rudder_status[i] : 2));
  for (std::size_t i = 0; i < engines_.size(); ++i) {
    const PropellerSpec& p = props_[i];
    if (p.is_cpp() && rps_orders.at(i) != p.shaft_rps)
      throw SimulationError("propeller " + std::to_string(p.id) +
                            " is controllable-pitch at the constant shaft rate " +
                            std::to_string(p.shaft_rps) + " rps, but the pilot ordered " +
                            std::to_string(rps_orders.at(i)) + " rps");
    a.rps.push_back(engines_[i].step(dt, rps_orders.at(i)));
  }
  if (has_pitch_)
    for (std::size_t i = 0; i < pitch_.size(); ++i)
      a.pitch.push_back(props_[i].is_cpp() && i < pitch_orders.size()
                            ? pitch_[i].step(dt, pitch_orders[i])
                            : pitch_[i].pitch_ratio());
}

void ActuatorLayer::rudder_limits(std::vector<int>& l) const {
  l.clear();
  for (const auto& g : gears_) l.push_back(g.limit());
}

std::vector<int> ActuatorLayer::rudder_limits() const {
  std::vector<int> l;
  rudder_limits(l);
  return l;
}

std::vector<int> ActuatorLayer::engine_limits() const {
  std::vector<int> l;
  for (const auto& e : engines_) l.push_back(e.limit());
  return l;
}

}  // namespace ftsim
