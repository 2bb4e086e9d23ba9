// The binary of ftsim's FMI 2.0 co-simulation units (binaries/linux64/<modelIdentifier>.so,
// docs/embedding.md "FMUs"): a thin layer over the C interface (libftsim.so.0, bundled next to
// it). Which unit it is (ship or controller) and its files come from resources/ftsim_fmu.cfg,
// written by `ftsim fmu`. Every function catches everything: a bad call (an unknown value
// reference, a non-finite input, a step backwards in time, a wrong state) returns fmi2Error and
// tells the master's logger why; nothing is thrown, aborted or exited across the interface.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "fmi2.hpp"
#include "ftsim/c/ftsim.h"
#include "ftsim/fmu/variables.hpp"

namespace {

using ftsim::fmu::Causality;
using ftsim::fmu::Field;
using ftsim::fmu::Kind;
using ftsim::fmu::Type;
using ftsim::fmu::Variable;

/// A call the master got wrong: fmi2Error with this message.
struct CallError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class Phase { instantiated, initialization, stepping, terminated };

std::string decode_uri(const std::string& uri) {
  std::string p = uri;
  if (p.rfind("file://", 0) == 0) {
    p = p.substr(7);
    if (p.rfind("localhost/", 0) == 0) p = p.substr(9);
  } else if (p.rfind("file:", 0) == 0) {
    p = p.substr(5);
  }
  std::string out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i] == '%' && i + 2 < p.size()) {
      out += static_cast<char>(std::stoi(p.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += p[i];
    }
  }
  while (out.size() > 1 && out.back() == '/') out.pop_back();
  return out;
}

struct Instance {
  std::string name;
  fmi2CallbackFunctions cb{};
  bool logging = false;
  std::string resources;
  std::map<std::string, std::string> cfg;
  Kind kind = Kind::ship;
  std::vector<Variable> vars;
  std::vector<double> real;  // by value reference
  std::vector<int> integer;
  std::vector<bool> written;  // an input the master has set
  ftsim_ship* ship = nullptr;
  ftsim_controller* ctl = nullptr;
  ftsim_measurement m{};
  ftsim_orders orders{};
  ftsim_ship_info info{};
  ftsim_controller_status status{};
  Phase phase = Phase::instantiated;
  double start_time = 0;
  double time = 0;
  bool terminated = false;
  bool finished_logged = false;

  ~Instance() { close(); }
  void close() {
    ftsim_ship_close(&ship);
    ftsim_controller_close(&ctl);
  }

  void log(fmi2Status s, const char* category, const std::string& msg) const {
    if (!cb.logger) return;
    if (s == fmi2OK && !logging) return;
    std::string esc;  // the logger takes a format string: no conversion of the message
    for (char c : msg) {
      esc += c;
      if (c == '%') esc += '%';
    }
    cb.logger(cb.componentEnvironment, name.c_str(), s, category, esc.c_str());
  }

  std::string path(const std::string& key) const {
    const auto it = cfg.find(key);
    if (it == cfg.end() || it->second.empty()) return "";
    return resources + "/" + it->second;
  }

  void read_config() {
    const std::string file = resources + "/ftsim_fmu.cfg";
    std::ifstream in(file);
    if (!in) throw CallError("cannot read " + file + " (the FMU's resources are incomplete)");
    std::string line;
    while (std::getline(in, line)) {
      const auto sp = line.find(' ');
      if (line.empty() || line[0] == '#' || sp == std::string::npos) continue;
      cfg[line.substr(0, sp)] = line.substr(sp + 1);
    }
    const std::string k = cfg["kind"];
    if (k == "ship")
      kind = Kind::ship;
    else if (k == "controller")
      kind = Kind::controller;
    else
      throw CallError(file + ": kind must be ship or controller, not '" + k + "'");
  }

  double parameter(Field f, int index = 0) const {
    for (const auto& v : vars)
      if (v.causality == Causality::parameter && v.field == f && v.index == index)
        return real[v.value_reference];
    throw std::logic_error("no such parameter");
  }

