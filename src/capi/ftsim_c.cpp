// The C interface (include/ftsim/c/ftsim.h, docs/embedding.md): ftsim's autopilots and ship model
// behind plain structs and status codes. Every entry point catches everything: no exception
// crosses the interface.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "ftsim/c/ftsim.h"
#include "ftsim/capi/in_memory.hpp"
#include "ftsim/capi/run_setup.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/core/path_checks.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/pilotfile/pilot_registry.hpp"
#include "ftsim/scenario/run_plan.hpp"
#include "ftsim/scenario/scenario.hpp"
#include "ftsim/scenario/scenario_reader.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "ftsim/sim/simulation.hpp"

namespace fs = std::filesystem;
using namespace ftsim;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// A failed check of the arguments (mapped to its status code).
struct AbiError {
  ftsim_status status;
  std::string message;
};

/// Run `f`, mapping every exception to a status and a message.
template <class F>
ftsim_status guarded(std::string& message, F&& f) noexcept {
  try {
    message.clear();
    f();
    return FTSIM_OK;
  } catch (const AbiError& e) {
    message = e.message;
    return e.status;
  } catch (const InputError& e) {
    message = e.what();
    return FTSIM_ERR_INPUT;
  } catch (const SimulationError& e) {
    message = e.what();
    return FTSIM_ERR_STATE;
  } catch (const std::bad_alloc&) {
    message = "out of memory";
    return FTSIM_ERR_INTERNAL;
  } catch (const std::exception& e) {
    message = std::string("internal error: ") + e.what();
    return FTSIM_ERR_INTERNAL;
  } catch (...) {
    message = "internal error: unknown exception";
    return FTSIM_ERR_INTERNAL;
  }
}

void copy_message(const std::string& m, char* buffer, size_t size) noexcept {
  if (!buffer || size == 0) return;
  const size_t n = std::min(m.size(), size - 1);
  std::memcpy(buffer, m.data(), n);
  buffer[n] = '\0';
}

ftsim_status text_out(const std::string& text, char* buffer, size_t size) noexcept {
  if (!buffer) return FTSIM_ERR_NULL;
  copy_message(text, buffer, size);
  return size > text.size() ? FTSIM_OK : FTSIM_ERR_BUFFER;
}

[[noreturn]] void fail(ftsim_status s, std::string m) { throw AbiError{s, std::move(m)}; }

void need(const void* p, const char* what) {
  if (!p) fail(FTSIM_ERR_NULL, std::string(what) + " is NULL");
}

/// The message is built only when the check fails (these checks run on every step).
void finite(double v, const char* what, int index = -1) {
  if (std::isfinite(v)) return;
  std::string w = what;
  if (index >= 0) w += " " + std::to_string(index);
  fail(FTSIM_ERR_STATE, w + " is not finite (" + std::to_string(v) + ")");
}
void finite(double v, const char* what, const char* name) {
  if (std::isfinite(v)) return;
  fail(FTSIM_ERR_STATE,
       std::string(what) + " " + name + " is not finite (" + std::to_string(v) + ")");
}

std::string event_text(const Event& e) {
  return std::to_string(e.t) + " s " + e.kind + (e.detail.empty() ? "" : ": " + e.detail);
}

/// The counts of a measurement / orders against the ship.
void check_counts(int n_rudders, int n_propellers, const ShipModel& m, const char* what) {
  if (n_rudders != static_cast<int>(m.rudders.size()) ||
      n_propellers != static_cast<int>(m.propellers.size()))
    fail(FTSIM_ERR_STATE, std::string(what) + " has " + std::to_string(n_rudders) + " rudders / " +
                              std::to_string(n_propellers) + " propellers; the ship has " +
                              std::to_string(m.rudders.size()) + " / " +
                              std::to_string(m.propellers.size()));
}

