#include "ftsim/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include "ftsim/core/error.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/sim/actuators.hpp"

namespace ftsim {

double default_dt(const Particulars& p) { return 0.005 * std::sqrt(p.lpp); }

int ticks_for_period(double period, double dt, const std::string& what) {
  if (!(period > 0) || !(dt > 0))
    throw InputError(what + ": period " + std::to_string(period) + " s must be positive");
  const double k = period / dt;
  const double kr = std::round(k);
  if (kr < 1 || std::abs(k - kr) > 1e-9 * std::max(1.0, k))
    throw InputError(what + ": period " + std::to_string(period) +
                     " s is not a whole multiple of the step " + std::to_string(dt) + " s");
  return static_cast<int>(kr);
}

Simulation::Simulation(const ShipModel& model, const Environment& env, SimConfig cfg)
    : model_(model), env_(env), cfg_(std::move(cfg)) {
  if (!(cfg_.dt > 0) || !std::isfinite(cfg_.dt))
    throw InputError("time step must be positive, got " + std::to_string(cfg_.dt));
  if (cfg_.control_every < 1 || cfg_.output_every < 1)
    throw InputError("control and output periods must be whole multiples (>= 1) of the step");
}

namespace {

/// What a row's ship columns are computed from.
struct RowInputs {
  double t;
  const Vec6& eta;
  const Vec6& nu;
  const Vec6& nu_r;  // relative to the water
  const EnvironmentSample& e;
  double draft, lpp;
  double z_bow() const { return eta[kHeave] - 0.5 * lpp * std::sin(eta[kPitch]); }
  double z_stern() const { return eta[kHeave] + 0.5 * lpp * std::sin(eta[kPitch]); }
};

/// The ship columns of the trajectory: name, unit and value in one list (the header and every
/// row are made from it). Units at the edge: degrees, knots (docs/conventions.md).
struct ShipColumn {
  const char* name;
  const char* unit;
  double (*value)(const RowInputs&);
};
using R = const RowInputs&;
constexpr ShipColumn kShipColumns[] = {
    {"time", "s", [](R r) { return r.t; }},
    {"x", "m", [](R r) { return r.eta[0]; }},
    {"y", "m", [](R r) { return r.eta[1]; }},
    {"z", "m", [](R r) { return r.eta[2]; }},
    {"roll", "deg", [](R r) { return units::to_deg(r.eta[3]); }},
    {"pitch", "deg", [](R r) { return units::to_deg(r.eta[4]); }},
    {"heading", "deg", [](R r) { return units::to_deg(units::wrap_2pi(r.eta[5])); }},
    {"u", "m/s", [](R r) { return r.nu[0]; }},
    {"v", "m/s", [](R r) { return r.nu[1]; }},
    {"w", "m/s", [](R r) { return r.nu[2]; }},
    {"p", "deg/s", [](R r) { return units::to_deg(r.nu[3]); }},
    {"q", "deg/s", [](R r) { return units::to_deg(r.nu[4]); }},
    {"r", "deg/s", [](R r) { return units::to_deg(r.nu[5]); }},
    {"speed", "kn", [](R r) { return units::to_kn(std::hypot(r.nu[0], r.nu[1])); }},
    {"u_water", "m/s", [](R r) { return r.nu_r[0]; }},
    {"v_water", "m/s", [](R r) { return r.nu_r[1]; }},
    {"drift", "deg", [](R r) { return units::to_deg(std::atan2(-r.nu_r[1], r.nu_r[0])); }},
    {"depth", "m", [](R r) { return r.e.depth; }},
    {"ukc", "m", [](R r) { return r.e.depth - r.draft - r.eta[kHeave]; }},
    {"ukc_bow", "m", [](R r) { return r.e.depth_bow - r.draft - r.z_bow(); }},
    {"ukc_stern", "m", [](R r) { return r.e.depth_stern - r.draft - r.z_stern(); }},
    // Gross UKC, thesis (7.2): (bed depth + water level) - draft, in % of the draft (static: no
    // squat; the ukc columns above include it).
    {"ukc_gross", "%", [](R r) { return 100.0 * (r.e.depth - r.draft) / r.draft; }},
    {"ukc_gross_bow", "%", [](R r) { return 100.0 * (r.e.depth_bow - r.draft) / r.draft; }},
    {"ukc_gross_stern", "%", [](R r) { return 100.0 * (r.e.depth_stern - r.draft) / r.draft; }},
    {"sinkage", "m", [](R r) { return r.eta[kHeave]; }},
    {"trim", "m", [](R r) { return r.lpp * std::sin(r.eta[kPitch]); }},
    {"current_north", "m/s", [](R r) { return r.e.current[0]; }},
    {"current_east", "m/s", [](R r) { return r.e.current[1]; }},
    {"wind_speed", "m/s", [](R r) { return r.e.wind_speed; }},
    {"wind_from", "deg", [](R r) { return units::to_deg(r.e.wind_from); }},
};

std::vector<Column> base_columns(const ShipModel& m) {
  std::vector<Column> c;
  for (const auto& col : kShipColumns) c.push_back({col.name, col.unit});
  for (const auto& r : m.rudders) c.push_back({"rudder" + std::to_string(r.id), "deg"});
  for (const auto& p : m.propellers) c.push_back({"n" + std::to_string(p.id), "rpm"});
  for (const auto& p : m.propellers) c.push_back({"thrust" + std::to_string(p.id), "N"});
  for (const auto& p : m.propellers)
    if (p.is_cpp()) c.push_back({"pitch_ratio" + std::to_string(p.id), "-"});
  return c;
}

const char* kForceNames[6] = {"X", "Y", "Z", "K", "M", "N"};
const char* kForceUnits[6] = {"N", "N", "N", "Nm", "Nm", "Nm"};
const char* kStateNames[12] = {"x", "y", "z", "roll", "pitch", "heading",
                               "u", "v", "w", "p",    "q",     "r"};

}  // namespace

double rk4_stability_bound(const ShipModel& model, const Mat6& added_mass) {
  // Without the hydrostatics component the ship has no restoring, hence no fast free modes.
  if (!model.find_component("hydrostatics")) return std::numeric_limits<double>::infinity();
  const Particulars& p = model.particulars;
  const double rho_g = p.rho * ShipModel::units_g();
  const Mat6 m = model.rigid_body_mass() + added_mass;
  const double c[3] = {rho_g * p.waterplane_area, rho_g * p.volume * p.gm_t,
                       rho_g * p.volume * p.gm_l};
  const int dof[3] = {kHeave, kRoll, kPitch};
  double omega_max = 0;
  for (int k = 0; k < 3; ++k) {
    const double mk = m(dof[k], dof[k]);
    if (mk > 0 && c[k] > 0) omega_max = std::max(omega_max, std::sqrt(c[k] / mk));
  }
  return omega_max > 0 ? 2.0 / omega_max : std::numeric_limits<double>::infinity();
}

RunResult Simulation::run(const InitialCondition& init, Pilot& pilot) const {
  TrajectorySink keep;
  RunResult res = run(init, pilot, keep);
  res.trajectory = keep.take();
  return res;
}

struct SimulationRun::Impl {
  const ShipModel& m;
  const SimConfig& cfg;
  Pilot* pilot;
  RowSink* sink;
  const double t_start;
  std::size_t nr, np;
  bool pitched;
  ShipDynamics dyn;
  std::unique_ptr<Integrator> integrator;
  double dt, draft;
  RunResult res;
  std::size_t ncols = 0;
  StateVector x, x_prev;
  Actuators act;
  Commands cmd;
  ActuatorLayer actuators;
  // xd = f(t, x) at the current tick with its breakdown `bd`: the end-of-tick derivative of the
  // previous tick serves the measurement, the output row, the event checks and, as k1, the next
  // tick's integration (first-same-as-last), so every tick costs 4 RHS evaluations with RK4.
  StateVector xd;
  Measurement me;
  std::vector<double> row;
  bool in_bank_contact = false;
  long max_ticks = 0;
  long tick = 0;
  DynamicsBreakdown bd;
  Actuators a0, a1, at;
  double t0 = 0.0;
  Rhs rhs;
  bool stop = false;
  bool ended = false;
  bool finished = false;

