#include "ftsim/scenario/manoeuvre_scenario.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "ftsim/core/error.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/manoeuvres/manoeuvre_spec.hpp"
#include "ftsim/sim/integrator.hpp"

namespace ftsim {

namespace {

double finite(double v, const std::string& option) {
  if (!std::isfinite(v)) throw InputError(option + " must be a finite number");
  return v;
}

std::string coeff(const char* name, const char* unit, const char* type, double v) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "  <coeff name=\"%s\" unit=\"%s\" type=\"%s\" value=\"%.17g\"/>\n",
                name, unit, type, v);
  return buf;
}
std::string coeff_str(const char* name, const std::string& v) {
  return "  <coeff name=\"" + std::string(name) + "\" type=\"string\" value=\"" + v + "\"/>\n";
}

/// The optional rate from rps / rpm (1/s).
std::optional<double> rate(const ManoeuvreRequest& r) {
  if (r.rps && r.rpm) throw InputError("give either --rps or --rpm, not both");
  if (r.rps) return finite(*r.rps, "--rps");
  if (r.rpm) return finite(*r.rpm, "--rpm") / 60.0;
  return std::nullopt;
}

std::string side_name(const std::string& s) {
  return manoeuvres::parse_side(s, {"<command line>", 0, "--first/--side"}) > 0 ? "starboard"
                                                                                : "port";
}

/// The autopilot body of the manoeuvre (its values checked first, as the CLI always did).
std::string body(const ManoeuvreRequest& r) {
  if (r.kind == "zigzag") {
    if (!r.rudder) throw InputError("zigzag needs the rudder angle --rudder (deg)");
    if (!r.heading) throw InputError("zigzag needs the heading change --heading (deg)");
    return coeff_str("type_auto", "ZIGZAG") +
           coeff("rudder_angle", "deg", "real", finite(*r.rudder, "--rudder")) +
           coeff_str("side", side_name(r.side)) +
           coeff("heading_change", "deg", "real", finite(*r.heading, "--heading")) +
           coeff("executes", "-", "integer", r.executes);
  }
  if (r.kind == "turn")
    return coeff_str("type_auto", "TURNINGCIRCLE") +
           coeff("rudder_angle", "deg", "real", finite(r.rudder.value_or(35.0), "--rudder")) +
           coeff_str("side", side_name(r.side)) +
           coeff("end_heading_change", "deg", "real", finite(r.end_heading, "--end-heading"));
  if (r.kind == "step")
    return coeff_str("type_auto", "RUDDERSTEP") +
           coeff("rudder_angle", "deg", "real", finite(r.rudder.value_or(10.0), "--rudder")) +
           coeff_str("side", side_name(r.side));
  if (r.kind == "accel") {
    const auto n = rate(r);
    if (!n) throw InputError("accel needs the ordered propeller rate: --rps or --rpm");
    return coeff_str("type_auto", "ACCELERATION") + coeff("rps", "rps", "real", *n);
  }
  if (r.kind == "stop")
    return coeff_str("type_auto", "STOP") + coeff("rps", "rps", "real", rate(r).value_or(0.0)) +
           coeff("end_speed", "m/s", "real", finite(r.end_speed, "--end-speed"));
  throw InputError("unknown manoeuvre '" + r.kind + "' (zigzag, turn, step, accel, stop)");
}

}  // namespace

const std::vector<std::string>& manoeuvre_kinds() {
  static const std::vector<std::string> k = {"zigzag", "turn", "step", "accel", "stop"};
  return k;
}

Scenario manoeuvre_scenario(const ManoeuvreRequest& r, const std::string& autopilot_file) {
  namespace fs = std::filesystem;
  const std::string autopilot_body = body(r);
  // zigzag, turn and step start from an approach at the given rate; accel and stop order it.
  const bool rps_is_approach = r.kind == "zigzag" || r.kind == "turn" || r.kind == "step";
  Scenario s;
  if (!fs::exists(r.ship)) throw InputError("--ship: ship folder '" + r.ship + "' does not exist");
  s.ship = r.ship;
  s.name = "command line";
  s.speed = finite(r.speed_kn, "--speed-kn") * units::knot;
  if (s.speed < 0) throw InputError("--speed-kn must be >= 0");
  if (rps_is_approach) s.rps = rate(r);
  if (r.depth && r.ukc) throw InputError("give either --depth or --ukc, not both");
  const std::optional<double> depth =
      r.depth ? std::optional<double>(finite(*r.depth, "--depth")) : std::nullopt;
  const std::optional<double> ukc =
      r.ukc ? std::optional<double>(finite(*r.ukc, "--ukc")) : std::nullopt;
  if (depth && !(*depth > 0)) throw InputError("--depth must be positive");
  s.environment = uniform_environment(depth, ukc, r.depth ? "--depth" : "--ukc");
  s.heading = units::deg(finite(r.initial_heading_deg, "--initial-heading"));
  bool known = false;
  for (const auto& n : integrator_names()) known = known || n == r.integrator;
  if (!known)
    throw InputError("--integrator: unknown integrator '" + r.integrator + "' (rk4 | cvode)");
  s.integrator = r.integrator;
  if (r.dt) {
    if (!(finite(*r.dt, "--dt") > 0)) throw InputError("--dt must be positive");
    s.dt = r.dt;
  }
  if (r.output_period) s.output_period = finite(*r.output_period, "--output-period");
  if (r.duration) {
    if (!(finite(*r.duration, "--duration") > 0)) throw InputError("--duration must be positive");
    s.duration = r.duration;
  } else if (r.kind == "step") {
    s.duration = 600.0;  // a rudder step holds its rudder: default duration 600 s
  }
  s.autopilot =
      io::parse_xml("<autopilot>\n" + autopilot_body + "</autopilot>\n", "<command line>");
  s.autopilot_file = autopilot_file;
  return s;
}

std::string autopilot_xml(const io::XmlSection& autopilot) {
  std::string xml = "<autopilot>\n";
  for (const auto& k : autopilot.coeffs)
    xml += "  <coeff name=\"" + k.name + "\"" + (k.unit.empty() ? "" : " unit=\"" + k.unit + "\"") +
           (k.type.empty() ? "" : " type=\"" + k.type + "\"") + " value=\"" + k.value + "\"/>\n";
  xml += "</autopilot>\n";
  return xml;
}

}  // namespace ftsim
