// ftsim batch SCENARIO... --out DIR [--speed-kn LIST] [--ukc LIST] [--jobs N]
#include <iostream>
#include <thread>

#include "command.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/record/safe_output.hpp"
#include "ftsim/study/batch.hpp"

namespace {
struct BatchArgs {
  std::vector<std::string> scenarios;
  std::string out;
  std::vector<double> speeds_kn, ukc;
  int jobs = 0;
};

const ftsim::cli::Registrar reg("batch", [](CLI::App& app) {
  auto a = std::make_shared<BatchArgs>();
  auto* s = app.add_subcommand(
      "batch", "Run many scenarios (x speeds x UKCs) on a thread pool; failures do not stop it");
  s->add_option("scenarios", a->scenarios, "scenario XML files")->required();
  s->add_option("--out,-o", a->out, "output folder: <id>/ per case and batch.csv")->required();
  s->add_option("--speed-kn", a->speeds_kn, "sweep of approach speeds (kn)")->delimiter(',');
  s->add_option("--ukc", a->ukc, "sweep of under-keel clearances (% of draft)")->delimiter(',');
  s->add_option("--jobs,-j", a->jobs, "threads (default: hardware concurrency)");
  s->callback([a] {
    std::vector<double> speeds;
    for (double k : a->speeds_kn) speeds.push_back(ftsim::units::kn(k));
    const auto cases = ftsim::make_batch(a->scenarios, speeds, a->ukc);
    const int jobs = a->jobs > 0 ? a->jobs : static_cast<int>(std::thread::hardware_concurrency());
    const ftsim::output::OutputDir od(a->out);  // checked, locked, marked before the runs
    const auto results = ftsim::run_batch(cases, jobs, od.path());
    ftsim::io::write_file_atomic(od.file("batch.csv"), ftsim::batch_csv(results));
    int failed = 0;
    for (const auto& r : results) {
      std::cout << (r.ok ? "ok     " : "FAILED ") << r.id << "  " << (r.ok ? r.end_reason : r.error)
                << "\n";
      failed += r.ok ? 0 : 1;
    }
    std::cout << results.size() - failed << " ok, " << failed << " failed; table in " << a->out
              << "/batch.csv\n";
    if (failed) ftsim::cli::exit_code() = 4;  // some runs failed (docs/bad_inputs.md)
  });
});
}  // namespace
