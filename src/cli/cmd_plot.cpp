// ftsim plot CSV -o PNG: track + time histories of a trajectory CSV (title, KPIs and ship size
// from summary.json next to the CSV, if there is one).
#include <filesystem>

#include "command.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/core/path_checks.hpp"
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/plot/run_plot.hpp"
#include "ftsim/scenario/scenario.hpp"

namespace {
struct PlotArgs {
  std::string csv, png, summary, scenario;
  int width = 1800, height = 1050;
};

const ftsim::cli::Registrar reg("plot", [](CLI::App& app) {
  auto a = std::make_shared<PlotArgs>();
  auto* s = app.add_subcommand("plot", "Plot a trajectory CSV to a PNG");
  s->add_option("csv", a->csv, "trajectory CSV written by ftsim")->required();
  s->add_option("-o,--out", a->png, "PNG file to write")->required();
  s->add_option("--summary", a->summary, "summary.json (default: next to the CSV)");
  s->add_option("--scenario", a->scenario, "scenario file whose waterway (canal) to draw");
  s->add_option("--width", a->width, "image width (px)")->check(CLI::Range(600, 8000));
  s->add_option("--height", a->height, "image height (px)")->check(CLI::Range(400, 8000));
  s->callback([a] {
    namespace fs = std::filesystem;
    if (!ftsim::paths::is_file(a->csv))
      throw ftsim::InputError({a->csv, 0, ""}, "CSV file not found");
    const auto traj = ftsim::io::read_trajectory_csv(a->csv);
    const std::string summary = a->summary.empty()
                                    ? (fs::path(a->csv).parent_path() / "summary.json").string()
                                    : a->summary;
    auto info = ftsim::plot::info_from_summary(summary);
    if (info.title.empty()) info.title = fs::path(a->csv).filename().string();
    info.width = a->width;
    info.height = a->height;
    if (!a->scenario.empty()) {
      const ftsim::Scenario sc = ftsim::load_scenario(a->scenario);
      info.waterway = ftsim::waterway_outline(sc.environment);
    }
    ftsim::plot::plot_run(traj, info, a->png);
  });
});
}  // namespace