  Impl(const Simulation& sim, const Environment& env, const InitialCondition& init, Pilot* p,
       RowSink* s, double ts)
      : m(sim.model()),
        cfg(sim.config()),
        pilot(p),
        sink(s),
        t_start(ts),
        nr(m.rudders.size()),
        np(m.propellers.size()),
        pitched(!init.actuators.pitch.empty()),
        dyn(m, env),
        actuators(m, check_init(m, init).actuators) {
    dyn.set_bank_sampling(cfg.bank_sampling);
    integrator = make_integrator(cfg.integrator, cfg.integrator_options);
    dt = cfg.dt;
    draft = m.particulars.draft;
    guards(init);
    begin_columns();
    x = pack(init.state);
    x_prev = x;
    act = init.actuators;
    cmd.rudder = act.rudder;
    cmd.rps = act.rps;
    cmd.pitch = act.pitch;
    cmd.rudder_status.assign(nr, 2);
    row.reserve(ncols + 8);
    // The right-hand side over a tick [t0, t0 + dt]: actuators interpolated from a0 to a1 (made
    // once: a std::function of this closure would allocate if built every tick).
    rhs = [this](double t, const StateVector& xs, StateVector& xdot) {
      const double sfrac = std::clamp((t - t0) / dt, 0.0, 1.0);
      for (std::size_t i = 0; i < nr; ++i)
        at.rudder[i] = a0.rudder[i] + sfrac * (a1.rudder[i] - a0.rudder[i]);
      for (std::size_t i = 0; i < np; ++i) at.rps[i] = a0.rps[i] + sfrac * (a1.rps[i] - a0.rps[i]);
      if (pitched)
        for (std::size_t i = 0; i < np; ++i)
          at.pitch[i] = a0.pitch[i] + sfrac * (a1.pitch[i] - a0.pitch[i]);
      dyn.derivative(t, xs, at, xdot);
    };
    max_ticks = static_cast<long>(std::ceil(cfg.t_max / dt - 1e-9));
    dyn.derivative(t_start, x, act, xd, &bd);
    measure(t_start);
    if (pilot) pilot->start(me, cmd);
    stop = check_events(t_start);
    if (!res.events.empty()) {
      // The start itself is unsafe (aground, in bank contact, outside the domain).
      const Event& e = res.events.front();
      const std::string what = "the run starts with " + e.kind + ": " + e.detail;
      if (!cfg.allow_unsafe_start && res.failure.empty())
        throw InputError(what + " (allow_unsafe_start to run it anyway)");
      res.warnings.push_back(what);
    }
    record(t_start);
    ended = stop;
  }

