#include "ftsim/autopilot/pilots/heading_pilots.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ftsim/core/units.hpp"

namespace ftsim::autopilot {

double rudder_limit(const ShipModel& m) {
  double lim = std::numeric_limits<double>::infinity();
  for (const auto& r : m.rudders) lim = std::min(lim, r.max_angle);
  if (m.rudders.empty() || !(lim > 0)) throw InputError("the ship has no rudder with a limit > 0");
  return lim;
}

Track load_config_track(const AutopilotConfig& cfg) {
  if (cfg.track_file.empty())
    throw InputError(cfg.type_where,
                     cfg.type_auto +
                         " needs a track and none is given: missing field 'track' in the "
                         "autopilot file (<coeff name=\"track\" type=\"string\" "
                         "value=\"path\"/>), or the ALG entry of the scenario's input_list "
                         "(thesis Table 10.1)");
  return read_track(cfg.track_file);
}

HeadingPilot::HeadingPilot(AutopilotConfig cfg, const PilotContext& ctx)
    : cfg_(std::move(cfg)), model_(ctx.model) {
  if (!model_) throw InputError(cfg_.type_where, "pilot needs a ship model");
  check_against_ship(cfg_, *model_);
  ControllerContext cc{&cfg_, rudder_limit(*model_), model_->particulars.scale};
  ctrl_ = make_heading_controller(cc);
  filter_ = make_filter(cfg_.strategy, cfg_.tuning_parameter);
  if (model_->has_cpp()) {
    // The PI speed controller of thesis 10.2.4 orders a rate (u = Zelfpropulsie x n): a
    // controllable-pitch propeller at its constant shaft rate cannot follow it.
    if (cfg_.speed.enabled)
      throw InputError(cfg_.speed.where,
                       "SpeedControl 1 orders a propeller rate (thesis 10.2.4), but the ship's "
                       "main propellers are controllable-pitch at a constant shaft rate: speed "
                       "control by pitch is not modelled; give SpeedControl 0 and the pitch as "
                       "toeren telegraph positions");
    if (cfg_.controller == ControllerCode::AdaptivePid)
      cfg_.warnings.push_back(
          "ControllerType 10 adapts its gains to the propeller rate (thesis 5.4); the "
          "controllable-pitch propellers turn at their constant shaft rate, so the gains stay "
          "at their values for that rate");
  }
  if (cfg_.speed.enabled) {
    double nmax = 0;
    for (const auto& p : model_->propellers) nmax = std::max(nmax, p.max_rps);
    speed_.emplace(cfg_.speed, nmax);
  }
  if (!cfg_.thrusters.empty()) {
    // a fixed-pitch row's rate, or a CPP's telegraph position (thesis 10.2.2.2)
    const ThrusterOrders o = thruster_orders(cfg_, *model_);
    fixed_rps_ = o.rps;
    fixed_pitch_ = o.pitch;
  } else {
    fixed_rps_.assign(model_->propellers.size(), ctx.approach_rps);
  }
}

void HeadingPilot::start(const Measurement& m, Commands& cmd) {
  t_start_ = m.t;
  cmd.rudder.assign(model_->rudders.size(), 0.0);
  cmd.rudder_status.assign(model_->rudders.size(), 2);
  for (std::size_t i = 0; i < m.act.rudder.size() && i < cmd.rudder.size(); ++i)
    cmd.rudder[i] = m.act.rudder[i];
  for (const auto& r : cfg_.rudders) {
    cmd.rudder[static_cast<std::size_t>(r.nr - 1)] = r.delta;
    cmd.rudder_status[static_cast<std::size_t>(r.nr - 1)] = r.status;
  }
  // Approach rate: keep the actual rates unless the file gives toeren rows.
  cmd.rps = cfg_.thrusters.empty() && !m.act.rps.empty() ? m.act.rps : fixed_rps_;
  if (cfg_.thrusters.empty()) fixed_rps_ = cmd.rps;
  if (!fixed_pitch_.empty()) cmd.pitch = fixed_pitch_;
  if (speed_) {
    speed_->start(model_->mean_main_rps(cmd.rps));
  }
  g_ = guide(m);
  last_error_ = units::wrap_pi(g_.psi_d - m.eta[5]);
  desired_speed_ = table_speed(cfg_.speed.table, g_.along_track);
}

void HeadingPilot::set_orders(const Measurement& m, double rudder, double dt, Commands& cmd) {
  desired_speed_ = table_speed(cfg_.speed.table, g_.along_track);
  for (std::size_t i = 0; i < cmd.rudder.size(); ++i)
    if (cmd.rudder_status.size() <= i || cmd.rudder_status[i] != 0) cmd.rudder[i] = rudder;
  if (speed_) {
    const double n = speed_->update(m.nu_r[0], g_.along_track, dt);
    model_->set_main_rps(cmd.rps, n);
  } else {
    cmd.rps = fixed_rps_;
    if (!fixed_pitch_.empty()) cmd.pitch = fixed_pitch_;
  }
}

void HeadingPilot::update(const Measurement& m, double dt, Commands& cmd) {
  g_ = guide(m);
  last_error_ = units::wrap_pi(g_.psi_d - m.eta[5]);
  if (g_.finished) {
    finished_ = true;
    return;
  }
  if (auto d = cfg_.duration(); d && m.t - t_start_ >= *d - 1e-9) {
    finished_ = true;
    reason_ = "vaarlengte reached";
    return;
  }
  ControlInput in;
  in.raw_error = units::wrap_pi(g_.psi_d - m.eta[5]);
  in.error = filter_.input(in.raw_error);
  in.r = m.nu[5];  // psi_d_dot = 0: the set-point is treated as piecewise constant (de/dt = -r)
  in.n = model_->mean_main_rps(m.act.rps);
  in.dt = dt;
  if (cfg_.limit_feedback)
    for (int l : m.rudder_limit)
      if (l != 0) {
        in.limit = l;  // a rudder that cannot follow limits the whole order
        break;
      }
  const double lim = rudder_limit(*model_);
  const double delta = std::clamp(filter_.output(ctrl_->update(in)), -lim, lim);
  set_orders(m, delta, dt, cmd);
}

std::vector<Column> autopilot_columns() {
  return {{"cross_track", "m"},    {"los_cross_track", "m"},   {"heading_error", "deg"},
          {"along_track", "m"},    {"desired_heading", "deg"}, {"waypoint", "-"},
          {"desired_speed", "m/s"}};
}

std::vector<Column> HeadingPilot::columns() const { return autopilot_columns(); }

void HeadingPilot::values(std::vector<double>& row) const {
  row.insert(row.end(), {g_.cross_track, g_.los_cross_track, units::to_deg(last_error_),
                         g_.along_track, units::to_deg(units::wrap_2pi(g_.psi_d)),
                         static_cast<double>(g_.waypoint), desired_speed_});
}

std::vector<Event> HeadingPilot::take_events() {
  std::vector<Event> out;
  out.swap(events_);
  return out;
}

CourseControlPilot::CourseControlPilot(AutopilotConfig cfg, const PilotContext& ctx)
    : HeadingPilot(std::move(cfg), ctx) {
  if (!cfg_.heading) throw InputError(cfg_.type_where, "COURSECONTROL needs the field 'Heading'");
}

void CourseControlPilot::start(const Measurement& m, Commands& cmd) {
  x0_ = m.eta[0];
  y0_ = m.eta[1];
  HeadingPilot::start(m, cmd);
}

GuidanceState CourseControlPilot::guide(const Measurement& m) {
  GuidanceState g;
  g.psi_d = *cfg_.heading;
  const double tx = std::cos(g.psi_d), ty = std::sin(g.psi_d);
  const double dx = m.eta[0] - x0_, dy = m.eta[1] - y0_;
  g.along_track = dx * tx + dy * ty;
  g.cross_track = tx * dy - ty * dx;  // + = starboard of the course line
  g.los_cross_track = g.cross_track;
  g.waypoint = 0;
  return g;
}

TrackControlPilot::TrackControlPilot(AutopilotConfig cfg, const PilotContext& ctx, Track track)
    : HeadingPilot(std::move(cfg), ctx),
      los_(track.points, LosSettings{ctx.model->particulars.lpp, cfg_.c_look_ahead,
                                     cfg_.waypoint_select, cfg_.vaarlengte.value_or(0.0)}) {
  reason_ = "end of track";
}

GuidanceState TrackControlPilot::guide(const Measurement& m) {
  const LosOutput o = los_.update(m.eta[0], m.eta[1]);
  if (o.switched)
    raise(
        {m.t, "waypoint", "target waypoint " + std::to_string(o.waypoint + 1), m.eta[0], m.eta[1]});
  GuidanceState g;
  g.psi_d = o.psi_los;
  g.cross_track = o.track_distance;
  g.los_cross_track = o.cross_track;
  g.along_track = o.along_track;
  g.waypoint = static_cast<int>(o.waypoint) + 1;
  g.finished = o.finished;
  if (o.finished) raise({m.t, "track_end", "end of track", m.eta[0], m.eta[1]});
  return g;
}

std::unique_ptr<Pilot> CourseControlSpec::make(const PilotContext& ctx) const {
  return std::make_unique<CourseControlPilot>(config, ctx);
}
std::unique_ptr<Pilot> TrackControlSpec::make(const PilotContext& ctx) const {
  return std::make_unique<TrackControlPilot>(config, ctx, track);
}

namespace {

const PilotRegistrar kCourse("COURSECONTROL",
                             [](const io::XmlSection& f, const PilotContext& ctx) -> PilotSpecPtr {
                               auto spec = std::make_shared<CourseControlSpec>();
                               spec->config = read_autopilot_config(f, ctx.base_dir);
                               return spec;
                             });
const PilotRegistrar kTrack("TRACKCONTROL",
                            [](const io::XmlSection& f, const PilotContext& ctx) -> PilotSpecPtr {
                              auto spec = std::make_shared<TrackControlSpec>();
                              spec->config = read_autopilot_config(f, ctx.base_dir);
                              spec->track = load_config_track(spec->config);
                              return spec;
                            });

}  // namespace

}  // namespace ftsim::autopilot
