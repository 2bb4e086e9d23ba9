#pragma once
// Standard-manoeuvre pilots (registered with the PilotRegistry under their type_auto):
// ZIGZAG, TURNINGCIRCLE, RUDDERSTEP, ACCELERATION, STOP. Each one starts from the steady
// approach the run begins in, gives its rudder / engine order at `start_time`, and ends the run
// when the manoeuvre is complete (or at its duration). Rudder orders use the internal convention
// (delta > 0 = starboard helm).
#include <string>
#include <vector>

#include "ftsim/manoeuvres/manoeuvre_spec.hpp"
#include "ftsim/sim/pilot.hpp"

namespace ftsim::manoeuvres {

/// Shared behaviour: tracks the unwrapped heading change from the initial heading, holds the
/// initial actuator settings until start_time, applies the duration, records events, and adds
/// the output columns `rudder_order [deg]` and `heading_change [deg]`.
class ManoeuvrePilot : public Pilot {
 public:
  explicit ManoeuvrePilot(CommonSpec common) : common_(std::move(common)) {}
  void start(const Measurement& m, Commands& cmd) override;
  void update(const Measurement& m, double dt, Commands& cmd) override;
  bool finished() const override { return finished_; }
  std::string finish_reason() const override { return reason_; }
  std::vector<Column> columns() const override;
  void values(std::vector<double>& row) const override;
  std::vector<Event> take_events() override;

  /// Heading change since the start (rad, unwrapped, + = to starboard).
  double heading_change() const { return heading_change_; }

 protected:
  /// Called every control tick from start_time on; `first` on the first call.
  virtual void order(const Measurement& m, double dt, bool first, Commands& cmd) = 0;
  void finish(const std::string& reason) {
    finished_ = true;
    reason_ = reason;
  }
  void event(const Measurement& m, const std::string& kind, const std::string& detail);
  void set_rudder(Commands& cmd, double delta);

  CommonSpec common_;

 private:
  double psi0_ = 0, psi_last_ = 0, heading_change_ = 0;
  double rudder_order_ = 0;
  bool started_ = false, finished_ = false;
  std::string reason_ = "pilot finished";
  std::vector<Event> events_;
};

class ZigzagPilot : public ManoeuvrePilot {
 public:
  explicit ZigzagPilot(ZigzagSpec s) : ManoeuvrePilot(s.common), spec_(s), side_(s.side) {}
  int reversals() const { return reversals_; }

 protected:
  void order(const Measurement& m, double dt, bool first, Commands& cmd) override;

 private:
  ZigzagSpec spec_;
  int side_;
  int reversals_ = 0;
};

class TurningCirclePilot : public ManoeuvrePilot {
 public:
  explicit TurningCirclePilot(TurningCircleSpec s) : ManoeuvrePilot(s.common), spec_(s) {}

 protected:
  void order(const Measurement& m, double dt, bool first, Commands& cmd) override;

 private:
  TurningCircleSpec spec_;
  bool passed_[4] = {false, false, false, false};  // 90, 180, 270, 360 deg events
};

class RudderStepPilot : public ManoeuvrePilot {
 public:
  explicit RudderStepPilot(RudderStepSpec s) : ManoeuvrePilot(s.common), spec_(s) {}

 protected:
  void order(const Measurement& m, double dt, bool first, Commands& cmd) override;

 private:
  RudderStepSpec spec_;
};

/// ACCELERATION (stop = false) or STOP (stop = true).
class SpeedChangePilot : public ManoeuvrePilot {
 public:
  SpeedChangePilot(SpeedChangeSpec s, bool stop, const ShipModel* ship = nullptr)
      : ManoeuvrePilot(s.common), spec_(s), stop_(stop), ship_(ship) {}

 protected:
  void order(const Measurement& m, double dt, bool first, Commands& cmd) override;

 private:
  SpeedChangeSpec spec_;
  bool stop_;
  const ShipModel* ship_;  // the engine order goes to its main propellers (all without a ship)
  double u_last_ = 0, steady_for_ = 0;
};

}  // namespace ftsim::manoeuvres