/// The C measurement as ftsim's Measurement (checked: finite, counts, limits).
void to_measurement(const ftsim_measurement& c, const ShipModel& m, double ox, double oy,
                    Measurement& me) {
  check_counts(c.n_rudders, c.n_propellers, m, "the measurement");
  finite(c.t, "measurement t");
  const char* en[6] = {"x", "y", "z", "roll", "pitch", "heading"};
  const char* nn[6] = {"u", "v", "w", "p", "q", "r"};
  for (int k = 0; k < 6; ++k) {
    finite(c.eta[k], "measurement eta", en[k]);
    finite(c.nu[k], "measurement nu", nn[k]);
  }
  const bool water = !std::isnan(c.nu_r[0]);
  if (water)
    for (int k = 0; k < 6; ++k) finite(c.nu_r[k], "measurement nu_r", nn[k]);
  me.t = c.t;
  for (int k = 0; k < 6; ++k) {
    me.eta[k] = c.eta[k];
    me.nu[k] = c.nu[k];
    me.nu_r[k] = water ? c.nu_r[k] : c.nu[k];
  }
  me.eta[0] += ox;
  me.eta[1] += oy;
  const std::size_t nr = m.rudders.size(), np = m.propellers.size();
  me.act.rudder.resize(nr);
  me.act.rps.resize(np);
  me.rudder_limit.resize(nr);
  for (std::size_t i = 0; i < nr; ++i) {
    finite(c.rudder[i], "measurement rudder", static_cast<int>(i + 1));
    me.act.rudder[i] = c.rudder[i];
    if (c.rudder_limit[i] < -1 || c.rudder_limit[i] > 1)
      fail(FTSIM_ERR_STATE, "measurement rudder_limit " + std::to_string(i + 1) +
                                " must be -1, 0 or 1, got " + std::to_string(c.rudder_limit[i]));
    me.rudder_limit[i] = c.rudder_limit[i];
  }
  for (std::size_t i = 0; i < np; ++i) {
    finite(c.rps[i], "measurement rps", static_cast<int>(i + 1));
    me.act.rps[i] = c.rps[i];
  }
  if (c.has_pitch) {
    me.act.pitch.resize(np);
    for (std::size_t i = 0; i < np; ++i) {
      finite(c.pitch[i], "measurement pitch", static_cast<int>(i + 1));
      me.act.pitch[i] = c.pitch[i];
    }
  } else {
    if (m.has_cpp())
      fail(FTSIM_ERR_STATE,
           "the ship has controllable-pitch propellers: the measurement needs their pitch");
    me.act.pitch.clear();
  }
  me.env.reset();
  me.env.depth = me.env.depth_bow = me.env.depth_stern = c.depth;
  me.env.current = Vec3(c.current_north, c.current_east, 0.0);
  me.env.bank.present =
      std::isfinite(c.bank_distance_port) || std::isfinite(c.bank_distance_starboard);
  me.env.bank.dist_port = c.bank_distance_port;
  me.env.bank.dist_starboard = c.bank_distance_starboard;
  me.model = &m;
}

void from_measurement(const Measurement& me, ftsim_measurement& c) {
  ftsim_measurement_init(&c);
  c.t = me.t;
  for (int k = 0; k < 6; ++k) {
    c.eta[k] = me.eta[k];
    c.nu[k] = me.nu[k];
    c.nu_r[k] = me.nu_r[k];
  }
  c.n_rudders = static_cast<int>(me.act.rudder.size());
  c.n_propellers = static_cast<int>(me.act.rps.size());
  for (std::size_t i = 0; i < me.act.rudder.size(); ++i) {
    c.rudder[i] = me.act.rudder[i];
    c.rudder_limit[i] = i < me.rudder_limit.size() ? me.rudder_limit[i] : 0;
  }
  for (std::size_t i = 0; i < me.act.rps.size(); ++i) c.rps[i] = me.act.rps[i];
  c.has_pitch = me.act.pitch.empty() ? 0 : 1;
  for (std::size_t i = 0; i < me.act.pitch.size(); ++i) c.pitch[i] = me.act.pitch[i];
  c.depth = me.env.depth;
  c.current_north = me.env.current[0];
  c.current_east = me.env.current[1];
  c.bank_distance_port = me.env.bank.dist_port;
  c.bank_distance_starboard = me.env.bank.dist_starboard;
}