  void open_controller() {
    ftsim_controller_close(&ctl);
    ftsim_controller_options o;
    ftsim_controller_options_init(&o);
    const std::string scenario = path("scenario"), track = path("track");
    if (!scenario.empty()) o.environment_scenario = scenario.c_str();
    if (!track.empty()) o.track_file = track.c_str();
    o.control_period =
        vars.empty() ? std::stod(cfg["control_period"]) : parameter(Field::control_period);
    if (!vars.empty()) {
      o.origin_x = parameter(Field::origin_x);
      o.origin_y = parameter(Field::origin_y);
    }
    char msg[1024] = "";
    if (ftsim_controller_open(path("autopilot").c_str(), path("ship").c_str(), &o, &ctl, msg,
                              sizeof msg) != FTSIM_OK)
      throw CallError(std::string("the controller: ") + msg);
    if (ftsim_controller_status_get(ctl, &status) != FTSIM_OK)
      throw CallError(ftsim_controller_message(ctl));
  }

  void open_ship() {
    ftsim_ship_close(&ship);
    char msg[1024] = "";
    if (ftsim_ship_open_scenario(path("scenario").c_str(), &ship, msg, sizeof msg) != FTSIM_OK)
      throw CallError(std::string("the ship: ") + msg);
    if (ftsim_ship_get_info(ship, &info) != FTSIM_OK || ftsim_ship_get_state(ship, &m) != FTSIM_OK)
      throw CallError(ftsim_ship_message(ship));
  }

  /// Open the handles and set every variable to its start value.
  void setup() {
    close();
    ftsim::fmu::Layout l;
    if (kind == Kind::ship) {
      open_ship();
      l.n_rudders = info.n_rudders;
      l.n_propellers = info.n_propellers;
      l.has_pitch = info.has_pitch != 0;
    } else {
      open_controller();
      l.n_rudders = status.n_rudders;
      l.n_propellers = status.n_propellers;
      l.has_pitch = status.has_pitch != 0;
      l.control_period = std::stod(cfg["control_period"]);
      ftsim_measurement_init(&m);
      if (!path("scenario").empty()) {  // the scenario's initial state as the inputs' starts
        open_ship();
        ftsim_ship_close(&ship);
      }
    }
    ftsim::fmu::layout_from_state(m, l);
    vars = ftsim::fmu::variables(kind, l);
    real.assign(vars.size(), 0.0);
    integer.assign(vars.size(), 0);
    written.assign(vars.size(), false);
    for (const auto& v : vars) {
      if (v.causality == Causality::output) continue;
      if (v.type == Type::real)
        real[v.value_reference] = v.start;
      else
        integer[v.value_reference] = static_cast<int>(v.start);
    }
    ftsim_measurement_init(&m);
    m.n_rudders = l.n_rudders;
    m.n_propellers = l.n_propellers;
    m.has_pitch = l.has_pitch ? 1 : 0;
    orders = ftsim_orders{};
    orders.n_rudders = l.n_rudders;
    orders.n_propellers = l.n_propellers;
    orders.has_pitch = l.has_pitch ? 1 : 0;
    for (int i = 0; i < l.n_rudders; ++i) {
      orders.rudder[i] = l.rudder[i];
      orders.rudder_status[i] = 2;
    }
    for (int i = 0; i < l.n_propellers; ++i) {
      orders.rps[i] = l.rps[i];
      orders.pitch[i] = l.pitch[i];
    }
    if (kind == Kind::ship) {
      ftsim_ship_get_state(ship, &m);
    } else {
      for (int j = 0; j < 6; ++j) {
        m.eta[j] = l.eta[j];
        m.nu[j] = l.nu[j];
      }
    }
    publish();
    phase = Phase::instantiated;
    terminated = false;
    finished_logged = false;
    start_time = time = 0;
  }

  /// The outputs from the structs.
  void publish() {
    for (const auto& v : vars) {
      if (v.causality != Causality::output) continue;
      const int i = v.index;
      double x = 0;
      switch (v.field) {
        case Field::eta:
          x = m.eta[i];
          break;
        case Field::nu:
          x = m.nu[i];
          break;
        case Field::nu_r:
          x = std::isnan(m.nu_r[0]) ? m.nu[i] : m.nu_r[i];
          break;
        case Field::rudder:
          x = m.rudder[i];
          break;
        case Field::rudder_limit:
          x = m.rudder_limit[i];
          break;
        case Field::rps:
          x = m.rps[i];
          break;
        case Field::pitch:
          x = m.pitch[i];
          break;
        case Field::depth:
          x = m.depth;
          break;
        case Field::current_north:
          x = m.current_north;
          break;
        case Field::current_east:
          x = m.current_east;
          break;
        case Field::bank_port:
          x = m.bank_distance_port;
          break;
        case Field::bank_starboard:
          x = m.bank_distance_starboard;
          break;
        case Field::order_rudder:
          x = orders.rudder[i];
          break;
        case Field::order_rps:
          x = orders.rps[i];
          break;
        case Field::order_pitch:
          x = orders.pitch[i];
          break;
        case Field::cross_track_error:
          x = status.cross_track_error;
          break;
        case Field::heading_error:
          x = status.heading_error;
          break;
        case Field::desired_heading:
          x = status.desired_heading;
          break;
        case Field::along_track:
          x = status.along_track;
          break;
        case Field::waypoint_index:
          x = status.waypoint_index;
          break;
        case Field::finished:
          x = status.finished;
          break;
        default:
          break;
      }
      if (v.type == Type::real)
        real[v.value_reference] = x;
      else
        integer[v.value_reference] = static_cast<int>(x);
    }
  }

