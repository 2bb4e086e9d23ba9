// Steering from Python (docs/python.md, "Steering from Python"): ftsim.Simulation and
// ftsim.Controller on the handles of the C interface (include/ftsim/c/ftsim.h), opened from
// memory by capi/in_memory.hpp: the same code a C host or an FMU runs, not a second loop. And the
// ship's tables in memory (Ship.tables, Ship.with_factor, Ship.with_table): the ship's files
// parsed once, edited, and loaded by shipfile/ship_loader.hpp's load_ship with a reader, as
// calibration loads its candidates; nothing is written.
#include <nanobind/nanobind.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/shared_ptr.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "ftsim/analysis/calibration.hpp"
#include "ftsim/c/ftsim.h"
#include "ftsim/capi/in_memory.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/io/xml_writer.hpp"
#include "ftsim/scenario/scenario.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "native_ship.hpp"

namespace nb = nanobind;
using namespace nb::literals;
namespace fs = std::filesystem;

namespace ftsim_py {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A status of the C interface as the package's exception (its message is already in the
/// interface's plain terms: no CLI option, no C pointer the Python caller could not have given).
/// The interface's message in the Python API's terms: the state dict's keys for the C struct's
/// fields ("measurement nu_r u" -> "measurement 'u_water'"), set_state for ftsim_ship_set_state.
std::string python_terms(std::string m) {
  static const std::regex water(R"(\b(measurement|state) nu_r (\w+))");
  static const std::regex field(R"(\b(measurement|state) (?:eta|nu) (\w+))");
  static const std::regex call(R"(\bftsim_ship_set_state\b)");
  m = std::regex_replace(m, water, "$1 '$2_water'");
  m = std::regex_replace(m, field, "$1 '$2'");
  return std::regex_replace(m, call, "set_state(...)");
}

void check(ftsim_status st, const std::string& message) {
  switch (st) {
    case FTSIM_OK:
    case FTSIM_ERR_STOPPED:
      return;
    case FTSIM_ERR_INTERNAL:
      throw ftsim::SimulationError(python_terms(message));
    default:
      throw ftsim::InputError(python_terms(message));
  }
}

std::vector<double> doubles(const double* p, int n) { return std::vector<double>(p, p + n); }

/// A measurement as the dict of ftsim.Simulation.state (SI, docs/python.md).
nb::dict state_dict(const ftsim_measurement& m) {
  static const char* eta[6] = {"x", "y", "z", "roll", "pitch", "heading"};
  static const char* nu[6] = {"u", "v", "w", "p", "q", "r"};
  static const char* nur[6] = {"u_water", "v_water", "w_water", "p_water", "q_water", "r_water"};
  nb::dict d;
  d["t"] = m.t;
  for (int k = 0; k < 6; ++k) d[eta[k]] = m.eta[k];
  for (int k = 0; k < 6; ++k) d[nu[k]] = m.nu[k];
  for (int k = 0; k < 6; ++k) d[nur[k]] = m.nu_r[k];
  d["rudder"] = doubles(m.rudder, m.n_rudders);
  d["rudder_limit"] = std::vector<int>(m.rudder_limit, m.rudder_limit + m.n_rudders);
  d["rps"] = doubles(m.rps, m.n_propellers);
  if (m.has_pitch)
    d["pitch_ratio"] = doubles(m.pitch, m.n_propellers);
  else
    d["pitch_ratio"] = nb::none();
  d["depth"] = m.depth;
  d["current_north"] = m.current_north;
  d["current_east"] = m.current_east;
  d["bank_distance_port"] = m.bank_distance_port;
  d["bank_distance_starboard"] = m.bank_distance_starboard;
  return d;
}

double number(const nb::dict& d, const char* key, double fallback, bool required) {
  if (!d.contains(key)) {
    if (required) throw ftsim::InputError(std::string("measurement: no '") + key + "' (required)");
    return fallback;
  }
  nb::handle v = d[key];
  if (v.is_none()) return fallback;
  try {
    return nb::cast<double>(v);
  } catch (const nb::cast_error&) {
    throw ftsim::InputError(std::string("measurement: '") + key + "' must be a number");
  }
}

void vector_into(const nb::dict& d, const char* key, int n, double* out, bool required,
                 const char* what) {
  if (!d.contains(key) || d[key].is_none()) {
    if (required)
      throw ftsim::InputError(std::string(what) + ": no '" + key + "' (required, " +
                              std::to_string(n) + " values)");
    return;
  }
  nb::handle v = d[key];
  std::vector<double> xs;
  try {
    if (PyFloat_Check(v.ptr()) || PyLong_Check(v.ptr()))
      xs.assign(static_cast<std::size_t>(n), nb::cast<double>(v));
    else
      xs = nb::cast<std::vector<double>>(v);
  } catch (const nb::cast_error&) {
    throw ftsim::InputError(std::string(what) + ": '" + key +
                            "' must be a number or a sequence of " + std::to_string(n));
  }
  if (static_cast<int>(xs.size()) != n)
    throw ftsim::InputError(std::string(what) + ": '" + key + "' has " + std::to_string(xs.size()) +
                            " values; the ship has " + std::to_string(n));
  for (int i = 0; i < n; ++i) out[i] = xs[static_cast<std::size_t>(i)];
}

/// A measurement from a state dict (the keys of state_dict; the water-relative velocities, the
/// limits and the environment may be left out).
ftsim_measurement measurement_of(const nb::dict& d, int nr, int np, bool cpp) {
  static const char* eta[6] = {"x", "y", "z", "roll", "pitch", "heading"};
  static const char* nu[6] = {"u", "v", "w", "p", "q", "r"};
  static const char* nur[6] = {"u_water", "v_water", "w_water", "p_water", "q_water", "r_water"};
  ftsim_measurement m;
  ftsim_measurement_init(&m);
  m.t = number(d, "t", 0.0, false);
  for (int k = 0; k < 6; ++k) m.eta[k] = number(d, eta[k], 0.0, k < 2 || k == 5);
  for (int k = 0; k < 6; ++k) m.nu[k] = number(d, nu[k], 0.0, k == 0 || k == 1 || k == 5);
  if (d.contains("u_water") && !d["u_water"].is_none())
    for (int k = 0; k < 6; ++k) m.nu_r[k] = number(d, nur[k], m.nu[k], false);
  m.n_rudders = nr;
  m.n_propellers = np;
  vector_into(d, "rudder", nr, m.rudder, true, "measurement");
  vector_into(d, "rps", np, m.rps, true, "measurement");
  if (d.contains("rudder_limit") && !d["rudder_limit"].is_none()) {
    const auto lim = nb::cast<std::vector<int>>(d["rudder_limit"]);
    if (static_cast<int>(lim.size()) != nr)
      throw ftsim::InputError("measurement: 'rudder_limit' has " + std::to_string(lim.size()) +
                              " values; the ship has " + std::to_string(nr) + " rudders");
    for (int i = 0; i < nr; ++i) m.rudder_limit[i] = lim[static_cast<std::size_t>(i)];
  }
  if (cpp) {
    m.has_pitch = 1;
    vector_into(d, "pitch_ratio", np, m.pitch, true, "measurement");
  }
  m.depth = number(d, "depth", m.depth, false);
  m.current_north = number(d, "current_north", 0.0, false);
  m.current_east = number(d, "current_east", 0.0, false);
  m.bank_distance_port = number(d, "bank_distance_port", m.bank_distance_port, false);
  m.bank_distance_starboard =
      number(d, "bank_distance_starboard", m.bank_distance_starboard, false);
  return m;
}

nb::dict orders_dict(const ftsim_orders& o) {
  nb::dict d;
  d["rudder"] = doubles(o.rudder, o.n_rudders);
  d["rps"] = doubles(o.rps, o.n_propellers);
  d["rudder_status"] = std::vector<int>(o.rudder_status, o.rudder_status + o.n_rudders);
  if (o.has_pitch)
    d["pitch_ratio"] = doubles(o.pitch, o.n_propellers);
  else
    d["pitch_ratio"] = nb::none();
  return d;
}

/// The ship model of a scenario (or a scenario with an in-memory ship) behind an ftsim_ship.
class ShipSim {
 public:
  ShipSim(const ftsim::Scenario& s, const std::optional<Ship>& ship) {
    std::string msg;
    ftsim_status st;
    {
      nb::gil_scoped_release unlocked;
      st = ftsim::capi::ship_open(s, ship ? ship->model : nullptr, &h_, msg);
    }
    check(st, msg);
    check_ship(ftsim_ship_get_info(h_, &info_));
  }
  ShipSim(const ShipSim&) = delete;
  ShipSim& operator=(const ShipSim&) = delete;
  ~ShipSim() { ftsim_ship_close(&h_); }

