#include "ftsim/manoeuvres/pilots.hpp"

#include <cmath>
#include <cstdio>

#include "ftsim/core/units.hpp"
#include "ftsim/pilotfile/pilot_registry.hpp"

namespace ftsim::manoeuvres {

namespace {
std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
}  // namespace

void ManoeuvrePilot::start(const Measurement& m, Commands& cmd) {
  psi0_ = psi_last_ = m.eta[kYaw];
  heading_change_ = 0;
  if (!common_.rps.empty()) cmd.rps = common_.rps;
  if (!common_.pitch.empty()) cmd.pitch = common_.pitch;  // CPP telegraph positions
  if (!common_.initial_rudder.empty()) cmd.rudder = common_.initial_rudder;
  if (!common_.rudder_status.empty()) cmd.rudder_status = common_.rudder_status;
  rudder_order_ = cmd.rudder.empty() ? 0.0 : cmd.rudder.front();
}

void ManoeuvrePilot::update(const Measurement& m, double dt, Commands& cmd) {
  // Unwrapped heading change: sum of wrapped increments (the state's psi may or may not wrap).
  heading_change_ += units::wrap_pi(m.eta[kYaw] - psi_last_);
  psi_last_ = m.eta[kYaw];
  if (finished_) return;
  if (common_.duration && m.t >= *common_.duration - 1e-9) {
    finish("duration reached");
    return;
  }
  if (m.t + 1e-9 < common_.start_time) return;
  const bool first = !started_;
  started_ = true;
  order(m, dt, first, cmd);
}

void ManoeuvrePilot::set_rudder(Commands& cmd, double delta) {
  for (auto& d : cmd.rudder) d = delta;
  rudder_order_ = delta;
}

void ManoeuvrePilot::event(const Measurement& m, const std::string& kind,
                           const std::string& detail) {
  events_.push_back({m.t, kind, detail, m.eta[0], m.eta[1]});
}

std::vector<Column> ManoeuvrePilot::columns() const {
  return {{"rudder_order", "deg"}, {"heading_change", "deg"}};
}

void ManoeuvrePilot::values(std::vector<double>& row) const {
  row.push_back(units::to_deg(rudder_order_));
  row.push_back(units::to_deg(heading_change_));
}

std::vector<Event> ManoeuvrePilot::take_events() {
  std::vector<Event> e;
  e.swap(events_);
  return e;
}

// ITTC 7.5-04-02-01 / IMO MSC.137(76): rudder to +a; each time the heading deviation from the
// initial heading reaches b on the side the rudder is turning to, the rudder is reversed.
void ZigzagPilot::order(const Measurement& m, double, bool first, Commands& cmd) {
  if (first) {
    set_rudder(cmd, side_ * spec_.rudder);
    event(
        m, "rudder_order",
        fmt("rudder %.1f deg ", units::to_deg(spec_.rudder)) + (side_ > 0 ? "starboard" : "port"));
    return;
  }
  if (side_ * heading_change() >= spec_.heading_change) {
    side_ = -side_;
    ++reversals_;
    set_rudder(cmd, side_ * spec_.rudder);
    event(m, "execute",
          "rudder reversal " + std::to_string(reversals_) + " to " +
              (side_ > 0 ? "starboard" : "port") +
              fmt(" at heading change %.2f deg", units::to_deg(heading_change())));
    if (reversals_ >= spec_.executes)
      finish("zigzag completed: " + std::to_string(reversals_) + " rudder reversals");
  }
}

void TurningCirclePilot::order(const Measurement& m, double, bool first, Commands& cmd) {
  if (first) {
    set_rudder(cmd, spec_.side * spec_.rudder);
    event(m, "rudder_order",
          fmt("rudder %.1f deg ", units::to_deg(spec_.rudder)) +
              (spec_.side > 0 ? "starboard" : "port"));
    return;
  }
  const double turned = spec_.side * heading_change();
  for (int k = 0; k < 4; ++k)
    if (!passed_[k] && turned >= units::deg(90.0 * (k + 1))) {
      passed_[k] = true;
      event(m, "heading_change", "heading changed " + std::to_string(90 * (k + 1)) + " deg");
    }
  if (turned >= spec_.end_heading_change)
    finish(fmt("turning circle completed: heading change %.0f deg",
               units::to_deg(spec_.end_heading_change)));
}

void RudderStepPilot::order(const Measurement& m, double, bool first, Commands& cmd) {
  if (!first) return;
  set_rudder(cmd, spec_.side * spec_.rudder);
  event(m, "rudder_order",
        fmt("rudder step %.1f deg ", units::to_deg(spec_.rudder)) +
            (spec_.side > 0 ? "starboard" : "port"));
}

void SpeedChangePilot::order(const Measurement& m, double dt, bool first, Commands& cmd) {
  const double u = m.nu_r[kSurge];
  if (first) {
    if (spec_.target_pitch_ratio) {
      // controllable pitch: the shaft rate stays; the main propellers' pitch is ordered
      for (std::size_t i = 0; ship_ && i < cmd.pitch.size(); ++i)
        if (ship_->propellers[i].is_main()) cmd.pitch[i] = *spec_.target_pitch_ratio;
      event(m, "engine_order", fmt("propeller pitch to P/D %.4g", *spec_.target_pitch_ratio));
    } else if (ship_) {
      ship_->set_main_rps(cmd.rps, spec_.target_rps);
      event(m, "engine_order", fmt("propellers to %.3f rps", spec_.target_rps));
    } else {
      for (auto& n : cmd.rps) n = spec_.target_rps;
      event(m, "engine_order", fmt("propellers to %.3f rps", spec_.target_rps));
    }
    u_last_ = u;
    return;
  }
  if (stop_) {
    if (u <= spec_.end_speed)
      finish(fmt("stopped: speed through the water below %.3f m/s", spec_.end_speed));
  } else {
    const double a = (u - u_last_) / dt;
    steady_for_ = std::abs(a) < spec_.steady_accel ? steady_for_ + dt : 0.0;
    if (steady_for_ >= spec_.steady_window)
      finish(fmt("steady speed reached (|du/dt| < %.2g m/s2)", spec_.steady_accel));
  }
  u_last_ = u;
}

namespace {
/// Where a code-built spec's ship checks point to (a file-read spec was checked by its reader).
SourceLocation spec_location(const PilotSpec& s) { return {"<" + s.type() + " spec>", 0, ""}; }
}  // namespace

namespace {
/// A spec read from a file without the ship: made from its copy resolved on ctx.model.
template <class Spec>
std::unique_ptr<Pilot> made_resolved(const Spec& s, const PilotContext& ctx) {
  return (ctx.model ? s.for_ship(*ctx.model) : as_read_without_ship(s))->make(ctx);
}
}  // namespace

std::unique_ptr<Pilot> ZigzagSpec::make(const PilotContext& ctx) const {
  if (common.file) return made_resolved(*this, ctx);
  check_ranges(*this, spec_location(*this));
  if (ctx.model) check_against_ship(common, rudder, std::nullopt, *ctx.model, spec_location(*this));
  return std::make_unique<ZigzagPilot>(*this);
}
std::unique_ptr<Pilot> TurningCircleSpec::make(const PilotContext& ctx) const {
  if (common.file) return made_resolved(*this, ctx);
  check_ranges(*this, spec_location(*this));
  if (ctx.model) check_against_ship(common, rudder, std::nullopt, *ctx.model, spec_location(*this));
  return std::make_unique<TurningCirclePilot>(*this);
}
std::unique_ptr<Pilot> RudderStepSpec::make(const PilotContext& ctx) const {
  if (common.file) return made_resolved(*this, ctx);
  check_ranges(*this, spec_location(*this));
  if (ctx.model) check_against_ship(common, rudder, std::nullopt, *ctx.model, spec_location(*this));
  return std::make_unique<RudderStepPilot>(*this);
}
std::unique_ptr<Pilot> SpeedChangeSpec::make(const PilotContext& ctx) const {
  if (common.file) return made_resolved(*this, ctx);
  check_ranges(*this, spec_location(*this));
  // The manoeuvre's options against each other and the approach (docs/bad_inputs.md): a STOP
  // whose end speed is not below the approach speed would "stop" at its first tick; one that
  // orders a rate above the approach rate would never slow down.
  if (stop && ctx.approach_speed > 0 && !(end_speed < ctx.approach_speed))
    throw InputError(spec_location(*this),
                     "end_speed " + std::to_string(end_speed) +
                         " m/s is not below the approach speed " +
                         std::to_string(ctx.approach_speed) +
                         " m/s: the STOP would end at its first tick (--end-speed, end_speed)");
  if (stop && !target_pitch_ratio && ctx.approach_speed > 0 && ctx.approach_rps > 0 &&
      target_rps >= ctx.approach_rps)
    throw InputError(spec_location(*this),
                     "the STOP orders " + std::to_string(target_rps) +
                         " rps, not below the approach rate " + std::to_string(ctx.approach_rps) +
                         " rps: the ship would not slow down (order 0 or astern: --rps, rps)");
  if (ctx.model) {
    const SourceLocation w = spec_location(*this);
    if (ctx.model->has_cpp() != target_pitch_ratio.has_value())
      throw InputError(w, ctx.model->has_cpp()
                              ? type() +
                                    " on a ship with controllable-pitch propellers needs a "
                                    "pitch order (toeren rows with a telegraph position; "
                                    "valid: " +
                                    ctx.model->telegraph_pitch_list() +
                                    "): a rate order cannot be followed at constant shaft rate"
                              : type() +
                                    " has a pitch order but the ship's propellers are "
                                    "fixed-pitch");
    check_against_ship(common, std::nullopt,
                       target_pitch_ratio ? std::nullopt : std::optional<double>(target_rps),
                       *ctx.model, w);
  }
  return std::make_unique<SpeedChangePilot>(*this, stop, ctx.model);
}

namespace {
template <class Spec>
PilotReader reader(Spec (*read)(const io::XmlSection&, const ShipModel*)) {
  // Without a ship (a scenario's load) what needs it is kept for for_ship (prepare).
  return [read](const io::XmlSection& f, const PilotContext& ctx) -> PilotSpecPtr {
    if (!ctx.model) return read_manoeuvre_for_later(f);
    return std::make_shared<Spec>(read(f, ctx.model));
  };
}
const PilotRegistrar kZigzag("ZIGZAG", reader(read_zigzag));
const PilotRegistrar kTurn("TURNINGCIRCLE", reader(read_turning_circle));
const PilotRegistrar kStep("RUDDERSTEP", reader(read_rudder_step));
const PilotRegistrar kAccel("ACCELERATION", reader(read_acceleration));
const PilotRegistrar kStop("STOP", reader(read_stop));
}  // namespace

}  // namespace ftsim::manoeuvres