  /// The inputs into the structs (the controller's measurement, the ship's orders).
  void gather() {
    bool water_given = false;
    for (const auto& v : vars) {
      if (v.causality != Causality::input) continue;
      const double x = v.type == Type::real ? real[v.value_reference] : integer[v.value_reference];
      const int i = v.index;
      switch (v.field) {
        case Field::eta:
          m.eta[i] = x;
          break;
        case Field::nu:
          m.nu[i] = x;
          break;
        case Field::nu_r:
          m.nu_r[i] = x;
          water_given = water_given || written[v.value_reference];
          break;
        case Field::rudder:
          m.rudder[i] = x;
          break;
        case Field::rudder_limit:
          m.rudder_limit[i] = static_cast<int>(x);
          break;
        case Field::rps:
          m.rps[i] = x;
          break;
        case Field::pitch:
          m.pitch[i] = x;
          break;
        case Field::depth:
          m.depth = x;
          break;
        case Field::current_north:
          m.current_north = x;
          break;
        case Field::current_east:
          m.current_east = x;
          break;
        case Field::bank_port:
          m.bank_distance_port = x;
          break;
        case Field::bank_starboard:
          m.bank_distance_starboard = x;
          break;
        case Field::order_rudder:
          orders.rudder[i] = x;
          break;
        case Field::order_rps:
          orders.rps[i] = x;
          break;
        case Field::order_pitch:
          orders.pitch[i] = x;
          break;
        default:
          break;
      }
    }
    if (kind == Kind::controller && !water_given) m.nu_r[0] = NAN;  // "the same as nu"
  }

  const Variable& variable(fmi2ValueReference vr, Type t, const char* what) const {
    if (vr >= vars.size() || vars[vr].type != t)
      throw CallError(std::string(what) + ": value reference " + std::to_string(vr) + " is not a" +
                      (t == Type::real ? " Real" : "n Integer") +
                      " variable of this FMU (modelDescription.xml lists them)");
    return vars[vr];
  }

  void check_settable(const Variable& v) const {
    if (v.causality == Causality::output)
      throw CallError(v.name + " (value reference " + std::to_string(v.value_reference) +
                      ") is an output: it cannot be set");
    if (v.causality == Causality::parameter && phase != Phase::instantiated &&
        phase != Phase::initialization)
      throw CallError(v.name + " is a fixed parameter: set it before initialization ends");
  }

  void exit_initialization() {
    if (kind == Kind::ship) {
      ftsim_measurement s;
      ftsim_ship_get_state(ship, &s);
      bool changed = start_time != s.t;
      s.t = start_time;
      for (const auto& v : vars) {
        if (v.causality != Causality::parameter) continue;
        double& target = v.field == Field::initial_eta ? s.eta[v.index] : s.nu[v.index];
        if (target != real[v.value_reference]) changed = true;
        target = real[v.value_reference];
      }
      if (changed && ftsim_ship_set_state(ship, &s) != FTSIM_OK)
        throw CallError(std::string("the initial state: ") + ftsim_ship_message(ship));
      ftsim_ship_get_state(ship, &m);
    } else {
      if (parameter(Field::control_period) != std::stod(cfg["control_period"]) ||
          parameter(Field::origin_x) != 0 || parameter(Field::origin_y) != 0)
        open_controller();
    }
    publish();
    time = start_time;
    phase = Phase::stepping;
  }

