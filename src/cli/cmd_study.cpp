// ftsim study MANIFEST --out DIR [--jobs N] [--resume] [--shard i/N] [--ukc-min PCT] [--report]
// ftsim study-merge DIR... --out DIR [--ukc-min PCT]
#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <thread>

#include "command.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/record/output_folder.hpp"
#include "ftsim/record/safe_output.hpp"
#include "ftsim/study/study.hpp"
#include "gis_export.hpp"
#include "html_report.hpp"

namespace {

struct StudyArgs {
  std::string manifest, out, shard;
  int jobs = 0;
  bool resume = false, quiet = false, report = false;
  double ukc_min = -1;
};

/// "i/N" (1-based i) -> (i-1, N); from SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT when no
/// --shard is given and they are set (task ids 0..N-1 or 1..N: SLURM_ARRAY_TASK_MIN tells).
std::pair<int, int> parse_shard(const std::string& text) {
  if (!text.empty()) {
    int i = 0, n = 0;
    char slash = 0;
    if (std::sscanf(text.c_str(), "%d%c%d", &i, &slash, &n) != 3 || slash != '/' || n < 1 ||
        i < 1 || i > n)
      throw ftsim::InputError("--shard '" + text + "': expected i/N with 1 <= i <= N");
    return {i - 1, n};
  }
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (id && count) {
    const char* mn = std::getenv("SLURM_ARRAY_TASK_MIN");
    const int i = std::atoi(id) - (mn ? std::atoi(mn) : 0), n = std::atoi(count);
    if (n < 1 || i < 0 || i >= n)
      throw ftsim::InputError("SLURM_ARRAY_TASK_ID " + std::string(id) + " is not in an array of " +
                              count);
    return {i, n};
  }
  return {0, 1};
}

/// DIR/report/: the HTML page and the GIS layers (none, with the reason on the page and on
/// stderr, when the waterway has no geographic CRS).
void write_report(const std::string& dir) {
  const ftsim::cli::OutputsModel m = ftsim::cli::load_outputs(dir);
  ftsim::OutputFolder folder(ftsim::output::inside(dir, "report"));
  std::vector<std::string> notes, files;
  if (const std::string p = ftsim::cli::gis_problem(m); !p.empty()) {
    notes.push_back("No GIS layers: " + p);
    std::cerr << "ftsim: warning: no GIS layers: " << p << "\n";
  } else {
    files = ftsim::cli::write_gis(m, folder.path(), {});
  }
  ftsim::output::write_file(folder.file("report.html"), ftsim::cli::html_report(m, notes));
  folder.commit();
  std::cout << "report in " << folder.target() << "/report.html";
  if (!files.empty()) std::cout << ", GIS layers:";
  for (const auto& f : files) std::cout << " " << f;
  std::cout << "\n";
}

const ftsim::cli::Registrar reg_study("study", [](CLI::App& app) {
  auto a = std::make_shared<StudyArgs>();
  auto* s = app.add_subcommand(
      "study", "Run a waterway study (base scenario x sweep axes) with statistics and windows");
  s->add_option("manifest", a->manifest, "study manifest XML (docs/studies.md)")->required();
  s->add_option("--out,-o", a->out, "output folder")->required();
  s->add_option("--jobs,-j", a->jobs, "threads (default: hardware concurrency)");
  s->add_flag("--resume", a->resume, "skip cases already complete in the output folder");
  s->add_option("--shard", a->shard,
                "run shard i of N (1-based; default from SLURM_ARRAY_TASK_ID/COUNT)");
  s->add_option("--ukc-min", a->ukc_min, "UKC rule for the windows (% of draft)")
      ->check(CLI::Range(0.0, 1000.0));
  s->add_flag("--quiet,-q", a->quiet, "no progress output");
  s->add_flag("--report", a->report,
              "also write DIR/report/: report.html (one self-contained page) and the GIS layers "
              "(GeoJSON, GeoPackage; docs/gis.md)");
  s->callback([a] {
    // The folder is checked and locked at once, and stays locked through the statistics.
    const ftsim::output::OutputDir od(a->out);
    const auto m = ftsim::study::load_manifest(a->manifest);
    const auto all = ftsim::study::expand(m);
    const auto [si, sn] = parse_shard(a->shard);
    const auto mine = ftsim::study::shard(all, si, sn);
    ftsim::study::RunOptions o;
    o.jobs = a->jobs > 0 ? a->jobs : static_cast<int>(std::thread::hardware_concurrency());
    o.resume = a->resume;
    o.progress = isatty(fileno(stderr)) != 0;
    if (!a->quiet)
      o.log = [progress = o.progress](const std::string& line) {
        std::cerr << line << (progress ? "" : "\n") << std::flush;
      };
    std::cerr << "study " << m.name << ": " << all.size() << " cases";
    if (sn > 1) std::cerr << ", shard " << si + 1 << "/" << sn << ": " << mine.size();
    std::cerr << "\n";
    const auto sum = ftsim::study::run_cases(m, all, mine, a->out, o);
    if (o.progress && !a->quiet) std::cerr << "\n";
    std::cout << sum.run << " run, " << sum.skipped << " skipped, " << sum.failed << " failed\n";
    const std::optional<double> rule =
        a->ukc_min >= 0 ? std::optional<double>(a->ukc_min) : std::nullopt;
    if (sn == 1) {
      const auto st = ftsim::study::finalize_study(a->out, rule);
      if (st["min_ukc_pct"].is_object()) {
        const auto& u = st["min_ukc_pct"];
        std::cout << "minimum gross UKC " << u["value"].get<double>() << " % of the draft in case "
                  << u["case"].get<std::string>() << " at "
                  << (u["time"].is_string() ? u["time"].get<std::string>() : "?") << " ("
                  << u["where"].get<std::string>() << ", x " << u["x_m"].get<double>() << " m, y "
                  << u["y_m"].get<double>() << " m, " << u["distance_m"].get<double>() / 1000.0
                  << " km along the route)\n";
      }
      if (st["ukc_rule_pct"].is_number()) {
        std::cout << "admissible departure windows for UKC >= " << st["ukc_rule_pct"] << " %:";
        if (st["windows"].empty()) std::cout << " none";
        for (const auto& w : st["windows"])
          std::cout << "\n  " << (w["from"].is_string() ? w["from"].get<std::string>() : "?")
                    << " .. " << (w["to"].is_string() ? w["to"].get<std::string>() : "?") << " ("
                    << w["cases"] << " departures)";
        std::cout << "\n";
      }
      std::cout << "outputs in " << a->out << " (cases.csv, study.json, stats/)\n";
      if (a->report) write_report(a->out);
    } else {
      std::cout << "shard done; combine the shard folders with ftsim study-merge\n";
    }
    if (sum.failed) ftsim::cli::exit_code() = 4;  // some runs failed (docs/bad_inputs.md)
  });
});

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out;
  double ukc_min = -1;
};

const ftsim::cli::Registrar reg_merge("study-merge", [](CLI::App& app) {
  auto a = std::make_shared<MergeArgs>();
  auto* s = app.add_subcommand("study-merge",
                               "Combine the shard folders of a study into one (as one run)");
  s->add_option("dirs", a->dirs, "shard output folders")->required();
  s->add_option("--out,-o", a->out, "merged output folder")->required();
  s->add_option("--ukc-min", a->ukc_min, "UKC rule for the windows (% of draft)")
      ->check(CLI::Range(0.0, 1000.0));
  s->callback([a] {
    const auto st = ftsim::study::merge_studies(
        a->dirs, a->out, a->ukc_min >= 0 ? std::optional<double>(a->ukc_min) : std::nullopt);
    std::cout << st["cases"] << " cases (" << st["failed"].size() << " failed) merged into "
              << a->out << "\n";
    if (!st["failed"].empty()) ftsim::cli::exit_code() = 4;
  });
});

}  // namespace