  nb::dict info() const {
    nb::dict d;
    d["tick"] = info_.tick;
    d["control_period"] = info_.control_period;
    d["duration"] = info_.duration;
    d["lpp"] = info_.lpp;
    d["beam"] = info_.beam;
    d["draft"] = info_.draft;
    d["n_rudders"] = info_.n_rudders;
    d["n_propellers"] = info_.n_propellers;
    d["has_pitch"] = info_.has_pitch != 0;
    return d;
  }

  nb::dict state() {
    ftsim_measurement m;
    check_ship(ftsim_ship_get_state(h_, &m));
    return state_dict(m);
  }

  /// Orders held for dt (s): returns (state, stopped).
  std::pair<nb::dict, bool> step(const std::vector<double>& rudder, const std::vector<double>& rps,
                                 const std::optional<std::vector<double>>& pitch,
                                 const std::vector<int>& rudder_status, double dt) {
    ftsim_orders o{};
    o.n_rudders = info_.n_rudders;
    o.n_propellers = info_.n_propellers;
    if (static_cast<int>(rudder.size()) != info_.n_rudders ||
        static_cast<int>(rudder_status.size()) != info_.n_rudders)
      throw ftsim::InputError("orders: " + std::to_string(rudder.size()) +
                              " rudder angles for a ship with " + std::to_string(info_.n_rudders) +
                              " rudders");
    if (static_cast<int>(rps.size()) != info_.n_propellers)
      throw ftsim::InputError("orders: " + std::to_string(rps.size()) +
                              " propeller rates for a ship with " +
                              std::to_string(info_.n_propellers) + " propellers");
    for (int i = 0; i < o.n_rudders; ++i) {
      o.rudder[i] = rudder[static_cast<std::size_t>(i)];
      o.rudder_status[i] = rudder_status[static_cast<std::size_t>(i)];
    }
    for (int i = 0; i < o.n_propellers; ++i) o.rps[i] = rps[static_cast<std::size_t>(i)];
    if (pitch) {
      if (static_cast<int>(pitch->size()) != info_.n_propellers)
        throw ftsim::InputError("orders: 'pitch_ratio' has " + std::to_string(pitch->size()) +
                                " values; the ship has " + std::to_string(info_.n_propellers) +
                                " propellers");
      o.has_pitch = 1;
      for (int i = 0; i < o.n_propellers; ++i) o.pitch[i] = (*pitch)[static_cast<std::size_t>(i)];
    }
    ftsim_measurement m;
    ftsim_status st;
    {
      nb::gil_scoped_release unlocked;
      st = ftsim_ship_step(h_, &o, dt, &m);
    }
    check_ship(st);
    return {state_dict(m), st == FTSIM_ERR_STOPPED};
  }

