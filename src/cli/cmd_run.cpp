// ftsim run SCENARIO --out DIR [--json] [--plot] [--duration S]
#include "command.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/scenario/scenario.hpp"
#include "run_output.hpp"

namespace {
struct RunArgs {
  std::string scenario;
  ftsim::cli::OutputOptions out;
  double duration = 0;
};

const ftsim::cli::Registrar reg("run", [](CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* s = app.add_subcommand("run", "Run a scenario file (docs/scenario.md)");
  s->add_option("scenario", args->scenario, "scenario XML file")->required();
  s->add_option("--out,-o", args->out.out_dir, "output folder (trajectory.csv, summary.json)")
      ->required();
  s->add_flag("--json", args->out.json, "print the summary as one JSON object on stdout");
  s->add_flag("--plot", args->out.plot, "also write plot.png");
  auto* dur = s->add_option("--duration", args->duration, "override the scenario's duration (s)");
  s->callback([args, dur] {
    ftsim::Scenario sc = ftsim::load_scenario(args->scenario);
    if (dur->count() > 0) {
      ftsim::cli::finite(args->duration, "--duration");
      if (!(args->duration > 0)) throw ftsim::InputError("--duration must be positive");
      sc.duration = args->duration;
    }
    if (args->out.plot) args->out.waterway = ftsim::waterway_outline(sc.environment);
    ftsim::cli::run_and_finish(sc, args->out);
  });
});
}  // namespace