  static const InitialCondition& check_init(const ShipModel& m, const InitialCondition& init) {
    const std::size_t nr = m.rudders.size(), np = m.propellers.size();
    if (init.actuators.rudder.size() != nr || init.actuators.rps.size() != np)
      throw InputError("initial condition has " + std::to_string(init.actuators.rudder.size()) +
                       " rudders / " + std::to_string(init.actuators.rps.size()) +
                       " propellers; the ship has " + std::to_string(nr) + " / " +
                       std::to_string(np));
    if (!init.actuators.pitch.empty() && init.actuators.pitch.size() != np)
      throw InputError("initial condition has " + std::to_string(init.actuators.pitch.size()) +
                       " pitch ratios; the ship has " + std::to_string(np) + " propellers");
    if (m.has_cpp() && init.actuators.pitch.empty())
      throw InputError(
          "the ship has controllable-pitch propellers: the initial condition needs "
          "their pitch ratios (steady_approach gives them)");
    return init;
  }

  double time_of(long k) const { return t_start + static_cast<double>(k) * dt; }

  // Guards before the first step: the run's length and, for the explicit integrator, its step.
  void guards(const InitialCondition& init) {
    const double ticks_needed = std::ceil(cfg.t_max / dt - 1e-9);
    if (!(ticks_needed <= static_cast<double>(cfg.max_ticks)))
      throw InputError("the run would take " + std::to_string(ticks_needed) + " steps (" +
                       std::to_string(cfg.t_max) + " s at dt " + std::to_string(dt) +
                       " s), more than the bound of " + std::to_string(cfg.max_ticks) +
                       ": shorten the duration or enlarge the step");
    if (!(ticks_needed / cfg.output_every <= static_cast<double>(cfg.max_rows)))
      throw InputError("the run would write up to " +
                       std::to_string(ticks_needed / cfg.output_every) +
                       " output rows, more than the bound of " + std::to_string(cfg.max_rows) +
                       ": enlarge the output period");
    if (cfg.integrator == "rk4") {
      StateVector xs = pack(init.state);
      DynamicsBreakdown b0;
      StateVector xd0;
      dyn.derivative(t_start, xs, init.actuators, xd0, &b0);
      const double bound = rk4_stability_bound(m, b0.added_mass);
      if (dt > bound)
        throw InputError("dt " + std::to_string(dt) + " s is beyond the RK4 stability bound " +
                         std::to_string(bound) +
                         " s of this ship (2 / omega of its fastest heave/roll/pitch mode): use a "
                         "smaller step or the cvode integrator");
    }
  }