  void set_state(const nb::dict& d) {
    const ftsim_measurement m =
        measurement_of(d, info_.n_rudders, info_.n_propellers, info_.has_pitch != 0);
    check_ship(ftsim_ship_set_state(h_, &m));
  }

  nb::dict sample() {
    ftsim_environment e;
    check_ship(ftsim_ship_environment(h_, &e));
    nb::dict d;
    d["depth"] = e.depth;
    d["depth_bow"] = e.depth_bow;
    d["depth_stern"] = e.depth_stern;
    d["water_level"] = e.water_level;
    d["current_north"] = e.current_north;
    d["current_east"] = e.current_east;
    d["wind_speed"] = e.wind_speed;
    d["wind_from"] = e.wind_from;
    d["bank_present"] = e.bank_present != 0;
    d["bank_distance_port"] = e.bank_distance_port;
    d["bank_distance_starboard"] = e.bank_distance_starboard;
    d["bank_toe_port"] = e.bank_toe_port;
    d["bank_toe_starboard"] = e.bank_toe_starboard;
    d["outside_domain"] = e.outside_domain != 0;
    return d;
  }

  std::vector<std::string> events() {
    int n = 0;
    check_ship(ftsim_ship_events(h_, &n));
    std::vector<std::string> out;
    char buf[1024];
    for (int i = 0; i < n; ++i) {
      ftsim_ship_event_text(h_, i, buf, sizeof buf);
      out.emplace_back(buf);
    }
    return out;
  }