  fmi2Status step(double t, double h) {
    if (phase != Phase::stepping)
      throw CallError("fmi2DoStep before fmi2ExitInitializationMode (or after fmi2Terminate)");
    if (!std::isfinite(t) || !std::isfinite(h) || h <= 0)
      throw CallError("fmi2DoStep(" + std::to_string(t) + ", " + std::to_string(h) +
                      "): the step must be finite and > 0");
    const double tol = 1e-9 * std::max(1.0, std::abs(time));
    if (t < time - tol)
      throw CallError("fmi2DoStep at t = " + std::to_string(t) + " s goes backwards in time: the " +
                      "FMU is at t = " + std::to_string(time) +
                      " s (no rollback: " + "canGetAndSetFMUstate is false)");
    if (t > time + tol)
      throw CallError("fmi2DoStep at t = " + std::to_string(t) + " s skips time: the FMU is at " +
                      "t = " + std::to_string(time) + " s");
    if (terminated)
      throw CallError("the run has stopped at t = " + std::to_string(time) +
                      " s (fmi2GetBooleanStatus(fmi2Terminated)); fmi2Reset starts again");
    gather();
    if (kind == Kind::ship) {
      const ftsim_status s = ftsim_ship_step(ship, &orders, h, &m);
      if (s == FTSIM_ERR_STOPPED) {
        terminated = true;
        time = m.t;
        publish();
        int n = 0;
        ftsim_ship_events(ship, &n);
        std::string text;
        for (int k = 0; k < n; ++k) {
          char buf[512] = "";
          ftsim_ship_event_text(ship, k, buf, sizeof buf);
          text += std::string(k ? "; " : "") + buf;
        }
        log(fmi2Discard, "logEvents",
            "the run stopped at t = " + std::to_string(m.t) + " s: " + text);
        return fmi2Discard;
      }
      if (s != FTSIM_OK) throw CallError(ftsim_ship_message(ship));
      time = t + h;
    } else {
      m.t = t;
      const ftsim_status s = ftsim_controller_step(ctl, t, &m, &orders);
      if (s != FTSIM_OK && s != FTSIM_ERR_STOPPED) throw CallError(ftsim_controller_message(ctl));
      if (ftsim_controller_status_get(ctl, &status) != FTSIM_OK)
        throw CallError(ftsim_controller_message(ctl));
      if (s == FTSIM_ERR_STOPPED && !finished_logged) {
        finished_logged = true;
        log(fmi2OK, "logEvents",
            "the autopilot has finished at t = " + std::to_string(t) + " s: orders held");
      }
      time = t + h;
    }
    publish();
    return fmi2OK;
  }
};

constexpr const char* kCategories[] = {"logStatusError", "logEvents"};

Instance* as_instance(fmi2Component c) { return static_cast<Instance*>(c); }

/// Runs f and turns what it throws into fmi2Error (a bad call) or fmi2Fatal (a bug) with a log.
template <class F>
fmi2Status guarded(fmi2Component c, const char* function, F&& f) {
  Instance* in = as_instance(c);
  if (!in) return fmi2Error;
  try {
    return f(*in);
  } catch (const CallError& e) {
    in->log(fmi2Error, "logStatusError", std::string(function) + ": " + e.what());
    return fmi2Error;
  } catch (const std::exception& e) {
    in->log(fmi2Error, "logStatusError",
            std::string(function) + ": " + e.what() + " (an error of ftsim's FMU: please report)");
    return fmi2Error;
  } catch (...) {
    in->log(fmi2Error, "logStatusError", std::string(function) + ": unknown error");
    return fmi2Error;
  }
}

fmi2Status unsupported(fmi2Component c, const char* function, const char* why) {
  return guarded(c, function, [&](Instance&) -> fmi2Status { throw CallError(why); });
}

fmi2Status no_variables(fmi2Component c, const char* function, std::size_t n, const char* type) {
  return guarded(c, function, [&](Instance&) -> fmi2Status {
    if (n == 0) return fmi2OK;
    throw CallError(std::string("this FMU has no ") + type + " variables");
  });
}

}  // namespace

