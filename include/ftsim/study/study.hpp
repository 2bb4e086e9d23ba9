#pragma once
// Waterway studies (thesis 7.7.3.3): a base scenario swept over axes (departure time, speed,
// water-level offset, autopilot file, autopilot coefficients such as gains, initial lateral
// offset, ship), expanded into cases with stable ids, run on a thread pool that shares ships and
// meshes read-only, and reduced to statistics along the route and over departure time and to
// the admissible departure windows of a UKC rule. docs/studies.md.
//
// Layout of a study folder DIR:
//   DIR/plan.json           the expanded cases (ids, parameters) and the settings: written first
//   DIR/<id>/               trajectory.csv, summary.json, events.csv, case.json (written last:
//                           its presence marks the case complete, for --resume and merging)
//   DIR/<id>/failed.json    instead of case.json when the case failed (the error)
//   DIR/cases.csv, DIR/study.json, DIR/stats/*.csv|png   written by finalize_study()
// Every file is written to a temporary name and renamed.
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ftsim/scenario/scenario.hpp"
#include "ftsim/study/runner.hpp"

namespace ftsim::study {

/// One sweep axis: a kind and its values as text (converted when a case is made).
struct Axis {
  std::string kind;   // departure | speed | water_level_offset | autopilot | ship |
                      // initial_offset | coeff | ukc
  std::string field;  // for kind "coeff": the autopilot coefficient (e.g. COURSECONTROL_P); for
                      // "ukc" (optional): how messages name the sweep (e.g. "batch --ukc")
  std::vector<std::string> labels;  // what goes into cases.csv
  std::vector<double> numbers;      // SI values for numeric kinds (departure: UTC s)
  std::vector<std::string> texts;   // resolved paths for autopilot / ship
};

struct Manifest {
  std::string name, file;
  Scenario base;
  std::vector<Axis> axes;
  bool zip = false;  // axes combined element by element instead of as a product
  std::optional<double>
      ukc_min_pct;     // the UKC rule (thesis 7.7.3.3: 12.5 % in the Western Scheldt)
  double bin = 500.0;  // running-distance bin of the statistics (m)
  /// Field case_files: the files each case folder gets from the run (record/folder_sinks.hpp;
  /// default trajectory and events; summary.json and case.json always).
  std::vector<std::string> case_files = default_folder_sinks();
};

/// Read a study manifest (docs/studies.md); InputError naming file, line and field.
Manifest load_manifest(const std::string& path);

struct Case {
  std::string id;  // "c0000", "c0001", ... in expansion order (stable for a manifest)
  std::size_t index = 0;
  Scenario scenario;
  std::vector<std::pair<std::string, std::string>> params;  // axis name -> label
  std::string error;  // the sweep could not apply to the base scenario (SweepErrors::record)
};

/// What expand() does with a sweep value the base scenario cannot take (an autopilot without the
/// swept coefficient, a UKC on a bathymetry): throw the InputError, or record it in Case::error
/// (a batch reports such a case as failed and runs the others).
enum class SweepErrors { fail, record };

/// Every case of the manifest (product or zip of the axes; no axis = the base scenario alone).
std::vector<Case> expand(const Manifest& m, SweepErrors errors = SweepErrors::fail);

/// Deterministic subset for shard i of n (0-based i): the cases with index % n == i.
std::vector<Case> shard(const std::vector<Case>& cases, int i, int n);

struct RunOptions {
  int jobs = 1;
  bool resume = false;    // skip cases whose case.json exists
  bool progress = false;  // a progress bar with ETA on stderr (a TTY); else plain lines
  std::function<void(const std::string&)> log;  // lines of progress (may be empty)
  /// Ships, meshes, grids and gauges shared by the cases (and kept after the study for the
  /// caller); nullptr: the study's own, each file loaded once for this call.
  Resources* resources = nullptr;
};

struct RunSummary {
  std::size_t run = 0, skipped = 0, failed = 0;
};

/// Write DIR/plan.json (all cases of the manifest, so a shard's folder knows the whole study),
/// run `cases` (all or a shard) into DIR/<id>/ and return what happened. A failed case writes
/// DIR/<id>/failed.json and the rest go on.
RunSummary run_cases(const Manifest& m, const std::vector<Case>& all_cases,
                     const std::vector<Case>& cases, const std::string& dir, const RunOptions& o);

/// Read every case of DIR/plan.json from DIR and write cases.csv, study.json and stats/. A case
/// with neither case.json nor failed.json is an InputError naming it (an incomplete shard).
/// `ukc_min_pct` overrides the manifest's rule.
nlohmann::json finalize_study(const std::string& dir, std::optional<double> ukc_min_pct = {});

/// Combine shard folders into `out` (case folders copied, plans checked equal), then finalize.
nlohmann::json merge_studies(const std::vector<std::string>& dirs, const std::string& out,
                             std::optional<double> ukc_min_pct = {});

}  // namespace ftsim::study