  std::string end_reason() const { return ftsim::capi::ship_end_reason(h_); }

 private:
  // The message is read after the call (not evaluated beside it as an argument).
  void check_ship(ftsim_status st) const { check(st, ftsim_ship_message(h_)); }
  ftsim_ship* h_ = nullptr;
  ftsim_ship_info info_{};
};

/// An autopilot behind an ftsim_controller.
class Controller {
 public:
  Controller(const std::string& autopilot_file, const Ship& ship, double origin_x, double origin_y,
             const std::optional<std::string>& track,
             const std::optional<std::string>& environment_scenario, double control_period,
             std::optional<double> approach_rps, int jobs)
      : model_(ship.model) {
    ftsim_controller_options o;
    ftsim_controller_options_init(&o);
    o.origin_x = origin_x;
    o.origin_y = origin_y;
    o.track_file = track ? track->c_str() : nullptr;
    o.environment_scenario = environment_scenario ? environment_scenario->c_str() : nullptr;
    o.control_period = control_period;
    o.approach_rps = approach_rps ? *approach_rps : kNaN;
    o.jobs = jobs;
    std::string msg;
    ftsim_status st;
    {
      nb::gil_scoped_release unlocked;
      st = ftsim::capi::controller_open(autopilot_file, ship.model, &o, &h_, msg);
    }
    check(st, msg);
  }
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;
  ~Controller() { ftsim_controller_close(&h_); }

  /// (orders, finished)
  std::pair<nb::dict, bool> step(double t, const nb::dict& measurement) {
    const ftsim_measurement m =
        measurement_of(measurement, static_cast<int>(model_->rudders.size()),
                       static_cast<int>(model_->propellers.size()), model_->has_cpp());
    ftsim_orders o;
    ftsim_status st;
    {
      nb::gil_scoped_release unlocked;
      st = ftsim_controller_step(h_, t, &m, &o);
    }
    check_controller(st);
    return {orders_dict(o), st == FTSIM_ERR_STOPPED};
  }

  nb::dict status() {
    ftsim_controller_status s;
    check_controller(ftsim_controller_status_get(h_, &s));
    nb::dict d;
    d["cross_track_error"] = s.cross_track_error;
    d["heading_error"] = s.heading_error;
    d["desired_heading"] = s.desired_heading;
    d["along_track"] = s.along_track;
    d["waypoint_index"] = s.waypoint_index;
    d["finished"] = s.finished != 0;
    d["last_control_time"] = s.last_control_time;
    d["control_period"] = s.control_period;
    std::vector<std::string> events, warnings;
    char buf[1024];
    for (int i = 0; i < s.events; ++i) {
      ftsim_controller_event_text(h_, i, buf, sizeof buf);
      events.emplace_back(buf);
    }
    for (int i = 0; i < s.warnings; ++i) {
      ftsim_controller_warning_text(h_, i, buf, sizeof buf);
      warnings.emplace_back(buf);
    }
    d["events"] = events;
    d["warnings"] = warnings;
    return d;
  }