void to_orders(const Commands& cmd, ftsim_orders& o) {
  std::memset(&o, 0, sizeof o);
  o.n_rudders = static_cast<int>(cmd.rudder.size());
  o.n_propellers = static_cast<int>(cmd.rps.size());
  for (std::size_t i = 0; i < cmd.rudder.size(); ++i) {
    o.rudder[i] = cmd.rudder[i];
    o.rudder_status[i] = i < cmd.rudder_status.size() ? cmd.rudder_status[i] : 2;
  }
  for (std::size_t i = 0; i < cmd.rps.size(); ++i) o.rps[i] = cmd.rps[i];
  o.has_pitch = cmd.pitch.empty() ? 0 : 1;
  for (std::size_t i = 0; i < cmd.pitch.size() && i < FTSIM_MAX_PROPELLERS; ++i)
    o.pitch[i] = cmd.pitch[i];
}

void from_orders(const ftsim_orders& o, const ShipModel& m, Commands& cmd) {
  check_counts(o.n_rudders, o.n_propellers, m, "the orders");
  const std::size_t nr = m.rudders.size(), np = m.propellers.size();
  cmd.rudder.resize(nr);
  cmd.rudder_status.resize(nr);
  cmd.rps.resize(np);
  for (std::size_t i = 0; i < nr; ++i) {
    finite(o.rudder[i], "order rudder", static_cast<int>(i + 1));
    if (o.rudder_status[i] < 0 || o.rudder_status[i] > 2)
      fail(FTSIM_ERR_STATE, "order rudder_status " + std::to_string(i + 1) +
                                " must be 0, 1 or 2, got " + std::to_string(o.rudder_status[i]));
    cmd.rudder[i] = o.rudder[i];
    cmd.rudder_status[i] = o.rudder_status[i];
  }
  for (std::size_t i = 0; i < np; ++i) {
    finite(o.rps[i], "order rps", static_cast<int>(i + 1));
    cmd.rps[i] = o.rps[i];
  }
  if (o.has_pitch) {
    cmd.pitch.resize(np);
    for (std::size_t i = 0; i < np; ++i) {
      finite(o.pitch[i], "order pitch", static_cast<int>(i + 1));
      cmd.pitch[i] = o.pitch[i];
    }
  } else {
    if (m.has_cpp())
      fail(FTSIM_ERR_STATE, "the ship has controllable-pitch propellers: the orders need a pitch");
    cmd.pitch.clear();
  }
}

int ship_limit(const ShipModel& m) {
  if (m.rudders.size() > FTSIM_MAX_RUDDERS || m.propellers.size() > FTSIM_MAX_PROPELLERS)
    fail(FTSIM_ERR_UNSUPPORTED,
         "the ship has " + std::to_string(m.rudders.size()) + " rudders / " +
             std::to_string(m.propellers.size()) + " propellers; the C interface carries at most " +
             std::to_string(FTSIM_MAX_RUDDERS) + " / " + std::to_string(FTSIM_MAX_PROPELLERS));
  return 0;
}

std::string absolute(const std::string& p) { return fs::absolute(p).lexically_normal().string(); }

}  // namespace

// ------------------------------------------------------------------------------------------
// Handles

struct ftsim_controller {
  std::string message;
  // What open was given (reset and the edits rebuild the pilot from these).
  io::XmlSection autopilot;
  std::string autopilot_file;
  std::shared_ptr<const ShipModel> ship;
  std::unique_ptr<Environment> environment;
  double origin_x = 0, origin_y = 0;
  double approach_rps = kNaN;
  int jobs = 1;
  double period = 1.0;
  // The run.
  std::unique_ptr<Pilot> pilot;
  PilotSpecPtr spec;
  Commands cmd;
  Measurement me;
  bool started = false;
  bool finished = false;
  double t_first = 0, t_last = -kInf, t_control = kNaN;
  long k_last = 0;
  std::vector<std::string> events, events_reported, warnings;
  std::vector<Column> columns;
  std::vector<double> values;

  PilotContext context(double rps) const {
    PilotContext ctx;
    ctx.model = ship.get();
    ctx.environment = environment.get();
    ctx.jobs = jobs;
    ctx.base_dir = fs::path(autopilot_file).parent_path().string();
    ctx.approach_rps = rps;
    return ctx;
  }

  /// Read the (edited) autopilot section into its spec and make the pilot, strictly.
  void make(double rps) {
    const io::XmlSection section = autopilot;  // the reader marks what it read
    const PilotContext ctx = context(rps);
    io::reading(section, [&] {
      spec = read_pilot_spec(section, ctx);
      pilot = spec->make(ctx);
    });
    io::check_consumed(section);
    columns = pilot->columns();
    warnings = pilot->warnings();
  }

