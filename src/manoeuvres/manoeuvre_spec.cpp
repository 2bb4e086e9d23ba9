#include "ftsim/manoeuvres/manoeuvre_spec.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <set>
#include <type_traits>

#include "ftsim/core/text.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/io/xml_writer.hpp"
#include "ftsim/pilotfile/spec_fields.hpp"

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

CommonSpec read_common(const io::XmlSection& f) {
  CommonSpec s;
  CommonSpec::FromFile& file = s.file.emplace();
  file.section = f.where();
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
  // position of a controllable-pitch propeller: resolve_common, on the ship).
  if (const auto* t = f.find_table("toeren")) {
    file.toeren = true;
    file.toeren_table = t->where();
    for (std::size_t r = 0; r < t->rows(); ++r) {
      check_row_number(*t, r, {"nr", "nr_thruster", "nr_schroef", "nr_thr"});
      s.rps.push_back(t->number(r, "toeren", "1/s", "rps"));
      SourceLocation w = t->where(r);
      w.element += ", column 'toeren'";
      file.toeren_cells.push_back(io::parse_real(t->cells.at(r).at(*t->find_col("toeren")), w));
      file.toeren_where.push_back(w);
      for (const char* kind : {"type", "soort", "kind"})
        if (t->find_col(kind)) t->integer(r, kind);  // thruster type code: main propeller only
    }
    if (f.has("AANTAL_THRUSTERS") &&
        f.integer("AANTAL_THRUSTERS") != static_cast<long>(s.rps.size()))
      throw InputError(t->where(),
                       "AANTAL_THRUSTERS = " + std::to_string(f.integer("AANTAL_THRUSTERS")) +
                           " but " + std::to_string(s.rps.size()) + " toeren rows");
  }
  // thesis 10.2.2.3: rudder rows "nr_roer; roerstand; status", roerstand positive to PORT.
  if (const auto* t = f.find_table("roerstand")) {
    file.roerstand = true;
    file.rudder_table = t->where();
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
  }
  return s;
}

/// The file's rows on this ship (what read_common could not know without it): a
/// controllable-pitch propeller's toeren cell is a telegraph position (its pitch ratio; the
/// shaft rate), the numbers of rows must match the ship's propellers and rudders, the rudder
/// order its limits. Without a ship the rows stay rates (the spec as read).
void resolve_common(CommonSpec& s, const ShipModel* ship, std::optional<double> rudder) {
  if (!s.file || !ship) return;
  const CommonSpec::FromFile& file = *s.file;
  if (file.toeren) {
    bool any_cpp = false;
    for (std::size_t r = 0; r < s.rps.size(); ++r) {
      const PropellerSpec* p = r < ship->propellers.size() ? &ship->propellers[r] : nullptr;
      if (p && p->is_cpp()) {
        const double cell = file.toeren_cells[r];
        s.pitch.push_back(ship->telegraph_pitch_ratio(cell, file.toeren_where[r]));
        s.telegraph.push_back(static_cast<int>(cell));
        s.rps[r] = p->shaft_rps;
        any_cpp = true;
      } else {
        s.pitch.push_back(p ? p->design_pitch_ratio : 0.0);
        s.telegraph.push_back(0);
      }
    }
    if (!any_cpp) {
      s.pitch.clear();
      s.telegraph.clear();
    }
    if (!ship->propellers.empty() && s.rps.size() != ship->propellers.size())
      throw InputError(file.toeren_table,
                       std::to_string(s.rps.size()) + " toeren rows but the ship has " +
                           std::to_string(ship->propellers.size()) + " propellers");
  }
  if (file.roerstand && s.initial_rudder.size() != ship->rudders.size())
    throw InputError(file.rudder_table, std::to_string(s.initial_rudder.size()) +
                                            " rudder rows but the ship has " +
                                            std::to_string(ship->rudders.size()) + " rudders");
  if (rudder)
    for (const auto& rs : ship->rudders)
      if (*rudder > rs.max_angle + 1e-12)
        throw InputError(file.rudder_field,
                         "rudder angle " + std::to_string(units::to_deg(*rudder)) +
                             " deg exceeds the ship's maximum " +
                             std::to_string(units::to_deg(rs.max_angle)) + " deg");
}