  void begin_columns() {
    if (!sink) return;
    std::vector<Column> columns = base_columns(m);
    if (cfg.record_forces) {
      for (const auto& c : m.components())
        for (int k = 0; k < 6; ++k)
          columns.push_back(
              {std::string(kForceNames[k]) + "_" + std::string(c->name()), kForceUnits[k]});
      // The named terms of components that are a sum of several (e.g. X_hull_beta,
      // K_hull_damping, Y_propeller1_hull, X_rudder1_drag): docs/tabular_model.md.
      for (const auto& c : m.components())
        for (const auto& term : c->term_names())
          for (int k = 0; k < 6; ++k)
            columns.push_back(
                {std::string(kForceNames[k]) + "_" + std::string(c->name()) + "_" + term,
                 kForceUnits[k]});
    }
    if (pilot)
      for (const auto& c : pilot->columns()) columns.push_back(c);
    ncols = columns.size();
    sink->begin(columns);
  }

  void measure(double t) {
    me.t = t;
    me.eta = x.head<6>();
    me.nu = x.tail<6>();
    me.nu_r = bd.nu_r;
    me.act = act;
    actuators.rudder_limits(me.rudder_limit);
    me.env.assign(bd.env);
    me.model = &m;
  }

  void record(double t) {
    if (!sink) return;
    row.clear();
    const Vec6 eta = x.head<6>(), nu = x.tail<6>();
    const RowInputs in{t, eta, nu, bd.nu_r, bd.env, draft, m.particulars.lpp};
    for (const auto& col : kShipColumns) row.push_back(col.value(in));
    for (double d : act.rudder) row.push_back(units::to_deg(d));
    for (double n : act.rps) row.push_back(units::to_rpm(n));
    for (double th : bd.scratch.thrust) row.push_back(th);
    for (std::size_t i = 0; i < np; ++i)
      if (m.propellers[i].is_cpp()) row.push_back(act.pitch[i]);
    if (cfg.record_forces)
      for (const auto& f : bd.component_forces)
        for (int k = 0; k < 6; ++k) row.push_back(f[k]);
    if (cfg.record_forces)
      for (const auto& terms : bd.term_forces)
        for (const auto& f : terms)
          for (int k = 0; k < 6; ++k) row.push_back(f[k]);
    if (pilot) pilot->values(row);
    row.resize(ncols, std::nan(""));
    sink->row(row);
  }

  /// An event: kept in the result and streamed to the sink as it happens.
  void add_event(Event e) {
    if (sink) sink->event(e);
    res.events.push_back(std::move(e));
  }

  bool check_events(double t) {
    const Vec6 eta = x.head<6>();
    for (int i = 0; i < 12; ++i)
      if (!std::isfinite(x[i])) {
        // Name the force term that went non-finite (or blew up) at the last finite state.
        // bd is at the non-finite state: look at the forces of the last finite one.
        DynamicsBreakdown last;
        StateVector xd_last;
        dyn.derivative(t - dt, x_prev, act, xd_last, &last);
        std::string term;
        double largest = 0;
        for (std::size_t k = 0; k < last.component_forces.size(); ++k) {
          const Vec6& f = last.component_forces[k];
          if (!f.allFinite()) {
            term = std::string(m.components()[k]->name()) + "' is non-finite";
            break;
          }
          if (f.cwiseAbs().maxCoeff() > largest) {
            largest = f.cwiseAbs().maxCoeff();
            term = std::string(m.components()[k]->name()) +
                   "' is the largest, |F| = " + std::to_string(largest);
          }
        }
        std::string detail = std::string("state '") + kStateNames[i] +
                             "' became non-finite at t = " + std::to_string(t) + " s";
        detail += " (force term '" + term + " at the last finite state)";
        add_event({t, "non_finite_state", detail, 0, 0});
        res.end_reason = "non-finite state";
        res.failure = detail;
        return true;
      }
    const auto& e = bd.env;
    if (e.outside_domain) {
      add_event({t, "outside_domain", "ship left the waterway / grid", eta[0], eta[1]});
      if (cfg.stop_outside_domain) {
        res.end_reason = "outside domain";
        return true;
      }
      return false;  // no bed outside the domain: not a grounding
    }
    const double lpp = m.particulars.lpp;
    const double z_bow = eta[kHeave] - 0.5 * lpp * std::sin(eta[kPitch]);
    const double z_stern = eta[kHeave] + 0.5 * lpp * std::sin(eta[kPitch]);
    const double keel[3] = {draft + z_bow, draft + eta[kHeave], draft + z_stern};
    const double bed[3] = {e.depth_bow, e.depth, e.depth_stern};
    const char* where[3] = {"bow", "midship", "stern"};
    for (int k = 0; k < 3; ++k)
      if (keel[k] >= bed[k]) {
        add_event({t, "grounding",
                   std::string("keel below the bed at the ") + where[k] + " (depth " +
                       std::to_string(bed[k]) + " m)",
                   eta[0], eta[1]});
        if (cfg.stop_on_grounding) {
          res.end_reason = "grounding";
          return true;
        }
        break;
      }
    const bool touching = e.bank.present && (e.bank.dist_port <= 0.5 * m.particulars.beam ||
                                             e.bank.dist_starboard <= 0.5 * m.particulars.beam);
    // When bank contact does not stop the run, record each contact once (when it begins).
    const bool new_contact = touching && !in_bank_contact;
    in_bank_contact = touching;
    if (new_contact) {
      add_event({t, "bank_contact",
                 e.bank.dist_port < e.bank.dist_starboard ? "port bank" : "starboard bank", eta[0],
                 eta[1]});
      if (cfg.stop_on_bank_contact) {
        res.end_reason = "bank contact";
        return true;
      }
    }
    return false;
  }

