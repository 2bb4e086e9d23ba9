#include "ftsim/manoeuvres/manoeuvre_spec.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <set>

#include "ftsim/core/text.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/io/xml_writer.hpp"

namespace ftsim::manoeuvres {

namespace {

/// A thruster / rudder row's number column (if the table has one) must be the row's position:
/// the rows are applied in order to propeller / rudder 1, 2, ...
void check_row_number(const io::XmlTable& t, std::size_t r,
                      std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (t.find_col(n)) {
      const long nr = t.integer(r, n);
      if (nr != static_cast<long>(r + 1))
        throw InputError(t.where(r), std::string(n) + " " + std::to_string(nr) + " in row " +
                                         std::to_string(r + 1) +
                                         ": rows must be numbered 1, 2, ... in order");
      return;
    }
}

using text::lower;
using text::upper;
// Thesis autopilot fields that belong to the other autopilot types (COURSECONTROL, TRACKCONTROL,
// speed control; thesis 10.2). A thesis file that carries them next to a standard manoeuvre is
// valid: they are accepted and not used by the manoeuvre.
const std::set<std::string> kOtherAutopilotFields = {
    "heading",         "clookahead",      "waypointselect",  "controllertype",  "strategy",
    "tuningparameter", "coursecontrol_p", "coursecontrol_i", "coursecontrol_d", "fuzzymembership",
    "maxmainerror",    "maxderivederror", "maxpvariation",   "maxivariation",   "maxdvariation",
    "speedcontrol",    "psnelheid",       "isnelheid",       "zelfpropulsie",   "vtrigger",
    "nlimiter",        "nlimiterlow"};

const std::set<std::string> kCommonFields = {
    "type_auto",  "start_time",       "starttijd",     "duration", "duur",
    "vaarlengte", "aantal_thrusters", "aantal_roeren", "name",     "description"};

/// Reject any coeff that is neither a field of this manoeuvre nor a known thesis autopilot field.
void check_fields(const io::XmlSection& f, const std::set<std::string>& own) {
  for (const auto& c : f.coeffs) {
    const std::string n = lower(c.name);
    if (own.count(n) || kCommonFields.count(n) || kOtherAutopilotFields.count(n)) continue;
    std::string known;
    for (const auto& k : kCommonFields) known += (known.empty() ? "" : ", ") + k;
    for (const auto& k : own) known += ", " + k;
    throw InputError(f.where(c), "unknown field '" + c.name + "' for type_auto " +
                                     manoeuvre_type(f) + " (known: " + known + ")");
  }
}

/// The first of several alias names present in the file (at most one may be given).
const io::XmlCoeff* one_of(const io::XmlSection& f, std::initializer_list<const char*> names) {
  const io::XmlCoeff* found = nullptr;
  for (const char* n : names)
    if (const auto* c = f.find(n)) {
      if (found)
        throw InputError(f.where(*c), "field '" + c->name + "' and '" + found->name +
                                          "' mean the same: give only one");
      found = c;
    }
  return found;
}

double real_field(const io::XmlSection& f, const io::XmlCoeff& c, const std::string& si,
                  const std::string& default_unit) {
  return f.real(c.name, si, default_unit);
}

CommonSpec read_common(const io::XmlSection& f, const ShipModel* ship) {
  CommonSpec s;
  if (const auto* c = one_of(f, {"start_time", "starttijd"})) {
    s.start_time = real_field(f, *c, "s", "s");
    if (s.start_time < 0) throw InputError(f.where(*c), "start time must be >= 0");
  }
  const auto* dur = one_of(f, {"duration", "duur"});
  const auto* vl = f.find("vaarlengte");
  if (dur && vl) throw InputError(f.where(*vl), "give either duration or vaarlengte, not both");
  if (dur) s.duration = real_field(f, *dur, "s", "s");
  // thesis 10.2.2.1: vaarlengte = "length of the run in time steps of 0.1 s".
  if (vl) s.duration = 0.1 * f.real(vl->name, "-");
  if (s.duration && !(*s.duration > 0))
    throw InputError(f.where(dur ? *dur : *vl), "duration must be positive");

  // thesis 10.2.2.2: thruster rows "nr; toeren; ..." (toeren in omw/s, or the telegraph
  // position of a controllable-pitch propeller).
  if (const auto* t = f.find_table("toeren")) {
    bool any_cpp = false;
    for (std::size_t r = 0; r < t->rows(); ++r) {
      check_row_number(*t, r, {"nr", "nr_thruster", "nr_schroef", "nr_thr"});
      const PropellerSpec* p = ship && r < ship->propellers.size() ? &ship->propellers[r] : nullptr;
      if (p && p->is_cpp()) {
        t->check_shape();
        SourceLocation w = t->where(r);
        w.element += ", column 'toeren'";
        const double cell = io::parse_real(t->cells.at(r).at(*t->find_col("toeren")), w);
        s.pitch.push_back(ship->telegraph_pitch_ratio(cell, w));
        s.telegraph.push_back(static_cast<int>(cell));
        s.rps.push_back(p->shaft_rps);
        any_cpp = true;
      } else {
        s.rps.push_back(t->number(r, "toeren", "1/s", "rps"));
        s.pitch.push_back(p ? p->design_pitch_ratio : 0.0);
        s.telegraph.push_back(0);
      }
      for (const char* kind : {"type", "soort", "kind"})
        if (t->find_col(kind)) t->integer(r, kind);  // thruster type code: main propeller only
    }
    if (!any_cpp) {
      s.pitch.clear();
      s.telegraph.clear();
    }
    if (f.has("AANTAL_THRUSTERS") &&
        f.integer("AANTAL_THRUSTERS") != static_cast<long>(s.rps.size()))
      throw InputError(t->where(),
                       "AANTAL_THRUSTERS = " + std::to_string(f.integer("AANTAL_THRUSTERS")) +
                           " but " + std::to_string(s.rps.size()) + " toeren rows");
    if (ship && !ship->propellers.empty() && s.rps.size() != ship->propellers.size())
      throw InputError(t->where(), std::to_string(s.rps.size()) + " toeren rows but the ship has " +
                                       std::to_string(ship->propellers.size()) + " propellers");
  }
  // thesis 10.2.2.3: rudder rows "nr_roer; roerstand; status", roerstand positive to PORT.
  if (const auto* t = f.find_table("roerstand")) {
    for (std::size_t r = 0; r < t->rows(); ++r) {
      check_row_number(*t, r, {"nr_roer", "nr"});
      s.initial_rudder.push_back(-t->number(r, "roerstand", "rad", "deg"));  // port+ -> stb+
      const long st = t->find_col("status") ? t->integer(r, "status") : 2;
      if (st < 0 || st > 2)
        throw InputError(t->where(r),
                         "rudder status must be 0, 1 or 2, found " + std::to_string(st));
      s.rudder_status.push_back(static_cast<int>(st));
    }
    if (f.has("AANTAL_ROEREN") &&
        f.integer("AANTAL_ROEREN") != static_cast<long>(s.initial_rudder.size()))
      throw InputError(t->where(), "AANTAL_ROEREN = " + std::to_string(f.integer("AANTAL_ROEREN")) +
                                       " but " + std::to_string(s.initial_rudder.size()) +
                                       " rudder rows");
    if (ship && s.initial_rudder.size() != ship->rudders.size())
      throw InputError(t->where(), std::to_string(s.initial_rudder.size()) +
                                       " rudder rows but the ship has " +
                                       std::to_string(ship->rudders.size()) + " rudders");
  }
  return s;
}

/// Rudder magnitude and side: `rudder_angle` (magnitude) + `side`, or the thesis's signed
/// `roerstand` coeff (positive to port). Checked against the ship's rudder limit.
void read_rudder(const io::XmlSection& f, const ShipModel* ship, double& rudder, int& side) {
  const auto* mag = one_of(f, {"rudder_angle", "roerhoek"});
  const auto* sgn = f.find("roerstand");
  const auto* sd = one_of(f, {"side", "first_side", "kant"});
  if (mag && sgn)
    throw InputError(f.where(*sgn), "give either rudder_angle or roerstand, not both");
  if (!mag && !sgn)
    throw InputError(f.where(),
                     "missing required field 'rudder_angle' (or the thesis's signed "
                     "'roerstand', positive to port) in <" +
                         f.tag + ">");
  if (mag) {
    rudder = real_field(f, *mag, "rad", "deg");
    if (rudder <= 0)
      throw InputError(f.where(*mag), "rudder_angle is a magnitude > 0; the side goes in 'side'");
    side = sd ? parse_side(sd->value, f.where(*sd)) : +1;
  } else {
    const double r = -real_field(f, *sgn, "rad", "deg");  // positive to port -> starboard helm +
    if (r == 0) throw InputError(f.where(*sgn), "roerstand must not be 0 for this manoeuvre");
    if (sd) throw InputError(f.where(*sd), "the sign of roerstand gives the side: drop 'side'");
    rudder = std::abs(r);
    side = r > 0 ? +1 : -1;
  }
  if (ship)
    for (const auto& rs : ship->rudders)
      if (rudder > rs.max_angle + 1e-12)
        throw InputError(f.where(mag ? *mag : *sgn),
                         "rudder angle " + std::to_string(units::to_deg(rudder)) +
                             " deg exceeds the ship's maximum " +
                             std::to_string(units::to_deg(rs.max_angle)) + " deg");
}

void check_type(const io::XmlSection& f, const char* type) {
  if (manoeuvre_type(f) != type)
    throw InputError(f.where(f.require("type_auto")),
                     "expected type_auto " + std::string(type) + ", found " + manoeuvre_type(f));
}

/// ACCELERATION / STOP on a ship with controllable-pitch propellers: the pitch of the toeren
/// rows' telegraph position (all main propellers alike); a rate field is an error.
std::optional<double> target_pitch(const io::XmlSection& f, const CommonSpec& c,
                                   const ShipModel* ship, const std::string& type) {
  if (!ship || !ship->has_cpp()) return std::nullopt;
  if (const auto* rps = one_of(f, {"rps", "rpm", "propeller_rate"}))
    throw InputError(f.where(*rps),
                     "the ship's main propellers are controllable-pitch at a constant shaft rate: "
                     "a rate order cannot be followed; give the order as toeren rows with a "
                     "telegraph position (valid: " +
                         ship->telegraph_pitch_list() + ")");
  std::optional<double> pd;
  for (std::size_t k = 0; k < c.telegraph.size(); ++k) {
    if (c.telegraph[k] == 0 || !ship->propellers[k].is_main()) continue;
    if (pd && c.pitch[k] != *pd)
      throw InputError(f.where(), "toeren rows give different telegraph positions; " + type +
                                      " sets one for all main propellers");
    pd = c.pitch[k];
  }
  if (!pd)
    throw InputError(f.where(), type +
                                    " on a ship with controllable-pitch propellers needs the "
                                    "toeren rows with a telegraph position (thesis 10.2.2.2; "
                                    "valid: " +
                                    ship->telegraph_pitch_list() + ")");
  return pd;
}

/// Target propeller rate: `rps` (or `rpm`) coeff, else the thesis toeren rows (all equal).
std::optional<double> target_rps(const io::XmlSection& f, const CommonSpec& c) {
  const auto* rps = one_of(f, {"rps", "rpm", "propeller_rate"});
  if (rps && !c.rps.empty())
    throw InputError(f.where(*rps), "give the propeller rate either as a field or as toeren rows");
  if (rps) return f.real(rps->name, "1/s", lower(rps->name) == "rpm" ? "rpm" : "rps");
  if (!c.rps.empty()) {
    for (double n : c.rps)
      if (n != c.rps.front())
        throw InputError(f.where(), "toeren rows differ; this manoeuvre sets one rate for all");
    return c.rps.front();
  }
  return std::nullopt;
}

}  // namespace

std::string manoeuvre_type(const io::XmlSection& file) {
  std::string v = file.require("type_auto").value;
  return upper(v);
}

int parse_side(const std::string& text, const SourceLocation& where) {
  const std::string s = lower(text);
  if (s == "starboard" || s == "sb" || s == "stb" || s == "stbd" || s == "stuurboord" || s == "s")
    return +1;
  if (s == "port" || s == "bb" || s == "bakboord" || s == "p" || s == "ps") return -1;
  throw InputError(where, "unknown side '" + text + "' (expected starboard/SB or port/BB)");
}

ZigzagSpec read_zigzag(const io::XmlSection& f, const ShipModel* ship) {
  check_type(f, "ZIGZAG");
  check_fields(
      f, {"rudder_angle", "roerhoek", "roerstand", "side", "first_side", "kant", "heading_change",
          "koersverandering", "executes", "reversals", "aantal_wissels"});
  ZigzagSpec s;
  s.common = read_common(f, ship);
  read_rudder(f, ship, s.rudder, s.side);
  const auto* b = one_of(f, {"heading_change", "koersverandering"});
  if (!b) throw InputError(f.where(), "missing required field 'heading_change' (zigzag b, deg)");
  s.heading_change = real_field(f, *b, "rad", "deg");
  if (!(s.heading_change > 0 && s.heading_change < units::pi))
    throw InputError(f.where(*b), "heading_change must be in (0, 180) deg");
  if (const auto* e = one_of(f, {"executes", "reversals", "aantal_wissels"})) {
    const long n = f.integer(e->name);
    if (n < 1 || n > 1000)
      throw InputError(f.where(*e), "number of rudder reversals must be 1..1000");
    s.executes = static_cast<int>(n);
  }
  return s;
}

TurningCircleSpec read_turning_circle(const io::XmlSection& f, const ShipModel* ship) {
  check_type(f, "TURNINGCIRCLE");
  check_fields(f, {"rudder_angle", "roerhoek", "roerstand", "side", "first_side", "kant",
                   "end_heading_change"});
  TurningCircleSpec s;
  s.common = read_common(f, ship);
  read_rudder(f, ship, s.rudder, s.side);
  s.end_heading_change = units::deg(540.0);
  if (f.has("end_heading_change")) {
    s.end_heading_change = f.real("end_heading_change", "rad", "deg");
    if (!(s.end_heading_change >= units::deg(180.0)))
      throw InputError(f.where(f.require("end_heading_change")),
                       "end_heading_change must be at least 180 deg (tactical diameter)");
  }
  return s;
}

RudderStepSpec read_rudder_step(const io::XmlSection& f, const ShipModel* ship) {
  check_type(f, "RUDDERSTEP");
  check_fields(f, {"rudder_angle", "roerhoek", "roerstand", "side", "first_side", "kant"});
  RudderStepSpec s;
  s.common = read_common(f, ship);
  read_rudder(f, ship, s.rudder, s.side);
  return s;
}

SpeedChangeSpec read_acceleration(const io::XmlSection& f, const ShipModel* ship) {
  check_type(f, "ACCELERATION");
  check_fields(f, {"rps", "rpm", "propeller_rate", "steady_accel", "steady_window"});
  SpeedChangeSpec s;
  s.common = read_common(f, ship);
  s.target_pitch_ratio = target_pitch(f, s.common, ship, "ACCELERATION");
  const auto n = s.target_pitch_ratio ? std::optional<double>(ship->propellers[0].shaft_rps)
                                      : target_rps(f, s.common);
  if (!n)
    throw InputError(f.where(), "missing required field 'rps' (or toeren rows) for ACCELERATION");
  s.target_rps = *n;
  s.steady_accel = f.real_or("steady_accel", 1e-4, "m/s2");
  s.steady_window = f.real_or("steady_window", 60.0, "s", "s");
  if (!(s.steady_accel > 0) || !(s.steady_window > 0))
    throw InputError(f.where(), "steady_accel and steady_window must be positive");
  if (ship && !s.target_pitch_ratio)
    check_against_ship({}, std::nullopt, s.target_rps, *ship, f.where());
  return s;
}

SpeedChangeSpec read_stop(const io::XmlSection& f, const ShipModel* ship) {
  check_type(f, "STOP");
  check_fields(f, {"rps", "rpm", "propeller_rate", "end_speed"});
  SpeedChangeSpec s;
  s.stop = true;
  s.common = read_common(f, ship);
  s.target_pitch_ratio = target_pitch(f, s.common, ship, "STOP");
  s.target_rps =
      s.target_pitch_ratio ? ship->propellers[0].shaft_rps : target_rps(f, s.common).value_or(0.0);
  s.end_speed = f.real_or("end_speed", 0.1, "m/s");
  if (!(s.end_speed > 0)) throw InputError(f.where(), "end_speed must be positive");
  if (ship && !s.target_pitch_ratio)
    check_against_ship({}, std::nullopt, s.target_rps, *ship, f.where());
  return s;
}

void check_against_ship(const CommonSpec& c, std::optional<double> rudder,
                        std::optional<double> rps, const ShipModel& ship,
                        const SourceLocation& where) {
  if (!c.rps.empty() && !ship.propellers.empty() && c.rps.size() != ship.propellers.size())
    throw InputError(where, std::to_string(c.rps.size()) + " propeller orders but the ship has " +
                                std::to_string(ship.propellers.size()) + " propellers");
  if (ship.has_cpp()) {
    if (!c.rps.empty() && c.telegraph.empty())
      throw InputError(where,
                       "the toeren rows were read as rates, but the ship's main "
                       "propellers are controllable-pitch: their toeren cells are "
                       "telegraph positions (read the file with the ship)");
    if (rps)
      throw InputError(where, "a propeller rate of " + std::to_string(*rps) +
                                  " rps is ordered, but the ship's main propellers are "
                                  "controllable-pitch at a constant shaft rate: give a telegraph "
                                  "position (toeren rows; valid: " +
                                  ship.telegraph_pitch_list() + ")");
  } else if (!c.telegraph.empty()) {
    throw InputError(where,
                     "the toeren rows hold telegraph positions of controllable-pitch "
                     "propellers, but this ship's propellers are fixed-pitch");
  }
  if (!c.initial_rudder.empty() && c.initial_rudder.size() != ship.rudders.size())
    throw InputError(where, std::to_string(c.initial_rudder.size()) +
                                " initial rudder angles but the ship has " +
                                std::to_string(ship.rudders.size()) + " rudders");
  if (rudder)
    for (const auto& rs : ship.rudders)
      if (*rudder > rs.max_angle + 1e-12)
        throw InputError(where, "rudder angle " + std::to_string(units::to_deg(*rudder)) +
                                    " deg exceeds the ship's maximum " +
                                    std::to_string(units::to_deg(rs.max_angle)) + " deg");
  if (rps)
    for (const auto& p : ship.propellers)
      if (p.is_main() && std::abs(*rps) > p.max_rps * (1 + 1e-9))  // the order is to main ones
        throw InputError(where, "propeller rate " + std::to_string(*rps) +
                                    " rps exceeds the ship's maximum " + std::to_string(p.max_rps) +
                                    " rps");
}

// The range checks of the readers, for specs built by code (a reader has made them already, with
// the file's line numbers).
void check_ranges(const ZigzagSpec& s, const SourceLocation& where) {
  check_rudder_magnitude(s.rudder, where);
  if (!(s.heading_change > 0 && s.heading_change < units::pi))
    throw InputError(where, "heading_change must be in (0, 180) deg");
  if (s.executes < 1 || s.executes > 1000)
    throw InputError(where, "number of rudder reversals must be 1..1000");
}
void check_ranges(const TurningCircleSpec& s, const SourceLocation& where) {
  check_rudder_magnitude(s.rudder, where);
  if (!(s.end_heading_change >= units::deg(180.0)))
    throw InputError(where, "end_heading_change must be at least 180 deg (tactical diameter)");
}
void check_ranges(const RudderStepSpec& s, const SourceLocation& where) {
  check_rudder_magnitude(s.rudder, where);
}
void check_ranges(const SpeedChangeSpec& s, const SourceLocation& where) {
  if (!std::isfinite(s.target_rps)) throw InputError(where, "propeller rate must be finite");
  if (s.stop && !(s.end_speed > 0)) throw InputError(where, "end_speed must be positive");
  if (!s.stop && (!(s.steady_accel > 0) || !(s.steady_window > 0)))
    throw InputError(where, "steady_accel and steady_window must be positive");
}
void check_rudder_magnitude(double rudder, const SourceLocation& where) {
  if (!(rudder > 0) || !std::isfinite(rudder))
    throw InputError(where, "rudder_angle is a magnitude > 0; the side goes in 'side'");
}

// ---- the specs in the file dialect (docs/manoeuvres.md) ----

namespace {

class SpecWriter {
 public:
  explicit SpecWriter(const std::string& type) {
    root_.tag = "autopilot";
    text("type_auto", type);
  }
  void text(const std::string& name, const std::string& value) {
    root_.coeffs.push_back({name, "", "string", value, "", 0});
  }
  void real(const std::string& name, const std::string& unit, double value) {
    root_.coeffs.push_back({name, unit, "real", num(value), "", 0});
  }
  void integer(const std::string& name, long value) {
    root_.coeffs.push_back({name, "-", "integer", std::to_string(value), "", 0});
  }
  void common(const CommonSpec& c) {
    if (c.start_time != 0) real("start_time", "s", c.start_time);
    if (c.duration) real("duration", "s", *c.duration);
    if (!c.rps.empty()) {
      io::XmlTable t;
      t.cols = {{"nr", "-", "integer", "", 0}, {"toeren", "rps", "real", "", 0}};
      // a controllable-pitch propeller's row: its telegraph position (thesis 10.2.2.2)
      for (std::size_t k = 0; k < c.rps.size(); ++k)
        t.cells.push_back({std::to_string(k + 1), k < c.telegraph.size() && c.telegraph[k] != 0
                                                      ? std::to_string(c.telegraph[k])
                                                      : num(c.rps[k])});
      root_.tables.push_back(std::move(t));
    }
    if (!c.initial_rudder.empty()) {
      io::XmlTable t;
      t.cols = {{"nr_roer", "-", "integer", "", 0},
                {"roerstand", "deg", "real", "", 0},
                {"status", "-", "integer", "", 0}};
      for (std::size_t k = 0; k < c.initial_rudder.size(); ++k)
        t.cells.push_back({std::to_string(k + 1), num(-units::to_deg(c.initial_rudder[k])),
                           std::to_string(k < c.rudder_status.size() ? c.rudder_status[k] : 2)});
      root_.tables.push_back(std::move(t));
    }
  }
  void rudder(double magnitude, int side) {
    real("rudder_angle", "deg", units::to_deg(magnitude));
    text("side", side > 0 ? "starboard" : "port");
  }
  std::string done() const {
    return io::xml_document(root_, "Written by ftsim for the run beside it (docs/manoeuvres.md)");
  }

 private:
  static std::string num(double v) {  // shortest round trip
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
  }
  io::XmlSection root_;
};

}  // namespace

std::string ZigzagSpec::to_xml() const {
  SpecWriter w(type());
  w.common(common);
  w.rudder(rudder, side);
  w.real("heading_change", "deg", units::to_deg(heading_change));
  w.integer("executes", executes);
  return w.done();
}

std::string TurningCircleSpec::to_xml() const {
  SpecWriter w(type());
  w.common(common);
  w.rudder(rudder, side);
  w.real("end_heading_change", "deg", units::to_deg(end_heading_change));
  return w.done();
}

std::string RudderStepSpec::to_xml() const {
  SpecWriter w(type());
  w.common(common);
  w.rudder(rudder, side);
  return w.done();
}

std::string SpeedChangeSpec::to_xml() const {
  SpecWriter w(type());
  w.common(common);
  if (!target_pitch_ratio) w.real("rps", "rps", target_rps);  // else: the toeren rows
  if (stop) {
    w.real("end_speed", "m/s", end_speed);
  } else {
    w.real("steady_accel", "m/s2", steady_accel);
    w.real("steady_window", "s", steady_window);
  }
  return w.done();
}

}  // namespace ftsim::manoeuvres