  void set_track(const std::string& file) {
    check_controller(ftsim_controller_set_track(h_, file.c_str()));
  }
  void set_desired_speed(double speed) {
    check_controller(ftsim_controller_set_desired_speed(h_, speed));
  }
  void reset() { check_controller(ftsim_controller_reset(h_)); }

 private:
  void check_controller(ftsim_status st) const { check(st, ftsim_controller_message(h_)); }
  std::shared_ptr<const ftsim::ShipModel> model_;
  ftsim_controller* h_ = nullptr;
};

// ------------------------------------------------------------------ tables in memory

/// The files the ship was loaded from (edited, or parsed from its folder now).
ftsim::analysis::ShipFiles files_of(const Ship& s) {
  if (s.edited) return *s.edited;
  if (!fs::is_directory(s.folder))
    throw ftsim::InputError("ship '" + s.folder +
                            "': tables are read from a ship folder (with ship.xml), not a file");
  return ftsim::analysis::load_ship_files(s.folder);
}

void collect_tables(const ftsim::io::XmlSection& sec, const std::string& file,
                    std::vector<std::pair<std::string, const ftsim::io::XmlTable*>>& out) {
  for (const auto& t : sec.tables)
    if (!t.name.empty()) out.emplace_back(file, &t);
  for (const auto& sub : sec.sections) collect_tables(sub, file, out);
}

template <class F>
int each_table(ftsim::io::XmlSection& sec, const std::string& name, F&& f) {
  int n = 0;
  for (auto& t : sec.tables)
    if (t.name == name) {
      f(t);
      ++n;
    }
  for (auto& sub : sec.sections) n += each_table(sub, name, f);
  return n;
}

double cell_value(const std::string& c) {
  const char* b = c.c_str();
  while (*b == ' ' || *b == '\t') ++b;
  char* end = nullptr;
  const double v = std::strtod(b, &end);
  if (end == b) return kNaN;
  while (*end == ' ' || *end == '\t') ++end;
  return *end ? kNaN : v;
}

std::string cell_text(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// A ship loaded from edited files, nothing written (the calibration's ship_with).
Ship ship_from(const Ship& base, ftsim::analysis::ShipFiles files) {
  auto shared = std::make_shared<const ftsim::analysis::ShipFiles>(std::move(files));
  const fs::path dir(base.folder);
  std::shared_ptr<const ftsim::ShipModel> model;
  {
    nb::gil_scoped_release unlocked;
    model = ftsim::analysis::ship_from_files(*shared, dir.string());
  }
  return Ship{base.folder, std::move(model), std::move(shared)};
}

/// The key of a section in a coefficient's path: its tag, with its id (or type) attribute.
std::string section_key(const ftsim::io::XmlSection& sec) {
  for (const char* a : {"id", "type", "name"})
    if (const auto v = sec.attribute(a)) return sec.tag + "[" + *v + "]";
  return sec.tag;
}

/// Every coefficient of `sec` and its subsections: f(key, coeff), the key "path/name" (the
/// sections below the file's root; a file other than ship.xml prefixed "file:").
template <class Sec, class F>
void each_coeff(Sec& sec, const std::string& prefix, F&& f) {
  for (auto& c : sec.coeffs) f(prefix + c.name, c);
  for (auto& sub : sec.sections) each_coeff(sub, prefix + section_key(sub) + "/", f);
}

std::string file_prefix(const std::string& file) {
  return file == "ship.xml" ? std::string() : file + ":";
}

}  // namespace

void bind_steering(nb::module_& m) {
  m.def(
      "ship_coefficients",
      [](const Ship& s) {
        const ftsim::analysis::ShipFiles files = files_of(s);
        std::vector<std::tuple<std::string, std::string, std::string, std::string>> out;
        for (const auto& [f, sec] : files)
          each_coeff(sec, file_prefix(f), [&](const std::string& key, const auto& c) {
            out.emplace_back(key, c.type, c.unit, c.value);
          });
        return out;
      },
      "ship"_a, "Every coefficient of the ship's files: (key, type, unit, value text).");
  m.def(
      "ship_with_coefficient",
      [](const Ship& s, const std::string& key, double value) {
        if (!std::isfinite(value))
          throw ftsim::InputError("coefficient '" + key + "': the value must be finite");
        ftsim::analysis::ShipFiles files = files_of(s);
        int n = 0;
        for (auto& [f, sec] : files)
          each_coeff(sec, file_prefix(f), [&](const std::string& k, auto& c) {
            if (k != key) return;
            if (c.type != "real" && c.type != "integer")
              throw ftsim::InputError("coefficient '" + key + "' is a " + c.type +
                                      ", not a number");
            if (c.type == "integer" && value != std::floor(value))
              throw ftsim::InputError("coefficient '" + key + "' is an integer, got " +
                                      cell_text(value));
            c.value = c.type == "integer" ? std::to_string(static_cast<long long>(value))
                                          : cell_text(value);
            ++n;
          });
        if (n == 0) throw ftsim::InputError("the ship has no coefficient '" + key + "'");
        return ship_from(s, std::move(files));
      },
      "ship"_a, "key"_a, "value"_a, "A ship with one coefficient set, in memory.");
  nb::class_<ShipSim>(m, "ShipSim", "The ship model of a scenario (the C interface's ftsim_ship).")
      .def(nb::init<const ftsim::Scenario&, const std::optional<Ship>&>(), "scenario"_a,
           "ship"_a.none())
      .def("info", &ShipSim::info)
      .def("state", &ShipSim::state)
      .def("step", &ShipSim::step, "rudder"_a, "rps"_a, "pitch"_a.none(), "rudder_status"_a, "dt"_a)
      .def("set_state", &ShipSim::set_state, "state"_a)
      .def("sample", &ShipSim::sample)
      .def("events", &ShipSim::events)
      .def("end_reason", &ShipSim::end_reason);

  nb::class_<Controller>(m, "NativeController",
                         "An autopilot (the C interface's ftsim_controller).")
      .def(nb::init<const std::string&, const Ship&, double, double,
                    const std::optional<std::string>&, const std::optional<std::string>&, double,
                    std::optional<double>, int>(),
           "autopilot"_a, "ship"_a, "origin_x"_a, "origin_y"_a, "track"_a.none(),
           "environment"_a.none(), "control_period"_a, "approach_rps"_a.none(), "jobs"_a)
      .def("step", &Controller::step, "t"_a, "measurement"_a)
      .def("status", &Controller::status)
      .def("set_track", &Controller::set_track, "track"_a)
      .def("set_desired_speed", &Controller::set_desired_speed, "speed"_a)
      .def("reset", &Controller::reset);

  m.def(
      "ship_table_names",
      [](const Ship& s) {
        const ftsim::analysis::ShipFiles files = files_of(s);
        std::vector<std::pair<std::string, const ftsim::io::XmlTable*>> all;
        for (const auto& [name, sec] : files) collect_tables(sec, name, all);
        std::vector<std::string> names;
        for (const auto& [f, t] : all)
          if (std::find(names.begin(), names.end(), t->name) == names.end())
            names.push_back(t->name);
        return names;
      },
      "ship"_a, "The names of the ship's tables (every file of its folder).");
  m.def(
      "ship_table",
      [](const Ship& s, const std::string& name) {
        const ftsim::analysis::ShipFiles files = files_of(s);
        std::vector<std::pair<std::string, const ftsim::io::XmlTable*>> all;
        for (const auto& [f, sec] : files) collect_tables(sec, f, all);
        int count = 0;
        nb::dict d;
        for (const auto& [f, t] : all) {
          if (t->name != name) continue;
          if (count++ > 0) continue;
          std::vector<std::pair<std::string, std::string>> cols;
          for (const auto& c : t->cols) cols.emplace_back(c.name, c.unit);
          std::vector<std::vector<double>> values;
          for (const auto& row : t->cells) {
            values.emplace_back();
            for (const auto& c : row) values.back().push_back(cell_value(c));
          }
          d["file"] = f;
          d["line"] = t->line;
          d["columns"] = cols;
          d["values"] = values;
        }
        d["count"] = count;
        return d;
      },
      "ship"_a, "name"_a, "The first table of that name: file, columns (name, unit), values.");
  m.def(
      "ship_with_table",
      [](const Ship& s, const std::string& name, const std::vector<std::vector<double>>& values,
         std::optional<double> factor, const std::vector<std::string>& columns) {
        ftsim::analysis::ShipFiles files = files_of(s);
        int n = 0;
        for (auto& [f, sec] : files)
          n += each_table(sec, name, [&](ftsim::io::XmlTable& t) {
            std::vector<std::size_t> which;
            for (std::size_t c = 1; c < t.cols.size(); ++c)
              if (columns.empty() ||
                  std::find(columns.begin(), columns.end(), t.cols[c].name) != columns.end())
                which.push_back(c);
            if (!columns.empty() && which.size() != columns.size())
              throw ftsim::InputError("table '" + name + "' (" + f + "): a column of " +
                                      "columns is not one of its value columns");
            if (!factor && (values.size() != t.cells.size()))
              throw ftsim::InputError("table '" + name + "' (" + f + ") has " +
                                      std::to_string(t.cells.size()) + " rows; " +
                                      std::to_string(values.size()) + " given");
            for (std::size_t r = 0; r < t.cells.size(); ++r)
              for (std::size_t c : which) {
                if (factor) {
                  const double v = cell_value(t.cells[r][c]);
                  if (std::isnan(v))
                    throw ftsim::InputError("table '" + name + "' (" + f + ") row " +
                                            std::to_string(r + 1) + ": cell '" + t.cells[r][c] +
                                            "' is not a number");
                  t.cells[r][c] = cell_text(v * *factor);
                } else {
                  if (values[r].size() != t.cols.size())
                    throw ftsim::InputError("table '" + name + "' (" + f + ") row " +
                                            std::to_string(r + 1) + " has " +
                                            std::to_string(t.cols.size()) + " columns; " +
                                            std::to_string(values[r].size()) + " given");
                  if (!std::isfinite(values[r][c]))
                    throw ftsim::InputError("table '" + name + "': value in row " +
                                            std::to_string(r + 1) + " is not finite");
                  t.cells[r][c] = cell_text(values[r][c]);
                }
              }
          });
        if (n == 0) throw ftsim::InputError("the ship has no table '" + name + "'");
        return ship_from(s, std::move(files));
      },
      "ship"_a, "name"_a, "values"_a, "factor"_a.none(), "columns"_a,
      "A ship with the table's value columns replaced (or scaled by factor), in memory.");
  m.def(
      "ship_edited_files",
      [](const Ship& s) {
        std::vector<std::pair<std::string, std::string>> out;
        if (s.edited)
          for (const auto& [name, sec] : *s.edited)
            out.emplace_back(name, ftsim::io::xml_document(sec, "edited in memory by ftsim"));
        return out;
      },
      "ship"_a, "The edited files of a ship (name, XML text); empty for a ship as loaded.");
  m.def(
      "ship_is_edited", [](const Ship& s) { return s.edited != nullptr; }, "ship"_a);
}

}  // namespace ftsim_py