  bool step() {
    if (ended) return false;
    t0 = time_of(tick);
    if (pilot) {
      if (tick % cfg.control_every == 0 && tick > 0) {
        measure(t0);
        pilot->update(me, dt * cfg.control_every, cmd);
        for (auto& ev : pilot->take_events()) add_event(ev);
      } else if (tick == 0) {
        pilot->update(me, dt * cfg.control_every, cmd);
      }
    }
    // The run ends here: make sure the final state is the last row (the KPIs need the end).
    const bool last_recorded = tick % cfg.output_every == 0;
    if (pilot && pilot->finished()) {
      res.end_reason = pilot->finish_reason();
      if (!last_recorded) record(t0);
      ended = true;
      return false;
    }
    if (tick >= max_ticks) {
      res.end_reason = "time limit";
      if (!last_recorded) record(t0);
      ended = true;
      return false;
    }
    if (cfg.cancel && cfg.cancel->load(std::memory_order_relaxed)) {
      res.end_reason = res.failure = "interrupted";
      if (!last_recorded) record(t0);
      ended = true;
      return false;
    }
    if (cmd.rudder.size() != nr || cmd.rps.size() != np || (pitched && cmd.pitch.size() != np))
      throw SimulationError("pilot gave orders for a different number of rudders/propellers");
    // Actuator motion over this tick (sim/actuators.hpp: clamp, status, dead time, rates).
    a0 = act;
    actuators.step(t0, dt, cmd.rudder, cmd.rudder_status, cmd.rps, cmd.pitch, a1);
    at = a0;
    x_prev = x;
    integrator->advance_from(rhs, t0, t0 + dt, x, xd);
    act = a1;
    ++tick;
    const double t1 = time_of(tick);
    const bool out_tick = tick % cfg.output_every == 0;
    dyn.derivative(t1, x, act, xd, &bd);
    stop = check_events(t1);
    if (out_tick || stop) record(t1);
    ended = stop;
    return !stop;
  }

  RunResult finish() {
    if (finished) throw SimulationError("SimulationRun::finish called twice");
    finished = true;
    ended = true;
    res.ticks = tick;
    res.sailed_time = time_of(tick) - t_start;
    res.final_state = unpack(x);
    res.final_actuators = act;
    res.rhs_evaluations = integrator->evaluations() + tick + 1;  // + the end-of-tick derivatives
    if (sink) sink->end();
    if (res.end_reason.empty()) res.end_reason = "time limit";
    return std::move(res);
  }
};

SimulationRun::SimulationRun(const Simulation& sim, const InitialCondition& init, Pilot* pilot,
                             RowSink* sink, double t_start)
    : impl_(std::make_unique<Impl>(sim, sim.environment(), init, pilot, sink, t_start)) {}
SimulationRun::~SimulationRun() = default;
bool SimulationRun::step() { return impl_->step(); }
bool SimulationRun::ended() const { return impl_->ended; }
RunResult SimulationRun::finish() { return impl_->finish(); }
Commands& SimulationRun::orders() { return impl_->cmd; }
const Measurement& SimulationRun::measurement() {
  impl_->measure(impl_->time_of(impl_->tick));
  return impl_->me;
}
long SimulationRun::tick() const { return impl_->tick; }
double SimulationRun::time() const { return impl_->time_of(impl_->tick); }
RigidState SimulationRun::state() const { return unpack(impl_->x); }
const Actuators& SimulationRun::actuators() const { return impl_->act; }
const std::vector<Event>& SimulationRun::events() const { return impl_->res.events; }
const std::string& SimulationRun::end_reason() const { return impl_->res.end_reason; }
const std::string& SimulationRun::failure() const { return impl_->res.failure; }

RunResult Simulation::run(const InitialCondition& init, Pilot& pilot, RowSink& sink) const {
  SimulationRun run(*this, init, &pilot, &sink);
  while (run.step()) {
  }
  return run.finish();
}

}  // namespace ftsim