  void restart() {
    started = false;
    finished = false;
    t_last = -kInf;
    t_control = kNaN;
    k_last = 0;
    events.clear();
    make(std::isnan(approach_rps) ? 0.0 : approach_rps);  // checked now, remade at the start
  }

  void set_track(const std::string& file) {
    if (!paths::is_file(file)) fail(FTSIM_ERR_INPUT, "track file '" + file + "' does not exist");
    auto& c = autopilot.coeffs;
    c.erase(
        std::remove_if(c.begin(), c.end(), [](const io::XmlCoeff& x) { return x.name == "track"; }),
        c.end());
    io::XmlCoeff t;
    t.name = "track";
    t.type = "string";
    t.value = absolute(file);
    c.push_back(t);
  }

  double column(const char* name) const {
    for (std::size_t i = 0; i < columns.size() && i < values.size(); ++i)
      if (columns[i].name == name) return values[i];
    return kNaN;
  }

  void collect() {
    for (auto& e : pilot->take_events()) events.push_back(event_text(e));
    values.clear();
    pilot->values(values);
    if (pilot->finished()) finished = true;
  }
};

struct ftsim_ship {
  std::string message;
  Scenario scenario;
  std::shared_ptr<const ShipModel> ship;
  RunPlan setup;  // as `ftsim run` prepares the scenario
  std::unique_ptr<Simulation> sim;
  std::unique_ptr<SimulationRun> run;
  std::size_t events_seen = 0;
  std::vector<std::string> events_reported;
  Commands cmd;  // the last orders (storage reused)

  void start(const InitialCondition& init, double t) {
    run.reset();
    run = std::make_unique<SimulationRun>(*sim, init, nullptr, nullptr, t);
    events_seen = 0;
  }
};

// ------------------------------------------------------------------------------------------
// Common

extern "C" {

void ftsim_abi_version(int* major, int* minor) {
  if (major) *major = FTSIM_ABI_VERSION_MAJOR;
  if (minor) *minor = FTSIM_ABI_VERSION_MINOR;
}

const char* ftsim_version(void) { return FTSIM_VERSION_STRING; }

const char* ftsim_status_name(ftsim_status s) {
  switch (s) {
    case FTSIM_OK:
      return "ok";
    case FTSIM_ERR_NULL:
      return "null pointer";
    case FTSIM_ERR_INPUT:
      return "input error";
    case FTSIM_ERR_STATE:
      return "bad state";
    case FTSIM_ERR_TIME:
      return "bad time";
    case FTSIM_ERR_STOPPED:
      return "stopped";
    case FTSIM_ERR_UNSUPPORTED:
      return "unsupported";
    case FTSIM_ERR_INTERNAL:
      return "internal error";
    case FTSIM_ERR_BUFFER:
      return "buffer too small";
  }
  return "unknown status";
}

void ftsim_measurement_init(ftsim_measurement* m) {
  if (!m) return;
  std::memset(m, 0, sizeof *m);
  for (double& v : m->nu_r) v = kNaN;
  m->depth = kInf;
  m->bank_distance_port = m->bank_distance_starboard = kInf;
}

void ftsim_controller_options_init(ftsim_controller_options* o) {
  if (!o) return;
  std::memset(o, 0, sizeof *o);
  o->approach_rps = kNaN;
  o->jobs = 1;
}

// ------------------------------------------------------------------------------------------
// Controller

}  // extern "C"