extern "C" {

const char* fmi2GetTypesPlatform(void) { return "default"; }
const char* fmi2GetVersion(void) { return "2.0"; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, std::size_t n,
                               const fmi2String categories[]) {
  return guarded(c, "fmi2SetDebugLogging", [&](Instance& in) {
    for (std::size_t k = 0; k < n; ++k) {
      bool known = false;
      for (const char* cat : kCategories)
        known = known || (categories && categories[k] && std::strcmp(categories[k], cat) == 0);
      if (!known)
        throw CallError(std::string("unknown log category '") +
                        (categories && categories[k] ? categories[k] : "(null)") +
                        "' (logStatusError, logEvents)");
    }
    in.logging = on != fmi2False;
    return fmi2OK;
  });
}

fmi2Component fmi2Instantiate(fmi2String instance_name, fmi2Type type, fmi2String guid,
                              fmi2String resource_location, const fmi2CallbackFunctions* functions,
                              fmi2Boolean /*visible*/, fmi2Boolean logging_on) {
  std::unique_ptr<Instance> in;
  try {
    in = std::make_unique<Instance>();
    in->name = instance_name ? instance_name : "";
    if (functions) in->cb = *functions;
    in->logging = logging_on != fmi2False;
    if (type != fmi2CoSimulation)
      throw CallError("this FMU is for co-simulation only (fmi2CoSimulation)");
    if (!resource_location) throw CallError("fmuResourceLocation is NULL");
    in->resources = decode_uri(resource_location);
    in->read_config();
    if (!guid || in->cfg["guid"] != guid)
      throw CallError(std::string("the GUID ") + (guid ? guid : "(null)") + " is not this FMU's (" +
                      in->cfg["guid"] + ")");
    in->setup();
    return in.release();
  } catch (const std::exception& e) {
    if (in) in->log(fmi2Error, "logStatusError", std::string("fmi2Instantiate: ") + e.what());
  } catch (...) {
    if (in) in->log(fmi2Error, "logStatusError", "fmi2Instantiate: unknown error");
  }
  return nullptr;
}

void fmi2FreeInstance(fmi2Component c) { delete as_instance(c); }

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean, fmi2Real, fmi2Real start_time,
                               fmi2Boolean, fmi2Real) {
  return guarded(c, "fmi2SetupExperiment", [&](Instance& in) {
    if (in.phase != Phase::instantiated)
      throw CallError("fmi2SetupExperiment after fmi2EnterInitializationMode");
    if (!std::isfinite(start_time)) throw CallError("the start time is not finite");
    in.start_time = start_time;
    return fmi2OK;
  });
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  return guarded(c, "fmi2EnterInitializationMode", [&](Instance& in) {
    if (in.phase != Phase::instantiated)
      throw CallError("fmi2EnterInitializationMode: the FMU is not in the instantiated state");
    in.phase = Phase::initialization;
    return fmi2OK;
  });
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  return guarded(c, "fmi2ExitInitializationMode", [&](Instance& in) {
    if (in.phase != Phase::initialization)
      throw CallError("fmi2ExitInitializationMode without fmi2EnterInitializationMode");
    in.exit_initialization();
    return fmi2OK;
  });
}

fmi2Status fmi2Terminate(fmi2Component c) {
  return guarded(c, "fmi2Terminate", [&](Instance& in) {
    in.phase = Phase::terminated;
    return fmi2OK;
  });
}

