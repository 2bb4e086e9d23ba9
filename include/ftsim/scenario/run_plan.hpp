#pragma once
// One way through a run (docs/architecture.md):
//   prepare(Scenario, Resources) -> RunPlan    every load and check, once: ship, environment,
//                                              steady approach, pilot spec, step and rates
//   execute(RunPlan, RunRecording) -> RunOutput  the loop (sim/simulation.hpp); no file I/O
//   summarize(RunPlan, RunOutput) -> summary.json's content
//   write_run(RunOutput, DIR)                  the folder, complete or not at all
// A RunPlan is immutable: it can be executed many times (each execution makes its own pilot
// from the plan's typed spec) and from several threads at once.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "ftsim/environment/environment.hpp"
#include "ftsim/pilotfile/pilot_registry.hpp"
#include "ftsim/record/record.hpp"
#include "ftsim/scenario/resources.hpp"
#include "ftsim/scenario/scenario.hpp"
#include "ftsim/sim/simulation.hpp"
#include "ftsim/sim/steady_state.hpp"

namespace ftsim {

struct RunPlan {
  Scenario scenario;  // as given to prepare()
  std::shared_ptr<const ShipModel> ship;
  std::shared_ptr<const Environment> environment;
  SimConfig config;            // step, control and output periods, integrator, guards
  SteadyApproach approach;     // the initial condition
  double depth = 0;            // water depth at the start (m, inf = deep)
  PilotSpecPtr pilot;          // the typed pilot (read from the autopilot file, or given)
  PilotContext pilot_context;  // its model and environment point into `ship` and `environment`
  std::string manoeuvre;       // type_auto
};

/// The step, control and output periods, duration and integrator of a run of `s` with ship `m`:
/// the default step is the largest <= default_dt(ship) that divides the control period (the
/// autopilot's RunFreq, or the scenario's control_period; both: they must agree) or 1 s.
SimConfig run_config(const Scenario& s, const ShipModel& m);

/// Load (through `resources`) and check everything a run of `s` needs. InputError on a bad
/// scenario, ship, environment or autopilot (with file:line where one is known).
RunPlan prepare(const Scenario& s, Resources& resources);

struct RunOutput {
  RunResult result;
  SteadyApproach approach;
  std::shared_ptr<const ShipModel> ship;
  SimConfig config;
  double depth = 0;       // water depth at the start (m, inf = deep)
  std::string manoeuvre;  // type_auto
  nlohmann::json kpis;
  nlohmann::json summary;  // the whole summary (summary.json)
  /// ConfinedEnvironment::notes (e.g. the PROJ operation that placed the mesh): summary.json's
  /// "environment".
  std::vector<std::pair<std::string, std::string>> environment_notes;
};

/// Where a run's rows go. By default every row is kept in RunOutput::result.trajectory; with
/// keep_trajectory = false the rows only stream to `sink` and the KPIs are computed from the
/// few channels their extractor needs (manoeuvres::kpi_channels) or on the fly, so the memory of a
/// run does not grow with its length beyond those channels.
struct RunRecording {
  RowSink* sink = nullptr;
  bool keep_trajectory = true;
};

/// Run a prepared plan: the pilot from the plan's spec, the simulation, the KPIs (none for a run
/// that went wrong) and the summary.
RunOutput execute(const RunPlan& plan, const RunRecording& rec = {});

/// summary.json of an executed plan.
nlohmann::json summarize(const RunPlan& plan, const RunOutput& out);

/// prepare + execute with resources of its own (the ship `ship` if given, else loaded).
RunOutput run_scenario(const Scenario& s, std::shared_ptr<const ShipModel> ship = nullptr,
                       const RunRecording& rec = {});
/// prepare + execute with shared resources.
RunOutput run_scenario(const Scenario& s, Resources& resources, const RunRecording& rec = {});

/// The absolute times (UTC s) a run of `s` may sample a time-varying mesh field: start_time to
/// start_time + duration (default 3600 s), widened by one hour on both sides for what looks ahead
/// (the PMTC's prediction). nullopt without a start_time. A Resources a program owns takes it
/// (Resources::set_time_window) so that a big model output is read for this window only.
std::optional<std::pair<double, double>> run_time_window(const Scenario& s);
/// The union of run_time_window over the scenarios that have one (nullopt: none has).
std::optional<std::pair<double, double>> runs_time_window(
    const std::vector<const Scenario*>& scenarios);

/// summary.json and events.csv into an existing folder (trajectory.csv too unless the run streamed
/// its rows, i.e. out.result.trajectory has no columns; events.csv not if `events_streamed`: an
/// EventCsvSink of the run wrote it). OutputError on failure.
void write_run_files(const RunOutput& out, const std::string& dir, bool events_streamed = false);

/// Write DIR/trajectory.csv, DIR/summary.json and DIR/events.csv through an OutputFolder: into
/// a fresh temporary folder renamed into place, so DIR never mixes two runs' files.
void write_run(const RunOutput& out, const std::string& dir);

}  // namespace ftsim
