#pragma once
// A pilot decides the actuator commands: a standard manoeuvre (zigzag, turning circle, ...), an
// autopilot (COURSECONTROL, TRACKCONTROL, VOLG_BAAN), or a fixed setting. It runs at the control
// rate and its output is held between control ticks (zero-order hold). It never reads a clock:
// it is given t and dt.
#include <string>
#include <vector>

#include "ftsim/environment/sample.hpp"
#include "ftsim/model/ship_model.hpp"
#include "ftsim/record/record.hpp"

namespace ftsim {

/// What a pilot may measure.
struct Measurement {
  double t = 0;
  Vec6 eta = Vec6::Zero();
  Vec6 nu = Vec6::Zero();    // over ground, body frame
  Vec6 nu_r = Vec6::Zero();  // through the water, body frame
  Actuators act;             // actual rudder angles / propeller rates
  /// Per rudder: +1 / -1 when the steering gear falls short of the order on that side (clamp,
  /// rate, dead time, status), 0 when it follows (sim/actuators.hpp). Controllers stop
  /// integrating in a limited direction (anti-windup).
  std::vector<int> rudder_limit;
  EnvironmentSample env;
  const ShipModel* model = nullptr;
};

/// Actuator orders. rudder in rad (positive = starboard helm), rps in 1/s, pitch as P/D (read
/// for controllable-pitch propellers, whose rps order must stay their shaft rate; the run
/// pre-fills both from the actuator state, so a pilot that does not set them holds them).
struct Commands {
  std::vector<double> rudder;
  std::vector<double> rps;
  /// Steering-gear status per rudder (thesis 10.2.2.3): 0 defect, 1 half rate, 2 normal.
  std::vector<int> rudder_status;
  std::vector<double> pitch = {};
};

class Pilot {
 public:
  virtual ~Pilot() = default;
  /// Called once at t0 with commands pre-filled from the initial actuator state.
  virtual void start(const Measurement&, Commands&) {}
  /// Called every control tick.
  virtual void update(const Measurement& m, double dt, Commands& cmd) = 0;
  /// True when the pilot's job is done (manoeuvre completed, end of track): the run ends.
  virtual bool finished() const { return false; }
  virtual std::string finish_reason() const { return "pilot finished"; }
  /// Extra output columns (cross-track error, set-points, ...) and their current values.
  virtual std::vector<Column> columns() const { return {}; }
  virtual void values(std::vector<double>&) const {}
  /// Events the pilot raised since the last call (e.g. waypoint reached).
  virtual std::vector<Event> take_events() { return {}; }
  /// Fields of its file that were read but are not modelled (listed once in summary.json).
  virtual std::vector<std::string> warnings() const { return {}; }
};

/// Holds the commands it was given (useful for free-running and straight-line runs).
class FixedPilot : public Pilot {
 public:
  explicit FixedPilot(Commands c) : cmd_(std::move(c)) {}
  void start(const Measurement&, Commands& cmd) override { apply(cmd); }
  void update(const Measurement&, double, Commands& cmd) override { apply(cmd); }

 private:
  void apply(Commands& cmd) const {
    if (!cmd_.rudder.empty()) cmd.rudder = cmd_.rudder;
    if (!cmd_.rps.empty()) cmd.rps = cmd_.rps;
    if (!cmd_.pitch.empty()) cmd.pitch = cmd_.pitch;
  }
  Commands cmd_;
};

}  // namespace ftsim