fmi2Status fmi2Reset(fmi2Component c) {
  return guarded(c, "fmi2Reset", [&](Instance& in) {
    in.setup();
    return fmi2OK;
  });
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], std::size_t n,
                       fmi2Real value[]) {
  return guarded(c, "fmi2GetReal", [&](Instance& in) {
    if (n && (!vr || !value)) throw CallError("a NULL array");
    for (std::size_t k = 0; k < n; ++k)
      value[k] = in.real[in.variable(vr[k], Type::real, "fmi2GetReal").value_reference];
    return fmi2OK;
  });
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], std::size_t n,
                          fmi2Integer value[]) {
  return guarded(c, "fmi2GetInteger", [&](Instance& in) {
    if (n && (!vr || !value)) throw CallError("a NULL array");
    for (std::size_t k = 0; k < n; ++k)
      value[k] = in.integer[in.variable(vr[k], Type::integer, "fmi2GetInteger").value_reference];
    return fmi2OK;
  });
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], std::size_t n,
                       const fmi2Real value[]) {
  return guarded(c, "fmi2SetReal", [&](Instance& in) {
    if (n && (!vr || !value)) throw CallError("a NULL array");
    for (std::size_t k = 0; k < n; ++k) {  // check all first: a refused call changes nothing
      const Variable& v = in.variable(vr[k], Type::real, "fmi2SetReal");
      in.check_settable(v);
      if (std::isnan(value[k]) || (std::isinf(value[k]) && v.field != Field::depth &&
                                   v.field != Field::bank_port && v.field != Field::bank_starboard))
        throw CallError(v.name + " = " + std::to_string(value[k]) + ": not a finite number");
      if (v.field == Field::control_period && value[k] < 0)
        throw CallError("control_period_s must be >= 0 (0 = RunFreq)");
    }
    for (std::size_t k = 0; k < n; ++k) {
      in.real[vr[k]] = value[k];
      in.written[vr[k]] = true;
    }
    return fmi2OK;
  });
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], std::size_t n,
                          const fmi2Integer value[]) {
  return guarded(c, "fmi2SetInteger", [&](Instance& in) {
    if (n && (!vr || !value)) throw CallError("a NULL array");
    for (std::size_t k = 0; k < n; ++k) {
      const Variable& v = in.variable(vr[k], Type::integer, "fmi2SetInteger");
      in.check_settable(v);
      if (v.field == Field::rudder_limit && (value[k] < -1 || value[k] > 1))
        throw CallError(v.name + " = " + std::to_string(value[k]) + ": must be -1, 0 or 1");
    }
    for (std::size_t k = 0; k < n; ++k) {
      in.integer[vr[k]] = value[k];
      in.written[vr[k]] = true;
    }
    return fmi2OK;
  });
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference[], std::size_t n,
                          fmi2Boolean[]) {
  return no_variables(c, "fmi2GetBoolean", n, "Boolean");
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference[], std::size_t n, fmi2String[]) {
  return no_variables(c, "fmi2GetString", n, "String");
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference[], std::size_t n,
                          const fmi2Boolean[]) {
  return no_variables(c, "fmi2SetBoolean", n, "Boolean");
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference[], std::size_t n,
                         const fmi2String[]) {
  return no_variables(c, "fmi2SetString", n, "String");
}

#define FTSIM_NO_STATE "canGetAndSetFMUstate and canSerializeFMUstate are false"
fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate*) {
  return unsupported(c, "fmi2GetFMUstate", FTSIM_NO_STATE);
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate) {
  return unsupported(c, "fmi2SetFMUstate", FTSIM_NO_STATE);
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate*) {
  return unsupported(c, "fmi2FreeFMUstate", FTSIM_NO_STATE);
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate, std::size_t*) {
  return unsupported(c, "fmi2SerializedFMUstateSize", FTSIM_NO_STATE);
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate, fmi2Byte[], std::size_t) {
  return unsupported(c, "fmi2SerializeFMUstate", FTSIM_NO_STATE);
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte[], std::size_t, fmi2FMUstate*) {
  return unsupported(c, "fmi2DeSerializeFMUstate", FTSIM_NO_STATE);
}
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], std::size_t,
                                        const fmi2ValueReference[], std::size_t, const fmi2Real[],
                                        fmi2Real[]) {
  return unsupported(c, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative is false");
}
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], std::size_t,
                                       const fmi2Integer[], const fmi2Real[]) {
  return unsupported(c, "fmi2SetRealInputDerivatives", "canInterpolateInputs is false");
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], std::size_t,
                                        const fmi2Integer[], fmi2Real[]) {
  return unsupported(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder is 0");
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean) {
  return guarded(c, "fmi2DoStep", [&](Instance& in) { return in.step(t, h); });
}

fmi2Status fmi2CancelStep(fmi2Component c) {
  return unsupported(c, "fmi2CancelStep", "fmi2DoStep never returns fmi2Pending");
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind, fmi2Status*) {
  return unsupported(c, "fmi2GetStatus", "fmi2DoStep never returns fmi2Pending");
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Real* value) {
  return guarded(c, "fmi2GetRealStatus", [&](Instance& in) {
    if (kind != fmi2LastSuccessfulTime || !value)
      throw CallError("only fmi2LastSuccessfulTime (with a non-NULL value)");
    *value = in.time;
    return fmi2OK;
  });
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*) {
  return unsupported(c, "fmi2GetIntegerStatus", "no integer status");
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Boolean* value) {
  return guarded(c, "fmi2GetBooleanStatus", [&](Instance& in) {
    if (kind != fmi2Terminated || !value)
      throw CallError("only fmi2Terminated (with a non-NULL value)");
    *value = in.terminated ? fmi2True : fmi2False;
    return fmi2OK;
  });
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*) {
  return unsupported(c, "fmi2GetStringStatus", "no string status");
}

}  // extern "C"
