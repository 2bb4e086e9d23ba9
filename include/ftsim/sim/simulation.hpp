#pragma once
// The run loop. Time is an integer tick count: t = tick * dt. The pilot runs every
// `control_every` ticks (zero-order hold), a row is recorded every `output_every` ticks, actuators
// follow their orders with rate limits (linearly within a tick), and events (grounding, bank
// contact, leaving the domain, non-finite state) are checked every tick.
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "ftsim/environment/environment.hpp"
#include "ftsim/model/ship_model.hpp"
#include "ftsim/record/record.hpp"
#include "ftsim/sim/dynamics.hpp"
#include "ftsim/sim/integrator.hpp"
#include "ftsim/sim/pilot.hpp"

namespace ftsim {

struct SimConfig {
  double dt = 0.1;        // integration tick (s)
  int control_every = 1;  // control period = control_every * dt
  int output_every = 10;  // output period = output_every * dt
  double t_max = 3600.0;  // hard stop (s)
  std::string integrator = "rk4";
  IntegratorOptions integrator_options;
  bool stop_on_grounding = true;
  bool stop_on_bank_contact = true;
  bool stop_outside_domain = true;
  bool record_forces = true;  // named force terms in the output
  /// Bank geometry (bank lines, toes, lateral profile) of the integration stages: sampled at
  /// every stage, held from the tick's start, or extrapolated from the last two tick ends
  /// (docs/environment.md, measured effect on the Panama KPIs).
  BankSampling bank_sampling = BankSampling::stage;
  /// Guards (docs/bad_inputs.md): a run longer than max_ticks steps or max_rows output rows is
  /// refused before it starts; an explicit step (rk4) above the stability bound is refused.
  long max_ticks = 50'000'000;
  long max_rows = 5'000'000;
  /// Starting aground / in bank contact / outside the domain: an InputError unless this is set,
  /// in which case it is a warning in the result.
  bool allow_unsafe_start = false;
  /// Set by another thread to stop the run at the next tick (Ctrl-C in Python): the run ends
  /// with end_reason and failure "interrupted", its rows so far kept. Null: never.
  const std::atomic<bool>* cancel = nullptr;
};

/// The largest RK4 step that is stable for the ship's fastest free mode (heave, roll or pitch):
/// RK4 is stable for an undamped oscillator while omega dt < 2.83; ftsim keeps a margin and
/// refuses dt > 2 / omega_max, omega^2 = C / (M_RB + A) of each mode (restoring C from the
/// particulars: rho g A_w, rho g V GM_T, rho g V GM_L).
double rk4_stability_bound(const ShipModel& model, const Mat6& added_mass);

/// Choose the conventional tick for a ship: 0.005 s * sqrt(L_pp / m), so model and full scale
/// runs are Froude-similar step by step (0.089 s for a 320 m ship, 0.013 s at 1/45.7 scale).
double default_dt(const Particulars& p);

/// Validated rates: throws InputError if a period is not a positive whole multiple of dt.
int ticks_for_period(double period, double dt, const std::string& what);

struct RunResult {
  Trajectory trajectory;  // every row (run() without a sink); empty when the rows were streamed
  std::vector<Event> events;
  std::string end_reason;
  /// Why the run went wrong (non-finite state, ...), empty for a run that ended properly
  /// (pilot finished, an event, the time limit). A failed run has no KPIs.
  std::string failure;
  std::vector<std::string> warnings;  // listed once in summary.json and on stderr
  double sailed_time = 0;
  RigidState final_state;
  Actuators final_actuators;
  long rhs_evaluations = 0;
  long ticks = 0;
};

struct InitialCondition {
  RigidState state;
  Actuators actuators;  // initial rudder angles and propeller rates (sized to the model)
};

class Simulation;

/// One run, advanced a tick at a time: Simulation::run is a loop over it (bit for bit the same
/// run). The constructor does what happens at t0 (guards, the sink's columns, the pilot's start
/// and its first orders, the first row); step() integrates one tick and returns false once the
/// run has ended (the pilot finished, an event stopped it, the time limit); finish() closes the
/// sink and gives the result.
///
/// Without a pilot (nullptr: "external orders", the C ABI's ship model) nobody decides the
/// orders: the caller sets orders() before each step(); the run then has no time limit of its
/// own (SimConfig::t_max still bounds it) and records rows only when a sink is given.
class SimulationRun {
 public:
  /// t_start: the time of tick 0 (t = t_start + tick dt); 0 in every ftsim run.
  SimulationRun(const Simulation& sim, const InitialCondition& init, Pilot* pilot, RowSink* sink,
                double t_start = 0.0);
  ~SimulationRun();
  SimulationRun(const SimulationRun&) = delete;
  SimulationRun& operator=(const SimulationRun&) = delete;

  /// One tick. False when the run has ended (then nothing more happens).
  bool step();
  bool ended() const;
  /// sink.end() and the result (once).
  RunResult finish();

  /// The orders held for the next tick (external orders: set them; with a pilot: its last).
  Commands& orders();
  /// What a pilot measures at the current tick (t, state, actuators, limits, environment).
  const Measurement& measurement();
  long tick() const;
  double time() const;
  RigidState state() const;
  const Actuators& actuators() const;
  /// The events so far and why the run ended ("" while it runs).
  const std::vector<Event>& events() const;
  const std::string& end_reason() const;
  const std::string& failure() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class Simulation {
 public:
  Simulation(const ShipModel& model, const Environment& env, SimConfig cfg);
  /// Run from `init` with `pilot` until the pilot finishes, an event stops the run, or t_max.
  /// The rows are kept in RunResult::trajectory.
  RunResult run(const InitialCondition& init, Pilot& pilot) const;
  /// The same, streaming every row to `sink` as it is produced (begin, row..., end); nothing is
  /// kept in RunResult::trajectory, so memory does not grow with the run's length.
  RunResult run(const InitialCondition& init, Pilot& pilot, RowSink& sink) const;

  const ShipModel& model() const { return model_; }
  const SimConfig& config() const { return cfg_; }
  const Environment& environment() const { return env_; }

 private:
  const ShipModel& model_;
  const Environment& env_;
  SimConfig cfg_;
};

}  // namespace ftsim