namespace {

/// ftsim_controller_open and capi::controller_open: the ship from `ship_folder`, or `model`.
ftsim_status open_controller(const char* autopilot_file, const char* ship_folder,
                             std::shared_ptr<const ShipModel> model,
                             const ftsim_controller_options* options, ftsim_controller** out,
                             std::string& msg) {
  std::unique_ptr<ftsim_controller> h;
  const ftsim_status st = guarded(msg, [&] {
    need(out, "out");
    *out = nullptr;
    need(autopilot_file, "autopilot_file");
    if (!model) need(ship_folder, "ship_folder");
    ftsim_controller_options o;
    ftsim_controller_options_init(&o);
    if (options) o = *options;
    finite(o.origin_x, "option origin_x");
    finite(o.origin_y, "option origin_y");
    if (!(o.control_period >= 0) || !std::isfinite(o.control_period))
      fail(FTSIM_ERR_INPUT, "option control_period must be >= 0 s (0 = RunFreq)");
    if (!std::isnan(o.approach_rps) && !std::isfinite(o.approach_rps))
      fail(FTSIM_ERR_INPUT, "option approach_rps must be finite or NaN");
    if (o.jobs < 1) fail(FTSIM_ERR_INPUT, "option jobs must be >= 1");
    h = std::make_unique<ftsim_controller>();
    h->autopilot_file = autopilot_file;
    if (!paths::is_file(h->autopilot_file))
      fail(FTSIM_ERR_INPUT, "autopilot file '" + h->autopilot_file + "' does not exist");
    h->autopilot = io::load_xml(h->autopilot_file);
    io::expect_root(h->autopilot, {"autopilot"});
    h->autopilot.require("type_auto");
    if (model) {
      h->ship = std::move(model);
    } else {
      if (!paths::exists(ship_folder))
        fail(FTSIM_ERR_INPUT, std::string("ship folder/file '") + ship_folder + "' does not exist");
      h->ship = load_ship(ship_folder);
    }
    ship_limit(*h->ship);
    if (o.environment_scenario) {
      const Scenario sc = load_scenario(o.environment_scenario);
      h->environment = capi::scenario_environment(sc, *h->ship);
    } else {
      h->environment = make_environment(EnvironmentSpec{}, h->ship->particulars);
    }
    h->origin_x = o.origin_x;
    h->origin_y = o.origin_y;
    h->approach_rps = o.approach_rps;
    h->jobs = o.jobs;
    if (o.track_file) h->set_track(o.track_file);
    h->period =
        o.control_period > 0
            ? o.control_period
            : capi::autopilot_period(
                  *read_autopilot(h->autopilot, fs::path(h->autopilot_file).parent_path().string()),
                  *h->ship);
    h->restart();
  });
  if (st == FTSIM_OK) *out = h.release();
  return st;
}

}  // namespace

