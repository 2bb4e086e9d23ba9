#include "run_output.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/plot/run_plot.hpp"
#include "ftsim/scenario/run_to_folder.hpp"

namespace ftsim::cli {

void run_and_finish(const Scenario& s, const OutputOptions& opt,
                    const std::vector<std::pair<std::string, std::string>>& extra) {
  namespace fs = std::filesystem;
  std::string target;
  // The plot is drawn from the run's rows and summary in memory (the same values the folder's
  // trajectory.csv and summary.json hold: the CSV's numbers read back to the same doubles).
  TrajectorySink rows;
  const RunOutput run =
      run_to_folder(s, opt.out_dir, nullptr, opt.plot ? &rows : nullptr, extra,
                    [&](const OutputFolder& folder, const RunOutput& done) {
                      target = folder.target();
                      if (!opt.plot) return;
                      auto info = plot::info_from_summary(done.summary);
                      info.waterway = opt.waterway;
                      plot::plot_run(rows.trajectory(), info, folder.file("plot.png"));
                    });
  for (const auto& w : run.result.warnings) std::cerr << "ftsim: warning: " << w << "\n";
  if (!run.result.failure.empty()) {
    // The run went wrong: its outputs are written (status "failed" in summary.json) but it
    // reports no KPIs and the command exits 4.
    std::cerr << "ftsim: run failed: " << run.result.failure << "\n";
    exit_code() = 4;
    if (opt.json) std::cout << run.summary.dump(2) << "\n";
    return;
  }
  if (opt.json) {
    std::cout << run.summary.dump(2) << "\n";
    return;
  }
  std::cout << run.manoeuvre << ": " << run.result.end_reason << " after " << run.result.sailed_time
            << " s (approach " << run.summary["speed_kn"].get<double>() << " kn, "
            << run.summary["rpm"].get<double>() << " rpm)\n";
  for (const auto& [k, v] : run.kpis.items())
    if (v.is_number() || v.is_null() || v.is_string())
      std::cout << "  " << k << " = " << v.dump() << "\n";
  std::cout << "wrote " << (fs::path(target) / "trajectory.csv").string() << ", summary.json"
            << (opt.plot ? ", plot.png" : "") << "\n";
}

}  // namespace ftsim::cli
