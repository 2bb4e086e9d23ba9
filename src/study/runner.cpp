#include "ftsim/study/runner.hpp"

#include <atomic>
#include <filesystem>
#include <mutex>
#include <thread>

#include "ftsim/core/error.hpp"
#include "ftsim/record/folder_sinks.hpp"
#include "ftsim/record/output_folder.hpp"
#include "ftsim/record/safe_output.hpp"

namespace ftsim::study {

namespace fs = std::filesystem;

void parallel_for(std::size_t n, int jobs, const std::function<void(std::size_t)>& body) {
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) body(i);
  };
  const int k = std::max(1, std::min<int>(jobs, static_cast<int>(n)));
  if (k == 1) {
    worker();
    return;
  }
  std::vector<std::thread> pool;
  for (int t = 0; t < k; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
}

void run_pool(const std::vector<PoolCase>& cases, int jobs, const std::string& out_dir,
              Resources& resources, const PoolHooks& hooks) {
  // Each ship once, before the threads start (a ship that does not load fails every case that
  // needs it with its error); meshes, grids and gauges load once, on the first case that needs
  // them, and the other cases share them (scenario/resources.hpp).
  std::map<std::string, std::string> ship_errors;
  for (const auto& c : cases) {
    if (!c.load_error.empty() || !c.scenario) continue;
    const std::string& f = c.scenario->ship;
    if (ship_errors.count(f)) continue;
    try {
      resources.ship(f);
    } catch (const std::exception& e) {
      ship_errors[f] = e.what();
    }
  }
  std::mutex mu;
  parallel_for(cases.size(), jobs, [&](std::size_t i) {
    const PoolCase& c = cases[i];
    bool ok = false;
    std::string error;
    try {
      if (!c.load_error.empty()) throw InputError(c.load_error);
      if (!c.scenario) throw InputError("case '" + c.id + "' has no scenario");
      if (const auto e = ship_errors.find(c.scenario->ship); e != ship_errors.end())
        throw InputError(e->second);
      if (out_dir.empty()) {
        const RunOutput out =
            run_scenario(*c.scenario, resources, RunRecording{nullptr, hooks.keep_trajectory});
        if (hooks.on_run) hooks.on_run(i, out, "");
      } else {
        // Rows stream to trajectory.csv inside a fresh folder renamed into place when the case
        // is complete (record/output_folder.hpp).
        OutputFolder folder(output::inside(out_dir, c.id));  // a plain name, never a path
        RunOutput out;
        {
          FolderSinks files(folder, hooks.case_files);
          out = run_scenario(*c.scenario, resources, RunRecording{&files, hooks.keep_trajectory});
        }
        // The rows and events went to the case files already: write only the summary (the kept
        // rows, if any, are moved aside meanwhile).
        auto kept = std::move(out.result.trajectory);
        out.result.trajectory = {};
        write_run_files(out, folder.path(), /*events_streamed=*/true);
        out.result.trajectory = std::move(kept);
        if (hooks.on_run) hooks.on_run(i, out, folder.path());
        folder.commit();
      }
      ok = true;
    } catch (const std::exception& e) {
      error = e.what();
    }
    if (!ok && hooks.on_failure) {
      try {
        hooks.on_failure(i, error);
      } catch (...) {  // recording the failure failed too: nothing more to do for this case
      }
    }
    if (hooks.on_done) {
      std::lock_guard<std::mutex> lock(mu);
      hooks.on_done(i, ok);
    }
  });
}

}  // namespace ftsim::study
