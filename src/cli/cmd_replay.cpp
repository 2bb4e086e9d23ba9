// ftsim replay --ship DIR --record CSV [--mapping FILE] [--time NAME[:UNIT] ...] --out DIR
// The recorded rudder and propeller drive the ship from the record's initial state; the
// simulated motion beside the measured one (trajectory.csv), the errors (summary.json), a plot
// (plot.png). docs/replay.md.
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "ftsim/analysis/replay.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/core/path_checks.hpp"
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/plot/run_plot.hpp"
#include "ftsim/record/output_folder.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "replay_common.hpp"

namespace {

using namespace ftsim::analysis;

struct ReplayArgs {
  std::string ship, record, environment, out, mapping;
  std::map<std::string, std::string> columns;
  bool positive_port = false, json = false, no_plot = false;
  std::optional<double> from, to, dt;
};

const ftsim::cli::Registrar reg("replay", [](CLI::App& app) {
  auto a = std::make_shared<ReplayArgs>();
  auto* s = app.add_subcommand(
      "replay", "Replay a free-running record's rudder and propeller through a ship model");
  s->add_option("--ship", a->ship, "ship folder")->required();
  s->add_option("--record", a->record, "record CSV (time series)")->required();
  s->add_option("--environment", a->environment,
                "XML file with an <environment> root (default: deep water, the ship's density)");
  s->add_option("--out", a->out, "output folder (trajectory.csv, summary.json, plot.png)")
      ->required();
  s->add_option("--mapping", a->mapping,
                "mapping file ('key = NAME[:UNIT]' lines); the options below override it");
  for (const auto& [key, opt, help] : ftsim::cli::kMappingOptions)
    s->add_option(opt, a->columns[key], help);
  s->add_flag("--rudder-positive-port", a->positive_port,
              "the record's rudder angle is positive to port (ftsim: positive = starboard helm)");
  s->add_option("--from", a->from, "start of the analysis window (record time, s)");
  s->add_option("--to", a->to, "end of the analysis window (record time, s)");
  s->add_option("--dt", a->dt, "integration tick (s; default: the record step in whole ticks)");
  s->add_flag("--json", a->json, "print summary.json to stdout");
  s->add_flag("--no-plot", a->no_plot, "do not draw plot.png");
  s->callback([a] {
    MappingEntries e;
    if (!a->mapping.empty()) e = read_mapping_file(a->mapping);
    for (const auto& [k, v] : a->columns)
      if (!v.empty()) {
        e.columns[k] = v;
        e.where.erase(k);
      }
    if (a->positive_port) e.rudder_positive_port = true;
    const RecordMapping m = make_mapping(e);
    if (!ftsim::paths::is_file(a->record))
      throw ftsim::InputError({a->record, 0, "--record"}, "record file not found");
    const MeasuredRecord rec = read_record(a->record, m);
    const auto ship = ftsim::load_ship(a->ship);
    const auto env = ftsim::cli::replay_environment(a->environment, *ship);
    ReplayOptions opt;
    opt.from = a->from;
    opt.to = a->to;
    opt.dt = a->dt;
    const ReplayResult r = replay(*ship, *env, rec, opt);
    const nlohmann::json j = ftsim::cli::replay_json(r, a->record, a->ship);
    ftsim::OutputFolder folder(a->out);
    ftsim::io::write_trajectory_csv(folder.file("trajectory.csv"), r.comparison);
    ftsim::io::write_file_atomic(folder.file("summary.json"), j.dump(2) + "\n");
    if (!a->no_plot && r.comparison.rows.size() >= 2) {
      ftsim::plot::PlotInfo info;
      info.title = "replay: " + std::filesystem::path(a->record).filename().string() + " - " +
                   std::filesystem::path(a->ship).filename().string();
      char sub[256];
      std::snprintf(sub, sizeof sub,
                    "RMSE u %.3f m/s  v %.3f m/s  r %.3f deg/s  heading %.2f deg  |  position "
                    "error max %.2f m, end %.2f m",
                    r.errors.rmse_u_m_s, r.errors.rmse_v_m_s, r.errors.rmse_r_deg_s,
                    r.errors.rmse_heading_deg, r.errors.max_position_error_m,
                    r.errors.end_position_error_m);
      info.subtitle = sub;
      ftsim::plot::plot_comparison(r.comparison, info, folder.file("plot.png"));
    }
    folder.commit();
    for (const auto& w : r.warnings) std::cerr << "ftsim: warning: " << w << "\n";
    if (a->json) std::cout << j.dump(2) << "\n";
    if (!r.failure.empty()) {
      std::cerr << "ftsim: the run went wrong: " << r.failure << "\n";
      ftsim::cli::exit_code() = 4;
    }
  });
});

}  // namespace