extern "C" {

ftsim_status ftsim_controller_open(const char* autopilot_file, const char* ship_folder,
                                   const ftsim_controller_options* options, ftsim_controller** out,
                                   char* message, size_t message_size) {
  std::string msg;
  const ftsim_status st = open_controller(autopilot_file, ship_folder, nullptr, options, out, msg);
  if (st != FTSIM_OK) copy_message(msg, message, message_size);
  return st;
}

ftsim_status ftsim_controller_step(ftsim_controller* h, double t, const ftsim_measurement* m,
                                   ftsim_orders* orders) {
  if (!h) return FTSIM_ERR_NULL;
  bool stopped = false;
  const ftsim_status st = guarded(h->message, [&] {
    need(m, "measurement");
    need(orders, "orders");
    finite(t, "t");
    if (t < h->t_last)
      fail(FTSIM_ERR_TIME, "time went backwards: t = " + std::to_string(t) + " s after a step at " +
                               std::to_string(h->t_last) + " s");
    to_measurement(*m, *h->ship, h->origin_x, h->origin_y, h->me);
    h->me.t = t;
    if (h->finished) {
      h->t_last = t;
      to_orders(h->cmd, *orders);
      stopped = true;
      h->message = "the autopilot has finished (" + h->pilot->finish_reason() + ")";
      return;
    }
    if (!h->started) {
      // As ftsim's loop at t0: orders pre-filled from the actuators, start, the first update.
      double rps = h->approach_rps;
      if (std::isnan(rps)) {
        const auto& n = h->me.act.rps;
        const bool same = std::adjacent_find(n.begin(), n.end(), std::not_equal_to<>()) == n.end();
        rps = (same && !n.empty() && !h->ship->has_cpp()) ? n.front() : h->ship->mean_main_rps(n);
      }
      h->make(rps);
      h->cmd = Commands{};
      h->cmd.rudder = h->me.act.rudder;
      h->cmd.rps = h->me.act.rps;
      h->cmd.pitch = h->me.act.pitch;
      h->cmd.rudder_status.assign(h->ship->rudders.size(), 2);
      h->pilot->start(h->me, h->cmd);
      h->pilot->update(h->me, h->period, h->cmd);
      h->started = true;
      h->t_first = t;
      h->k_last = 0;
      h->t_control = t;
      h->collect();
    } else {
      const double k = std::floor((t - h->t_first) / h->period + 1e-9);
      if (!(k < 1e15))
        fail(FTSIM_ERR_TIME, "t = " + std::to_string(t) + " s is more than 1e15 control periods " +
                                 "after the first step");
      if (k > static_cast<double>(h->k_last)) {
        const long kk = static_cast<long>(k);
        h->pilot->update(h->me, h->period * static_cast<double>(kk - h->k_last), h->cmd);
        h->k_last = kk;
        h->t_control = t;
        h->collect();
      }
    }
    h->t_last = t;
    to_orders(h->cmd, *orders);
    stopped = h->finished;
    if (stopped) h->message = "the autopilot has finished (" + h->pilot->finish_reason() + ")";
  });
  return st == FTSIM_OK && stopped ? FTSIM_ERR_STOPPED : st;
}

ftsim_status ftsim_controller_set_track(ftsim_controller* h, const char* track_file) {
  if (!h) return FTSIM_ERR_NULL;
  return guarded(h->message, [&] {
    need(track_file, "track_file");
    const io::XmlSection keep = h->autopilot;
    try {
      h->set_track(track_file);
      h->restart();
    } catch (...) {
      h->autopilot = keep;
      h->restart();
      throw;
    }
  });
}

ftsim_status ftsim_controller_set_desired_speed(ftsim_controller* h, double speed) {
  if (!h) return FTSIM_ERR_NULL;
  return guarded(h->message, [&] {
    if (!std::isfinite(speed) || speed < 0)
      fail(FTSIM_ERR_STATE, "desired speed must be a finite number >= 0 m/s");
    const io::XmlSection keep = h->autopilot;
    try {
      capi::set_constant_speed(h->autopilot, speed);
      h->restart();
    } catch (...) {
      h->autopilot = keep;
      h->restart();
      throw;
    }
  });
}

ftsim_status ftsim_controller_reset(ftsim_controller* h) {
  if (!h) return FTSIM_ERR_NULL;
  return guarded(h->message, [&] { h->restart(); });
}

ftsim_status ftsim_controller_status_get(ftsim_controller* h, ftsim_controller_status* s) {
  if (!h) return FTSIM_ERR_NULL;
  return guarded(h->message, [&] {
    need(s, "status");
    std::memset(s, 0, sizeof *s);
    s->cross_track_error = h->column("cross_track");
    s->heading_error = units::deg(h->column("heading_error"));
    s->desired_heading = units::deg(h->column("desired_heading"));
    s->along_track = h->column("along_track");
    const double wp = h->column("waypoint");
    s->waypoint_index = std::isfinite(wp) ? static_cast<int>(wp) : 0;
    s->finished = h->finished ? 1 : 0;
    h->events_reported.swap(h->events);
    h->events.clear();
    s->events = static_cast<int>(h->events_reported.size());
    s->warnings = static_cast<int>(h->warnings.size());
    s->last_control_time = h->t_control;
    s->control_period = h->period;
    s->n_rudders = static_cast<int>(h->ship->rudders.size());
    s->n_propellers = static_cast<int>(h->ship->propellers.size());
    s->has_pitch = h->ship->has_cpp() ? 1 : 0;
  });
}

ftsim_status ftsim_controller_event_text(const ftsim_controller* h, int index, char* buffer,
                                         size_t size) {
  if (!h) return FTSIM_ERR_NULL;
  if (index < 0 || index >= static_cast<int>(h->events_reported.size())) return FTSIM_ERR_STATE;
  return text_out(h->events_reported[static_cast<std::size_t>(index)], buffer, size);
}

ftsim_status ftsim_controller_warning_text(const ftsim_controller* h, int index, char* buffer,
                                           size_t size) {
  if (!h) return FTSIM_ERR_NULL;
  if (index < 0 || index >= static_cast<int>(h->warnings.size())) return FTSIM_ERR_STATE;
  return text_out(h->warnings[static_cast<std::size_t>(index)], buffer, size);
}

const char* ftsim_controller_message(const ftsim_controller* h) {
  return h ? h->message.c_str() : "the controller handle is NULL";
}

void ftsim_controller_close(ftsim_controller** h) {
  if (!h) return;
  delete *h;
  *h = nullptr;
}

// ------------------------------------------------------------------------------------------
// Ship model

}  // extern "C"

