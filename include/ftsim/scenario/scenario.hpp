#pragma once
// A scenario = one ship, one environment, one autopilot (standard manoeuvre or controller), the
// approach (speed, optional propeller rate, position, heading) and the run settings. Read from a
// scenario XML file (docs/scenario.md) or built in memory by the manoeuvre commands of the CLI.
// Runs: scenario/run_plan.hpp (prepare -> execute -> summarize -> write).
#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ftsim/environment/environment_spec.hpp"
#include "ftsim/model/ship_model.hpp"
#include "ftsim/sim/dynamics.hpp"
#include "ftsim/sim/pilot_spec.hpp"

namespace ftsim {

struct Scenario {
  std::string name = "scenario";
  std::string file;  // scenario file (empty when built in memory)
  std::string ship;  // ship folder (absolute, or relative to the working directory)
  /// The pilot as a typed spec: built by code (the manoeuvre commands, calibration, sweeps) or
  /// read from the autopilot file once, strictly, when the scenario is loaded (read_autopilot,
  /// scenario/scenario_reader.hpp). Study and autotune axes edit a copy (PilotSpec::with_field);
  /// what needs the ship is checked by prepare (PilotSpec::for_ship, make).
  PilotSpecPtr pilot;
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
  /// SimConfig::cancel of the run (not in XML: set by the Python module for Ctrl-C).
  const std::atomic<bool>* cancel = nullptr;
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

}  // namespace ftsim
