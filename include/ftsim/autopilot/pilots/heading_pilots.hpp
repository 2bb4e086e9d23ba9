#pragma once
// The autopilot pilots registered by type_auto (thesis 10.2.2.1):
//   COURSECONTROL: keep or change to `Heading` (absolute, from north).
//   TRACKCONTROL:  follow the track with LOS guidance (thesis 4.3).
// Both: heading controller (ControllerType) with filter (Strategy), every rudder gets the same
// order (rudders with status 0 keep their angle: the steering gear is defect), propellers at the
// `toeren` rates (or the approach rate) unless SpeedControl = 1.
// Output columns: cross_track [m] (signed distance to the nearest point of the track, + =
// starboard; the T_e of the metrics 5.61/5.62), los_cross_track [m] (dy of thesis 4.14/4.25 to
// the current segment's line, what the guidance uses; it jumps at waypoint switches), heading_error
// [deg] (psi_d - psi), along_track [m], desired_heading [deg], waypoint [-] (1-based index of the
// target waypoint, 0 for course control), desired_speed [m/s] (NaN without a speed table).
// For COURSECONTROL the "track" is the course line through the start position along Heading.
#include <cmath>
#include <memory>
#include <optional>

#include "ftsim/autopilot/controllers/heading_controller.hpp"
#include "ftsim/autopilot/filters/filter.hpp"
#include "ftsim/autopilot/guidance/los.hpp"
#include "ftsim/autopilot/io/autopilot_config.hpp"
#include "ftsim/autopilot/speed/speed_controller.hpp"
#include "ftsim/pilotfile/pilot_registry.hpp"

namespace ftsim::autopilot {

struct GuidanceState {
  double psi_d = 0, cross_track = 0, los_cross_track = 0, along_track = 0;
  int waypoint = 0;
  bool finished = false;
};

class HeadingPilot : public Pilot {
 public:
  HeadingPilot(AutopilotConfig cfg, const PilotContext& ctx);
  void start(const Measurement& m, Commands& cmd) override;
  void update(const Measurement& m, double dt, Commands& cmd) override;
  bool finished() const override { return finished_; }
  std::string finish_reason() const override { return reason_; }
  std::vector<Column> columns() const override;
  void values(std::vector<double>& row) const override;
  std::vector<Event> take_events() override;
  const AutopilotConfig& config() const { return cfg_; }
  std::vector<std::string> warnings() const override { return cfg_.warnings; }

 protected:
  virtual GuidanceState guide(const Measurement& m) = 0;
  void raise(Event e) { events_.push_back(std::move(e)); }
  AutopilotConfig cfg_;
  const ShipModel* model_;
  std::string reason_ = "pilot finished";

 private:
  void set_orders(const Measurement& m, double rudder, double dt, Commands& cmd);
  std::unique_ptr<HeadingController> ctrl_;
  Filter filter_;
  std::optional<SpeedController> speed_;
  std::vector<double> fixed_rps_;
  std::vector<double> fixed_pitch_;  // CPP pitch ratios of the toeren telegraph positions
  GuidanceState g_;
  double desired_speed_ = std::nan("");
  double last_error_ = 0;
  double t_start_ = 0;
  bool finished_ = false;
  std::vector<Event> events_;
};

class CourseControlPilot : public HeadingPilot {
 public:
  CourseControlPilot(AutopilotConfig cfg, const PilotContext& ctx);
  void start(const Measurement& m, Commands& cmd) override;

 protected:
  GuidanceState guide(const Measurement& m) override;

 private:
  double x0_ = 0, y0_ = 0;
};

class TrackControlPilot : public HeadingPilot {
 public:
  TrackControlPilot(AutopilotConfig cfg, const PilotContext& ctx, Track track);
  const LosGuidance& guidance() const { return los_; }

 protected:
  GuidanceState guide(const Measurement& m) override;

 private:
  LosGuidance los_;
};

/// Typed specs of the two (read once from the file by their registered readers).
/// Their editable fields are those of autopilot_fields() (autopilot/io/autopilot_config.hpp).
template <class Self>
struct ConfigSpec : PilotSpec {
  AutopilotConfig config;
  std::optional<RunFrequency> run_frequency() const override {
    if (!config.run_frequency) return std::nullopt;
    return RunFrequency{*config.run_frequency, config.run_frequency_where,
                        config.run_frequency_written};
  }
  std::vector<std::string> field_names() const override { return autopilot_fields().names(); }
  PilotSpecPtr with_field(const std::string& name, double value,
                          const std::string& unit = "") const override {
    auto copy = std::make_shared<Self>(static_cast<const Self&>(*this));
    copy->config = autopilot::with_field(config, name, value, unit);
    return copy;
  }
};
struct CourseControlSpec final : ConfigSpec<CourseControlSpec> {
  std::string type() const override { return "COURSECONTROL"; }
  std::unique_ptr<Pilot> make(const PilotContext& ctx) const override;
};
struct TrackControlSpec final : ConfigSpec<TrackControlSpec> {
  Track track;
  std::string type() const override { return "TRACKCONTROL"; }
  std::unique_ptr<Pilot> make(const PilotContext& ctx) const override;
};

/// The autopilot settings of a COURSECONTROL, TRACKCONTROL or VOLG_BAAN spec; nullptr for the
/// standard manoeuvres.
const AutopilotConfig* config_of(const PilotSpec& spec);

/// The output columns every autopilot pilot writes (see the header comment), in order.
std::vector<Column> autopilot_columns();

/// The track of a track-type autopilot file (its `track` field); InputError if missing.
Track load_config_track(const AutopilotConfig& cfg);
/// Rudder limit used by the controllers: the smallest max_angle of the ship's rudders.
double rudder_limit(const ShipModel& m);

}  // namespace ftsim::autopilot
