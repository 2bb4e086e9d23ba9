#include "ftsim/scenario/manoeuvre_scenario.hpp"

#include <cmath>
#include <filesystem>

#include "ftsim/core/error.hpp"
#include "ftsim/core/path_checks.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/io/xml_writer.hpp"
#include "ftsim/manoeuvres/manoeuvre_spec.hpp"
#include "ftsim/sim/integrator.hpp"

namespace ftsim {

namespace {

/// The optional rate from rps / rpm (1/s).
std::optional<double> rate(const ManoeuvreRequest& r) {
  if (r.rps && r.rpm) throw InputError("give either --rps or --rpm, not both");
  if (r.rps) return require_finite(*r.rps, "--rps");
  if (r.rpm) return require_finite(*r.rpm, "--rpm") / 60.0;
  return std::nullopt;
}

int side(const std::string& s) {
  return manoeuvres::parse_side(s, {"<command line>", 0, "--first/--side"});
}
double deg(double v, const char* option) { return units::deg(require_finite(v, option)); }

/// The manoeuvre's typed spec (its values are checked when the pilot is made, as for a file).
PilotSpecPtr pilot_spec(const ManoeuvreRequest& r) {
  if (r.kind == "zigzag") {
    if (!r.rudder) throw InputError("zigzag needs the rudder angle --rudder (deg)");
    if (!r.heading) throw InputError("zigzag needs the heading change --heading (deg)");
    auto z = std::make_shared<manoeuvres::ZigzagSpec>();
    z->rudder = deg(*r.rudder, "--rudder");
    z->side = side(r.side);
    z->heading_change = deg(*r.heading, "--heading");
    z->executes = r.executes;
    return z;
  }
  if (r.kind == "turn") {
    auto t = std::make_shared<manoeuvres::TurningCircleSpec>();
    t->rudder = deg(r.rudder.value_or(35.0), "--rudder");
    t->side = side(r.side);
    t->end_heading_change = deg(r.end_heading, "--end-heading");
    return t;
  }
  if (r.kind == "step") {
    auto p = std::make_shared<manoeuvres::RudderStepSpec>();
    p->rudder = deg(r.rudder.value_or(10.0), "--rudder");
    p->side = side(r.side);
    return p;
  }
  if (r.kind == "accel") {
    const auto n = rate(r);
    if (!n) throw InputError("accel needs the ordered propeller rate: --rps or --rpm");
    auto p = std::make_shared<manoeuvres::SpeedChangeSpec>();
    p->target_rps = *n;
    return p;
  }
  if (r.kind == "stop") {
    auto p = std::make_shared<manoeuvres::SpeedChangeSpec>();
    p->stop = true;
    p->target_rps = rate(r).value_or(0.0);
    p->end_speed = require_finite(r.end_speed, "--end-speed");
    return p;
  }
  throw InputError("unknown manoeuvre '" + r.kind + "' (zigzag, turn, step, accel, stop)");
}

}  // namespace

const std::vector<std::string>& manoeuvre_kinds() {
  static const std::vector<std::string> k = {"zigzag", "turn", "step", "accel", "stop"};
  return k;
}

Scenario manoeuvre_scenario(const ManoeuvreRequest& r, const std::string& autopilot_file) {
  namespace fs = std::filesystem;
  PilotSpecPtr pilot = pilot_spec(r);
  // zigzag, turn and step start from an approach at the given rate; accel and stop order it.
  const bool rps_is_approach = r.kind == "zigzag" || r.kind == "turn" || r.kind == "step";
  Scenario s;
  if (!paths::exists(r.ship))
    throw InputError("--ship: ship folder '" + r.ship + "' does not exist");
  s.ship = r.ship;
  s.name = "command line";
  s.speed = require_finite(r.speed_kn, "--speed-kn") * units::knot;
  if (s.speed < 0) throw InputError("--speed-kn must be >= 0");
  if (rps_is_approach) s.rps = rate(r);
  if (r.depth && r.ukc) throw InputError("give either --depth or --ukc, not both");
  const std::optional<double> depth =
      r.depth ? std::optional<double>(require_finite(*r.depth, "--depth")) : std::nullopt;
  const std::optional<double> ukc =
      r.ukc ? std::optional<double>(require_finite(*r.ukc, "--ukc")) : std::nullopt;
  if (depth && !(*depth > 0)) throw InputError("--depth must be positive");
  s.environment = uniform_environment(depth, ukc, r.depth ? "--depth" : "--ukc");
  s.heading = units::deg(require_finite(r.initial_heading_deg, "--initial-heading"));
  bool known = false;
  for (const auto& n : integrator_names()) known = known || n == r.integrator;
  if (!known)
    throw InputError("--integrator: unknown integrator '" + r.integrator + "' (rk4 | cvode)");
  s.integrator = r.integrator;
  if (r.dt) {
    if (!(require_finite(*r.dt, "--dt") > 0)) throw InputError("--dt must be positive");
    s.dt = r.dt;
  }
  if (r.output_period) s.output_period = require_finite(*r.output_period, "--output-period");
  if (r.duration) {
    if (!(require_finite(*r.duration, "--duration") > 0))
      throw InputError("--duration must be positive");
    s.duration = r.duration;
  } else if (r.kind == "step") {
    s.duration = 600.0;  // a rudder step holds its rudder: default duration 600 s
  }
  s.pilot = std::move(pilot);
  s.autopilot_file = autopilot_file;
  return s;
}

std::string autopilot_xml(const Scenario& s) { return s.pilot ? s.pilot->to_xml() : ""; }

}  // namespace ftsim
