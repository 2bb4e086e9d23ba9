#pragma once
// A scenario = one ship, one environment, one autopilot (standard manoeuvre or controller), the
// approach (speed, optional propeller rate, position, heading) and the run settings. Read from a
// scenario XML file (docs/scenario.md) or built in memory by the manoeuvre commands of the CLI.
// run_scenario(): steady approach -> the pilot's typed spec (read from the autopilot file, or
// given) -> Simulation -> KPIs + summary.
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ftsim/environment/environment_spec.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/model/ship_model.hpp"
#include "ftsim/sim/pilot_registry.hpp"
#include "ftsim/sim/simulation.hpp"
#include "ftsim/sim/steady_state.hpp"

namespace ftsim {

struct Scenario {
  std::string name = "scenario";
  std::string file;  // scenario file (empty when built in memory)
  std::string ship;  // ship folder (absolute, or relative to the working directory)
  /// The pilot: either a typed spec built by code (the manoeuvre commands, calibration, sweeps),
  /// or an autopilot file's root section, read into its spec at the start of each run (the study
  /// and autotune axes edit the file's fields by name before that). The spec wins when both are
  /// set.
  PilotSpecPtr pilot;
  io::XmlSection autopilot;
  std::string autopilot_file;   // where the file is (or, for a spec, where its XML is written)
  EnvironmentSpec environment;  // default: deep open water
  std::string base_dir = ".";   // folder of the scenario file
  double speed = 0;             // approach speed through the water (m/s)
  std::optional<double> rps;    // approach propeller rate (1/s); nullopt = self-propulsion
  double x0 = 0, y0 = 0, heading = 0;    // m, m, rad
  std::optional<double> dt;              // s; nullopt = default_dt(ship)
  std::optional<double> control_period;  // s; nullopt = dt
  std::optional<double> output_period;   // s; nullopt = the multiple of dt closest to 1 s
  std::string integrator = "rk4";
  std::optional<double> duration;  // run time limit (s); nullopt = 3600 s
  /// Absolute start (UTC s since 1970; field start_time = "2018-01-03T05:20:00Z"): simulation
  /// time 0 of the mesh / tide-gauge fields. nullopt = no absolute time (those fields refuse).
  std::optional<double> start_time;
  double water_level_offset = 0;  // m, added to every water level (a study's sweep axis)
  /// Field stop_on_bank_contact (1/0, default 1): whether bank contact ends the run (it is an
  /// event either way; grounding always ends it).
  bool stop_on_bank_contact = true;
  int pilot_jobs = 1;  // threads the pilot may use (command line --jobs; not in XML)
  // SimConfig::bank_sampling; `bank_sampling` in the file (docs/scenario.md, docs/environment.md).
  BankSampling bank_sampling = BankSampling::stage;
};

/// Read a scenario file; relative paths resolve against the scenario's folder. Every field is
/// validated (unknown fields, NaN, negative speeds, missing files: InputError).
Scenario load_scenario(const std::string& path);

/// Whether `path` is a thesis Table 10.1 input list rather than a scenario XML file: its first
/// non-blank character (after a UTF-8 byte-order mark) is not '<'. False if it cannot be read.
bool is_input_list(const std::string& path);

/// What a Table 10.1 input list does not give (`ftsim run LIST`).
struct InputListRun {
  double speed = 0;             // approach speed through the water (m/s), required
  EnvironmentSpec environment;  // default: deep still water, as a scenario without one
  std::optional<double> duration;
};

/// The scenario of `ftsim run LIST`: EQP the ship (an ftsim ship), the untagged line the
/// autopilot file, ALG the track, with the rules of a scenario's input_list field (the FHR-format
/// entries LDC, BEW, RMP, CNT, BOD, SNE, INI, KAN, OEV are errors naming their line). A missing
/// EQP or autopilot line, or a TRACKCONTROL / VOLG_BAAN autopilot without an ALG line or a track
/// field, is an InputError naming the list and the entry to add. Everything else has the
/// defaults of a scenario file without those fields: x0 = y0 = 0, heading 0, self-propulsion
/// rate, default dt / control / output periods, rk4, duration 3600 s (unless `run` sets one).
Scenario scenario_from_input_list(const std::string& path, const InputListRun& run);

/// A uniform-depth environment: depth in m, or ukc in % of the draft (depth = T (1 + ukc/100)),
/// or neither (deep water). `what` names the source in messages (e.g. "--ukc").
EnvironmentSpec uniform_environment(std::optional<double> depth, std::optional<double> ukc_pct,
                                    const std::string& what = "command line");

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

/// Where a scenario run's rows go. By default every row is kept in RunOutput::result.trajectory;
/// with keep_trajectory = false the rows only stream to `sink` and the KPIs are computed from the
/// few channels their extractor needs (manoeuvres::kpi_channels) or on the fly, so the memory of a
/// run does not grow with its length beyond those channels.
struct RunRecording {
  RowSink* sink = nullptr;
  bool keep_trajectory = true;
};

/// Run a scenario (the ship is loaded from scenario.ship unless given).
RunOutput run_scenario(const Scenario& s, std::shared_ptr<const ShipModel> ship = nullptr,
                       const RunRecording& rec = {});

/// summary.json and events.csv into an existing folder (trajectory.csv too unless the run streamed
/// its rows, i.e. out.result.trajectory has no columns). OutputError on failure.
void write_run_files(const RunOutput& out, const std::string& dir);

/// Write DIR/trajectory.csv, DIR/summary.json and DIR/events.csv through an OutputFolder: into
/// a fresh temporary folder renamed into place, so DIR never mixes two runs' files.
void write_run(const RunOutput& out, const std::string& dir);

}  // namespace ftsim
