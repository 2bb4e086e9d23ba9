#pragma once
// The run machinery shared by studies and batches: a thread pool, ships and waterway data loaded
// once (scenario/resources.hpp) and shared read-only by every thread (model constant, state per
// run), and run_pool(), which runs cases into OUT/<id>/ through an OutputFolder (a fresh temporary
// folder renamed into place when the case is complete, so a killed or failed run leaves nothing
// half-written) and records a case that fails (its error) while the rest go on. `ftsim study`
// (study.hpp) adds plans, resume, shards and statistics on top; `ftsim batch` (batch.hpp) is a thin
// form of it.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ftsim/record/folder_sinks.hpp"
#include "ftsim/scenario/run_plan.hpp"

namespace ftsim::study {

/// body(i) for every i in [0, n) on min(jobs, n) threads, indices handed out in increasing
/// order. body must not throw (catch per case).
void parallel_for(std::size_t n, int jobs, const std::function<void(std::size_t)>& body);

/// One case of the pool.
struct PoolCase {
  std::string id;                      // folder name under the output folder
  const Scenario* scenario = nullptr;  // not owned
  std::string load_error;              // could not be set up: recorded as its error, not run
};

struct PoolHooks {
  /// Keep the rows in RunOutput::result.trajectory (a study's statistics need them); else they
  /// only stream to the case's trajectory.csv.
  bool keep_trajectory = false;
  /// The files each case folder gets from the run's stream (record/folder_sinks.hpp).
  std::vector<std::string> case_files = default_folder_sinks();
  /// A run finished (possibly with RunResult::failure set): called on the worker thread with the
  /// folder being written (add files such as case.json there) before it is committed. Throwing
  /// makes the case fail (its folder is discarded).
  std::function<void(std::size_t i, const RunOutput& out, const std::string& folder)> on_run;
  /// The case failed (set-up error, ship that does not load, exception in the run or in
  /// on_run): called on the worker thread.
  std::function<void(std::size_t i, const std::string& error)> on_failure;
  /// After on_run or on_failure (progress lines); called under a lock, in completion order.
  std::function<void(std::size_t i, bool ok)> on_done;
};

/// Run `cases` on `jobs` threads. Ships, meshes, grids and gauges come from `resources` (each
/// loaded once; a ship that does not load fails every case that needs it). With `out_dir` empty
/// nothing is written (on_run gets an empty folder name).
void run_pool(const std::vector<PoolCase>& cases, int jobs, const std::string& out_dir,
              Resources& resources, const PoolHooks& hooks);

}  // namespace ftsim::study