/// Rudder magnitude and side: `rudder_angle` (magnitude) + `side`, or the thesis's signed
/// `roerstand` coeff (positive to port). Checked against the ship's rudder limit by
/// resolve_common.
void read_rudder(const io::XmlSection& f, CommonSpec& c, double& rudder, int& side) {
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
  c.file->rudder_field = f.where(mag ? *mag : *sgn);
}

void check_type(const io::XmlSection& f, const char* type) {
  if (manoeuvre_type(f) != type)
    throw InputError(f.where(f.require("type_auto")),
                     "expected type_auto " + std::string(type) + ", found " + manoeuvre_type(f));
}

/// ACCELERATION / STOP: the target of the file's rate field or toeren rows on this ship. On a
/// ship with controllable-pitch propellers the pitch of the toeren rows' telegraph position (all
/// main propellers alike; a rate field is an error), else the rate (`rps` / `rpm` field, or the
/// toeren rows, all equal). Without a ship: the rate.
void resolve_speed(SpeedChangeSpec& s, const ShipModel* ship) {
  if (!s.common.file) return;
  const CommonSpec::FromFile& file = *s.common.file;
  const CommonSpec& c = s.common;
  const std::string type = s.type();
  if (ship && ship->has_cpp()) {
    if (file.rate)
      throw InputError(file.rate->second,
                       "the ship's main propellers are controllable-pitch at a constant shaft "
                       "rate: a rate order cannot be followed; give the order as toeren rows with "
                       "a telegraph position (valid: " +
                           ship->telegraph_pitch_list() + ")");
    std::optional<double> pd;
    for (std::size_t k = 0; k < c.telegraph.size(); ++k) {
      if (c.telegraph[k] == 0 || !ship->propellers[k].is_main()) continue;
      if (pd && c.pitch[k] != *pd)
        throw InputError(file.section, "toeren rows give different telegraph positions; " + type +
                                           " sets one for all main propellers");
      pd = c.pitch[k];
    }
    if (!pd)
      throw InputError(file.section, type +
                                         " on a ship with controllable-pitch propellers needs the "
                                         "toeren rows with a telegraph position (thesis "
                                         "10.2.2.2; valid: " +
                                         ship->telegraph_pitch_list() + ")");
    s.target_pitch_ratio = pd;
    s.target_rps = ship->propellers[0].shaft_rps;
    return;
  }
  if (file.rate && !c.rps.empty())
    throw InputError(file.rate->second,
                     "give the propeller rate either as a field or as toeren rows");
  std::optional<double> n;
  if (file.rate) n = file.rate->first;
  if (!file.rate && !c.rps.empty()) {
    for (double r : c.rps)
      if (r != c.rps.front())
        throw InputError(file.section, "toeren rows differ; this manoeuvre sets one rate for all");
    n = c.rps.front();
  }
  if (!s.stop && !n)
    throw InputError(file.section,
                     "missing required field 'rps' (or toeren rows) for ACCELERATION");
  s.target_rps = n.value_or(0.0);
  if (ship) check_against_ship({}, std::nullopt, s.target_rps, *ship, file.section);
}

