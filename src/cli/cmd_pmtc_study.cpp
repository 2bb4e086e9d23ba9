// ftsim pmtc-study [SCENARIO...] --out DIR [--jobs N]
// The PMTC-vs-FuzzyTC comparison of thesis 7.7.3.2 (Tables 7.8, 7.9): runs the scenarios one
// after the other (CPU time per run is measured), prints the Table 7.9 layout, selects the PMTC
// setting with the smallest max cross-track error per environment, writes table_7_9.csv, each
// run's folder, and per environment <env>_xte_box.png and <env>_controls.png.
#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/record/safe_output.hpp"
#include "ftsim/study/pmtc_study.hpp"

namespace {
struct StudyArgs {
  std::vector<std::string> scenarios;
  std::string out;
  int jobs = 1;
};

const std::vector<std::string> kDefault = {
    "config/scenarios/panama_deep_pmtc1.xml",  "config/scenarios/panama_deep_pmtc2.xml",
    "config/scenarios/panama_deep_pmtc3.xml",  "config/scenarios/panama_deep_fuzzytc.xml",
    "config/scenarios/panama_canal_pmtc1.xml", "config/scenarios/panama_canal_pmtc2.xml",
    "config/scenarios/panama_canal_pmtc3.xml", "config/scenarios/panama_canal_fuzzytc.xml"};

const ftsim::cli::Registrar reg("pmtc-study", [](CLI::App& app) {
  auto a = std::make_shared<StudyArgs>();
  auto* s = app.add_subcommand(
      "pmtc-study",
      "PMTC (3 settings of Table 7.8) vs FuzzyTC: Table 7.9, box plot, rudder/propeller PNGs");
  s->add_option("scenarios", a->scenarios,
                "scenario files (default: the eight config/scenarios/panama_{deep,canal}_"
                "{pmtc1,pmtc2,pmtc3,fuzzytc}.xml)");
  s->add_option("--out,-o", a->out, "output folder")->required();
  s->add_option("--jobs,-j", a->jobs, "threads for the PMTC's candidate predictions (default 1)");
  s->callback([a] {
    namespace fs = std::filesystem;
    if (a->jobs < 1) throw ftsim::InputError("--jobs must be >= 1");
    const ftsim::output::OutputDir od(a->out);  // checked and locked before the runs
    const auto& files = a->scenarios.empty() ? kDefault : a->scenarios;
    std::vector<ftsim::study::StudyRun> runs;
    for (const auto& f : files) {
      const std::string stem = fs::path(f).stem().string();
      std::cerr << "running " << f << " ..." << std::flush;
      runs.push_back(ftsim::study::run_study_case(f, a->jobs, (fs::path(a->out) / stem).string()));
      const auto& r = runs.back();
      std::cerr << " " << r.end_reason << ", " << r.sailed_s << " s sailed in " << r.cpu_s
                << " s CPU (" << r.sailed_s / r.cpu_s << "x real time)\n";
    }
    std::cout << ftsim::study::table_7_9(runs);
    ftsim::io::write_file_atomic((fs::path(a->out) / "table_7_9.csv").string(),
                                 ftsim::study::table_7_9_csv(runs));
    for (const auto& env : ftsim::study::environments(runs)) {
      const auto box = (fs::path(a->out) / (env + "_xte_box.png")).string();
      const auto ctl = (fs::path(a->out) / (env + "_controls.png")).string();
      ftsim::study::plot_study(runs, env, box, ctl);
      std::cout << "wrote " << box << ", " << ctl << "\n";
    }
    int failed = 0;
    for (const auto& r : runs)
      if (!r.completed()) {
        std::cout << "NOT COMPLETED: " << r.name << " (" << r.end_reason << ", " << r.bank_contacts
                  << " bank contact(s))\n";
        ++failed;
      }
    if (failed) ftsim::cli::exit_code() = 4;  // a run went wrong (docs/bad_inputs.md)
  });
});
}  // namespace
