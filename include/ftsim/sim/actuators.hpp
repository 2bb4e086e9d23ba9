#pragma once
// The actuator layer: the steering gear of each rudder and the engine of each propeller turn the
// pilot's orders into actuator motion over one tick, outside the run loop. Each reports a limit
// flag (in the manner of ArduPilot's AC_PID limit): the sign of what it could not deliver, so
// that controllers stop integrating against a rate limit, a dead time, a defective gear or a
// clamp (anti-windup).
//
// Steering gear (thesis 10.2.2.3): order clamped to +-max_angle; dead time `delay` (the gear acts
// on the order given that long ago, holding the initial angle before); rate max_rate at status 2,
// half of it at status 1, none at status 0 (defect: the rudder stays where it is).
// Engine: order clamped to +-max_rps; rate max_rps_rate when given, else immediate.
// Controllable-pitch propeller: the shaft turns at its constant shaft_rps (an order of another
// rate is a SimulationError: no pilot may set it); the pitch ratio moves to its order at
// max_pitch_rate (P/D per second).
#include <deque>
#include <utility>
#include <vector>

#include "ftsim/model/ship_model.hpp"

namespace ftsim {

class SteeringGear {
 public:
  SteeringGear(const RudderSpec& spec, double initial_angle);
  /// The rudder angle at t0 + dt for `order` (rad) given at t0 under steering status 0/1/2.
  double step(double t0, double dt, double order, int status);
  /// The gear's slew rate for a status of the thesis's rudder interface (10.2): <= 0 stopped,
  /// 1 one pump (half the rate), 2 both pumps (rad/s).
  static double rate(const RudderSpec& spec, int status) {
    return status <= 0 ? 0.0 : (status == 1 ? 0.5 : 1.0) * spec.max_rate;
  }
  /// +1 / -1 when the angle is short of the order on the positive / negative side because of
  /// the clamp, the rate, the dead time or the status; 0 when it follows the order.
  int limit() const { return limit_; }
  double angle() const { return angle_; }

 private:
  RudderSpec spec_;
  double initial_, angle_;
  std::deque<std::pair<double, double>> orders_;  // (time, clamped order) for the dead time
  int limit_ = 0;
};

class Engine {
 public:
  Engine(const PropellerSpec& spec, double initial_rps);
  /// The propeller rate at the end of a tick of length dt for `order` (1/s).
  double step(double dt, double order);
  int limit() const { return limit_; }
  double rps() const { return rps_; }

 private:
  PropellerSpec spec_;
  double rps_;
  int limit_ = 0;
};

/// The blade pitch of a controllable-pitch propeller (P/D), rate-limited.
class PitchActuator {
 public:
  PitchActuator(const PropellerSpec& spec, double initial_pitch_ratio);
  double step(double dt, double order);
  double pitch_ratio() const { return pitch_; }

 private:
  double rate_, pitch_;
};

/// The steering gears and engines of one ship for one run.
class ActuatorLayer {
 public:
  ActuatorLayer(const ShipModel& m, const Actuators& initial);
  /// Actuator values at t0 + dt for the orders `cmd` given at t0 (rates applied linearly).
  /// pitch_orders: P/D per propeller (read for the controllable-pitch ones; empty = hold).
  Actuators step(double t0, double dt, const std::vector<double>& rudder_orders,
                 const std::vector<int>& rudder_status, const std::vector<double>& rps_orders,
                 const std::vector<double>& pitch_orders = {});
  /// The same into `out` (its vectors' storage reused: no allocation per tick).
  void step(double t0, double dt, const std::vector<double>& rudder_orders,
            const std::vector<int>& rudder_status, const std::vector<double>& rps_orders,
            const std::vector<double>& pitch_orders, Actuators& out);
  std::vector<int> rudder_limits() const;
  void rudder_limits(std::vector<int>& out) const;
  std::vector<int> engine_limits() const;

 private:
  std::vector<SteeringGear> gears_;
  std::vector<Engine> engines_;
  std::vector<PropellerSpec> props_;
  std::vector<PitchActuator> pitch_;  // one per propeller (moves only for a CPP)
  bool has_pitch_ = false;            // initial state carried pitch ratios
};

}  // namespace ftsim