namespace {

/// ftsim_ship_open_scenario and capi::ship_open: the scenario of `scenario_file`, or `given`
/// (with `model` as its ship when not null).
ftsim_status open_ship(const char* scenario_file, const Scenario* given,
                       std::shared_ptr<const ShipModel> model, ftsim_ship** out, std::string& msg) {
  std::unique_ptr<ftsim_ship> h;
  const ftsim_status st = guarded(msg, [&] {
    need(out, "out");
    *out = nullptr;
    if (!given) need(scenario_file, "scenario_file");
    h = std::make_unique<ftsim_ship>();
    h->scenario = given ? *given : load_scenario(scenario_file);
    Resources resources;
    if (model) resources.put_ship(h->scenario.ship, std::move(model));
    h->setup = prepare(h->scenario, resources);
    h->ship = h->setup.ship;
    ship_limit(*h->ship);
    // External orders: no time limit of the run's own, no rows.
    SimConfig cfg = h->setup.config;
    cfg.t_max = 1e15 * cfg.dt;
    cfg.max_ticks = std::numeric_limits<long>::max();
    cfg.max_rows = std::numeric_limits<long>::max();
    cfg.record_forces = false;
    cfg.allow_unsafe_start = true;
    h->sim = std::make_unique<Simulation>(*h->ship, *h->setup.environment, cfg);
    h->start(h->setup.approach.init, 0.0);
  });
  if (st == FTSIM_OK) *out = h.release();
  return st;
}

}  // namespace

