#pragma once
// Batch runs (`ftsim batch`; waterway-design sweeps: many transits over speeds, UKCs, ships), a
// thin form of the study machinery: each scenario file becomes a study manifest in memory (the
// scenario as its base, the speeds and UKCs as its sweep axes, combined as a product), expanded
// by study::expand and run by study::run_pool (thread pool sharing ships read-only, a fresh
// folder per case renamed into place when complete, a failed case reported in the batch table
// while the rest go on).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ftsim/study/runner.hpp"

namespace ftsim {

struct BatchCase {
  std::string id;  // folder name of the case's outputs: a plain name (record/safe_output.hpp)
  Scenario scenario;
  std::string load_error;  // the scenario (or its sweep) could not be set up: reported, not run
  std::string name = {};   // the case as named (scenario name + sweep), when id had to differ
};

struct BatchResult {
  std::string id;
  std::string name;  // BatchCase::name (or id)
  bool ok = false;
  std::string error;       // the message when !ok
  std::string end_reason;  // when ok
  double sailed_time = 0;
  nlohmann::json kpis;
  std::size_t events = 0;
};

/// Cases for every scenario x speed x ukc (an empty sweep list keeps the scenario's own value).
/// The case ids are the scenario names with the sweep values, made safe folder names
/// (output::safe_name: "../x", "/tmp/x", "" and the like never become paths) and distinct; the
/// name as given stays in BatchCase::name and batch.csv's column `name`.
/// A scenario that does not load, or a sweep that cannot apply to it (--ukc on a bathymetry),
/// becomes a case carrying its load_error; the other cases are unaffected.
std::vector<BatchCase> make_batch(const std::vector<std::string>& scenario_files,
                                  const std::vector<double>& speeds_ms,
                                  const std::vector<double>& ukc_pct);

/// Run every case on `jobs` threads; each case's outputs go to out_dir/<id>/ (nothing is written
/// when out_dir is empty; a failed case leaves no folder). Results in case order. Ships and
/// waterway data come from `resources` (repeated batches over the same ships, e.g. autotune,
/// load them once), or without it from the batch's own.
std::vector<BatchResult> run_batch(const std::vector<BatchCase>& cases, int jobs,
                                   const std::string& out_dir);
std::vector<BatchResult> run_batch(const std::vector<BatchCase>& cases, int jobs,
                                   const std::string& out_dir, Resources& resources);

/// The batch table as CSV (id, status, end reason, sailed time, events, KPIs..., error, and name
/// when some case id differs from its name).
std::string batch_csv(const std::vector<BatchResult>& results);

}  // namespace ftsim