/// The rps / rpm field of ACCELERATION / STOP, kept for resolve_speed.
void read_rate(const io::XmlSection& f, CommonSpec& c) {
  if (const auto* rps = one_of(f, {"rps", "rpm", "propeller_rate"}))
    c.file->rate.emplace(f.real(rps->name, "1/s", lower(rps->name) == "rpm" ? "rpm" : "rps"),
                         f.where(*rps));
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

namespace {

ZigzagSpec zigzag_from(const io::XmlSection& f) {
  check_type(f, "ZIGZAG");
  check_fields(
      f, {"rudder_angle", "roerhoek", "roerstand", "side", "first_side", "kant", "heading_change",
          "koersverandering", "executes", "reversals", "aantal_wissels"});
  ZigzagSpec s;
  s.common = read_common(f);
  read_rudder(f, s.common, s.rudder, s.side);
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

TurningCircleSpec turning_circle_from(const io::XmlSection& f) {
  check_type(f, "TURNINGCIRCLE");
  check_fields(f, {"rudder_angle", "roerhoek", "roerstand", "side", "first_side", "kant",
                   "end_heading_change"});
  TurningCircleSpec s;
  s.common = read_common(f);
  read_rudder(f, s.common, s.rudder, s.side);
  s.end_heading_change = units::deg(540.0);
  if (f.has("end_heading_change")) {
    s.end_heading_change = f.real("end_heading_change", "rad", "deg");
    if (!(s.end_heading_change >= units::deg(180.0)))
      throw InputError(f.where(f.require("end_heading_change")),
                       "end_heading_change must be at least 180 deg (tactical diameter)");
  }
  return s;
}

RudderStepSpec rudder_step_from(const io::XmlSection& f) {
  check_type(f, "RUDDERSTEP");
  check_fields(f, {"rudder_angle", "roerhoek", "roerstand", "side", "first_side", "kant"});
  RudderStepSpec s;
  s.common = read_common(f);
  read_rudder(f, s.common, s.rudder, s.side);
  return s;
}

SpeedChangeSpec acceleration_from(const io::XmlSection& f) {
  check_type(f, "ACCELERATION");
  check_fields(f, {"rps", "rpm", "propeller_rate", "steady_accel", "steady_window"});
  SpeedChangeSpec s;
  s.common = read_common(f);
  read_rate(f, s.common);
  s.steady_accel = f.real_or("steady_accel", 1e-4, "m/s2");
  s.steady_window = f.real_or("steady_window", 60.0, "s", "s");
  if (!(s.steady_accel > 0) || !(s.steady_window > 0))
    throw InputError(f.where(), "steady_accel and steady_window must be positive");
  return s;
}

SpeedChangeSpec stop_from(const io::XmlSection& f) {
  check_type(f, "STOP");
  check_fields(f, {"rps", "rpm", "propeller_rate", "end_speed"});
  SpeedChangeSpec s;
  s.stop = true;
  s.common = read_common(f);
  read_rate(f, s.common);
  s.end_speed = f.real_or("end_speed", 0.1, "m/s");
  if (!(s.end_speed > 0)) throw InputError(f.where(), "end_speed must be positive");
  return s;
}

/// What the reader kept for the ship, resolved on `ship` (nullptr: as read without one).
template <class Spec>
Spec resolved(Spec s, const ShipModel* ship) {
  if constexpr (std::is_same_v<Spec, SpeedChangeSpec>) {
    resolve_common(s.common, ship, std::nullopt);
    resolve_speed(s, ship);
  } else {
    resolve_common(s.common, ship, s.rudder);
  }
  s.common.file.reset();
  return s;
}

}  // namespace

ZigzagSpec read_zigzag(const io::XmlSection& f, const ShipModel* ship) {
  return resolved(zigzag_from(f), ship);
}
TurningCircleSpec read_turning_circle(const io::XmlSection& f, const ShipModel* ship) {
  return resolved(turning_circle_from(f), ship);
}
RudderStepSpec read_rudder_step(const io::XmlSection& f, const ShipModel* ship) {
  return resolved(rudder_step_from(f), ship);
}
SpeedChangeSpec read_acceleration(const io::XmlSection& f, const ShipModel* ship) {
  return resolved(acceleration_from(f), ship);
}
SpeedChangeSpec read_stop(const io::XmlSection& f, const ShipModel* ship) {
  return resolved(stop_from(f), ship);
}

PilotSpecPtr read_manoeuvre_for_later(const io::XmlSection& f) {
  const std::string type = manoeuvre_type(f);
  if (type == "ZIGZAG") return std::make_shared<ZigzagSpec>(zigzag_from(f));
  if (type == "TURNINGCIRCLE") return std::make_shared<TurningCircleSpec>(turning_circle_from(f));
  if (type == "RUDDERSTEP") return std::make_shared<RudderStepSpec>(rudder_step_from(f));
  if (type == "ACCELERATION") return std::make_shared<SpeedChangeSpec>(acceleration_from(f));
  if (type == "STOP") return std::make_shared<SpeedChangeSpec>(stop_from(f));
  throw InputError(f.where(f.require("type_auto")), "not a standard manoeuvre: " + type);
}

template <class Spec>
PilotSpecPtr resolved_for(const Spec& s, const ShipModel* ship) {
  if (!s.common.file) return nullptr;
  return std::make_shared<Spec>(resolved(s, ship));
}

PilotSpecPtr ZigzagSpec::for_ship(const ShipModel& ship) const {
  return resolved_for(*this, &ship);
}
PilotSpecPtr TurningCircleSpec::for_ship(const ShipModel& ship) const {
  return resolved_for(*this, &ship);
}
PilotSpecPtr RudderStepSpec::for_ship(const ShipModel& ship) const {
  return resolved_for(*this, &ship);
}
PilotSpecPtr SpeedChangeSpec::for_ship(const ShipModel& ship) const {
  return resolved_for(*this, &ship);
}
PilotSpecPtr as_read_without_ship(const PilotSpec& spec) {
  if (const auto* z = as<ZigzagSpec>(spec)) return resolved_for(*z, nullptr);
  if (const auto* t = as<TurningCircleSpec>(spec)) return resolved_for(*t, nullptr);
  if (const auto* r = as<RudderStepSpec>(spec)) return resolved_for(*r, nullptr);
  if (const auto* c = as<SpeedChangeSpec>(spec)) return resolved_for(*c, nullptr);
  return nullptr;
}

// ---- the editable fields (PilotSpec::with_field): names as in the file, the readers' rules ----

namespace {

template <class Spec>
SpecField<Spec> rudder_field() {
  return {{"rudder_angle", "roerhoek"},
          "rad",
          "deg",
          [](Spec& s, double v, const std::string&, const SourceLocation& w) {
            check_rudder_magnitude(v, w);
            s.rudder = v;
          }};
}
template <class Spec>
std::vector<SpecField<Spec>> common_fields() {
  return {{{"start_time", "starttijd"},
           "s",
           "s",
           [](Spec& s, double v, const std::string&, const SourceLocation& w) {
             if (v < 0) throw InputError(w, "start time must be >= 0");
             s.common.start_time = v;
           }},
          {{"duration", "duur"},
           "s",
           "s",
           [](Spec& s, double v, const std::string&, const SourceLocation& w) {
             if (!(v > 0)) throw InputError(w, "duration must be positive");
             s.common.duration = v;
           }}};
}
template <class Spec>
SpecFields<Spec> table(std::vector<SpecField<Spec>> own) {
  for (auto& f : common_fields<Spec>()) own.push_back(f);
  return SpecFields<Spec>(std::move(own));
}
template <class Spec>
PilotSpecPtr edit(const Spec& s, const SpecFields<Spec>& t, const std::string& name, double value,
                  const std::string& unit) {
  auto copy = std::make_shared<Spec>(s);
  t.set(*copy, s.type(), name, value, unit, {"<" + s.type() + " spec>", 0, ""});
  check_ranges(*copy, {"<" + s.type() + " spec>", 0, "edited field '" + name + "'"});
  return copy;
}

const SpecFields<ZigzagSpec>& zigzag_fields() {
  static const auto t =
      table<ZigzagSpec>({rudder_field<ZigzagSpec>(),
                         {{"heading_change", "koersverandering"},
                          "rad",
                          "deg",
                          [](ZigzagSpec& s, double v, const std::string&, const SourceLocation& w) {
                            if (!(v > 0 && v < units::pi))
                              throw InputError(w, "heading_change must be in (0, 180) deg");
                            s.heading_change = v;
                          }},
                         {{"executes", "reversals", "aantal_wissels"},
                          "-",
                          "",
                          [](ZigzagSpec& s, double v, const std::string&, const SourceLocation& w) {
                            if (!(v >= 1 && v <= 1000) || v != std::floor(v))
                              throw InputError(w, "number of rudder reversals must be 1..1000");
                            s.executes = static_cast<int>(v);
                          }}});
  return t;
}
const SpecFields<TurningCircleSpec>& turning_fields() {
  static const auto t = table<TurningCircleSpec>(
      {rudder_field<TurningCircleSpec>(),
       {{"end_heading_change"},
        "rad",
        "deg",
        [](TurningCircleSpec& s, double v, const std::string&, const SourceLocation& w) {
          if (!(v >= units::deg(180.0)))
            throw InputError(w, "end_heading_change must be at least 180 deg (tactical diameter)");
          s.end_heading_change = v;
        }}});
  return t;
}
const SpecFields<RudderStepSpec>& step_fields() {
  static const auto t = table<RudderStepSpec>({rudder_field<RudderStepSpec>()});
  return t;
}
const SpecFields<SpeedChangeSpec>& speed_fields() {
  auto positive = [](const char* name, double SpeedChangeSpec::*m) {
    return SpecField<SpeedChangeSpec>{
        {name},
        "-",
        "",
        [name, m](SpeedChangeSpec& s, double v, const std::string&, const SourceLocation& w) {
          if (!(v > 0)) throw InputError(w, std::string(name) + " must be positive");
          s.*m = v;
        }};
  };
  static const auto t = [&] {
    auto end_speed = positive("end_speed", &SpeedChangeSpec::end_speed);
    end_speed.si = end_speed.unit = "m/s";
    auto accel = positive("steady_accel", &SpeedChangeSpec::steady_accel);
    accel.si = accel.unit = "m/s2";
    auto window = positive("steady_window", &SpeedChangeSpec::steady_window);
    window.si = window.unit = "s";
    SpecField<SpeedChangeSpec> rps{
        {"rps", "propeller_rate"},
        "1/s",
        "rps",
        [](SpeedChangeSpec& s, double v, const std::string&, const SourceLocation& w) {
          if (!std::isfinite(v)) throw InputError(w, "propeller rate must be finite");
          if (s.common.file) {  // not yet on a ship: the rate field the reader keeps
            s.common.file->rate.emplace(v, w);
          } else {
            if (s.target_pitch_ratio)
              throw InputError(w,
                               "the ship's propellers are controllable-pitch: a rate order "
                               "cannot be followed");
            s.target_rps = v;
          }
        }};
    return table<SpeedChangeSpec>({rps, end_speed, accel, window});
  }();
  return t;
}

}  // namespace

std::vector<std::string> ZigzagSpec::field_names() const { return zigzag_fields().names(); }
std::vector<std::string> TurningCircleSpec::field_names() const { return turning_fields().names(); }
std::vector<std::string> RudderStepSpec::field_names() const { return step_fields().names(); }
std::vector<std::string> SpeedChangeSpec::field_names() const { return speed_fields().names(); }
PilotSpecPtr ZigzagSpec::with_field(const std::string& n, double v, const std::string& u) const {
  return edit(*this, zigzag_fields(), n, v, u);
}
PilotSpecPtr TurningCircleSpec::with_field(const std::string& n, double v,
                                           const std::string& u) const {
  return edit(*this, turning_fields(), n, v, u);
}
PilotSpecPtr RudderStepSpec::with_field(const std::string& n, double v,
                                        const std::string& u) const {
  return edit(*this, step_fields(), n, v, u);
}
PilotSpecPtr SpeedChangeSpec::with_field(const std::string& n, double v,
                                         const std::string& u) const {
  return edit(*this, speed_fields(), n, v, u);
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