extern "C" {

ftsim_status ftsim_ship_open_scenario(const char* scenario_file, ftsim_ship** out, char* message,
                                      size_t message_size) {
  std::string msg;
  const ftsim_status st = open_ship(scenario_file, nullptr, nullptr, out, msg);
  if (st != FTSIM_OK) copy_message(msg, message, message_size);
  return st;
}

ftsim_status ftsim_ship_get_info(const ftsim_ship* h, ftsim_ship_info* info) {
  if (!h) return FTSIM_ERR_NULL;
  if (!info) return FTSIM_ERR_NULL;
  const SimConfig& c = h->setup.config;
  const Particulars& p = h->ship->particulars;
  info->tick = c.dt;
  info->control_period = c.dt * c.control_every;
  info->duration = c.t_max;
  info->lpp = p.lpp;
  info->beam = p.beam;
  info->draft = p.draft;
  info->n_rudders = static_cast<int>(h->ship->rudders.size());
  info->n_propellers = static_cast<int>(h->ship->propellers.size());
  info->has_pitch = h->ship->has_cpp() ? 1 : 0;
  return FTSIM_OK;
}

ftsim_status ftsim_ship_step(ftsim_ship* h, const ftsim_orders* orders, double dt,
                             ftsim_measurement* state) {
  if (!h) return FTSIM_ERR_NULL;
  bool stopped = false;
  const ftsim_status st = guarded(h->message, [&] {
    need(orders, "orders");
    if (h->run->ended()) {
      stopped = true;
      if (state) from_measurement(h->run->measurement(), *state);
      h->message =
          "the run has ended (" + h->run->end_reason() + "): ftsim_ship_set_state to start again";
      return;
    }
    if (!(dt > 0) || !std::isfinite(dt))
      fail(FTSIM_ERR_TIME, "dt must be a positive number of seconds, got " + std::to_string(dt));
    if (dt / h->setup.config.dt > 1e7)
      fail(FTSIM_ERR_TIME, "dt " + std::to_string(dt) + " s is more than 1e7 ticks of " +
                               std::to_string(h->setup.config.dt) + " s in one step");
    int n = 0;
    try {
      n = ticks_for_period(dt, h->setup.config.dt, "ship step dt");
    } catch (const InputError& e) {
      fail(FTSIM_ERR_TIME, e.what());
    }
    from_orders(*orders, *h->ship, h->cmd);  // checked before anything changes
    h->run->orders() = h->cmd;
    for (int k = 0; k < n; ++k)
      if (!h->run->step()) {
        stopped = true;
        break;
      }
    if (state) from_measurement(h->run->measurement(), *state);
    if (stopped)
      h->message =
          "the run has ended (" + h->run->end_reason() + "): ftsim_ship_set_state to start again";
  });
  return st == FTSIM_OK && stopped ? FTSIM_ERR_STOPPED : st;
}

ftsim_status ftsim_ship_get_state(ftsim_ship* h, ftsim_measurement* state) {
  if (!h) return FTSIM_ERR_NULL;
  return guarded(h->message, [&] {
    need(state, "state");
    from_measurement(h->run->measurement(), *state);
  });
}

ftsim_status ftsim_ship_set_state(ftsim_ship* h, const ftsim_measurement* state) {
  if (!h) return FTSIM_ERR_NULL;
  return guarded(h->message, [&] {
    need(state, "state");
    Measurement me;
    to_measurement(*state, *h->ship, 0.0, 0.0, me);
    InitialCondition init;
    init.state.eta = me.eta;
    init.state.nu = me.nu;
    init.actuators = me.act;
    h->start(init, me.t);
  });
}

ftsim_status ftsim_ship_environment(ftsim_ship* h, ftsim_environment* env) {
  if (!h) return FTSIM_ERR_NULL;
  return guarded(h->message, [&] {
    need(env, "env");
    const EnvironmentSample& e = h->run->measurement().env;
    env->depth = e.depth;
    env->depth_bow = e.depth_bow;
    env->depth_stern = e.depth_stern;
    env->water_level = e.water_level;
    env->current_north = e.current[0];
    env->current_east = e.current[1];
    env->wind_speed = e.wind_speed;
    env->wind_from = e.wind_from;
    env->bank_present = e.bank.present ? 1 : 0;
    env->bank_distance_port = e.bank.dist_port;
    env->bank_distance_starboard = e.bank.dist_starboard;
    env->bank_toe_port = e.bank.toe_port;
    env->bank_toe_starboard = e.bank.toe_starboard;
    env->outside_domain = e.outside_domain ? 1 : 0;
  });
}

ftsim_status ftsim_ship_events(ftsim_ship* h, int* count) {
  if (!h) return FTSIM_ERR_NULL;
  return guarded(h->message, [&] {
    need(count, "count");
    const auto& ev = h->run->events();
    h->events_reported.clear();
    for (std::size_t i = h->events_seen; i < ev.size(); ++i)
      h->events_reported.push_back(event_text(ev[i]));
    h->events_seen = ev.size();
    *count = static_cast<int>(h->events_reported.size());
  });
}

ftsim_status ftsim_ship_event_text(const ftsim_ship* h, int index, char* buffer, size_t size) {
  if (!h) return FTSIM_ERR_NULL;
  if (index < 0 || index >= static_cast<int>(h->events_reported.size())) return FTSIM_ERR_STATE;
  return text_out(h->events_reported[static_cast<std::size_t>(index)], buffer, size);
}

const char* ftsim_ship_message(const ftsim_ship* h) {
  return h ? h->message.c_str() : "the ship handle is NULL";
}

void ftsim_ship_close(ftsim_ship** h) {
  if (!h) return;
  delete *h;
  *h = nullptr;
}

}  // extern "C"

// ------------------------------------------------------------------------------------------
// From memory (capi/in_memory.hpp: the Python module's handles)

namespace ftsim::capi {

ftsim_status ship_open(const Scenario& s, std::shared_ptr<const ShipModel> ship, ftsim_ship** out,
                       std::string& message) {
  return open_ship(nullptr, &s, std::move(ship), out, message);
}

ftsim_status controller_open(const std::string& autopilot_file,
                             std::shared_ptr<const ShipModel> ship,
                             const ftsim_controller_options* options, ftsim_controller** out,
                             std::string& message) {
  if (!ship) {
    message = "controller_open: no ship model";
    return FTSIM_ERR_NULL;
  }
  return open_controller(autopilot_file.c_str(), nullptr, std::move(ship), options, out, message);
}

std::string ship_end_reason(const ftsim_ship* h) {
  return h && h->run && h->run->ended() ? h->run->end_reason() : std::string();
}

}  // namespace ftsim::capi
