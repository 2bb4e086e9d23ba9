// ftsim run SCENARIO|LIST --out DIR [--json] [--plot] [--duration S]
//   [--speed-kn KN [--depth M | --ukc PCT]]   (a thesis Table 10.1 input list)
#include "command.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/core/path_checks.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/scenario/scenario.hpp"
#include "run_output.hpp"

namespace {
struct RunArgs {
  std::string scenario;
  ftsim::cli::OutputOptions out;
  double duration = 0, speed_kn = 0, depth = 0, ukc = 0;
};

const char* kListHelp =
    "A Table 10.1 input list (thesis 10.2.1; any file not starting with '<') is run as a "
    "scenario: EQP the ship, the untagged line the autopilot file, ALG the track; the approach "
    "speed is --speed-kn (required), the water deep unless --depth or --ukc, and everything "
    "else as a scenario file without those fields (x0 = y0 = 0, heading 0, the self-propulsion "
    "rate, default step and periods, rk4, 3600 s unless the autopilot or --duration ends it)";

const ftsim::cli::Registrar reg("run", [](CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* s = app.add_subcommand("run",
                               "Run a scenario file (docs/scenario.md) or a thesis Table "
                               "10.1 input list");
  s->footer(kListHelp);
  s->add_option("scenario", args->scenario, "scenario XML file, or a Table 10.1 input list")
      ->required();
  s->add_option("--out,-o", args->out.out_dir, "output folder (trajectory.csv, summary.json)")
      ->required();
  s->add_flag("--json", args->out.json, "print the summary as one JSON object on stdout");
  s->add_flag("--plot", args->out.plot, "also write plot.png");
  auto* dur = s->add_option("--duration", args->duration, "override the scenario's duration (s)");
  auto* spd = s->add_option("--speed-kn", args->speed_kn,
                            "input list only: approach speed through the water (kn), required");
  auto* dep = s->add_option("--depth", args->depth,
                            "input list only: water depth (m); deep "
                            "water without it or --ukc");
  auto* ukc = s->add_option("--ukc", args->ukc,
                            "input list only: under-keel clearance in % of the draft: "
                            "h = T (1 + UKC/100)")
                  ->excludes(dep);
  s->callback([args, dur, spd, dep, ukc] {
    auto given = [](CLI::Option* o, double v) {
      return o->count() > 0 ? std::optional<double>(v) : std::nullopt;
    };
    ftsim::Scenario sc;
    if (!ftsim::paths::is_file(args->scenario))
      throw ftsim::InputError(
          {args->scenario, 0, ""},
          "scenario file not found");  // the library's words (ftsim.run in Python says the same)
    if (ftsim::is_input_list(args->scenario)) {
      if (spd->count() == 0)
        throw ftsim::InputError({args->scenario, 0, ""},
                                "a Table 10.1 input list gives no approach speed: give "
                                "--speed-kn");
      ftsim::InputListRun run;
      run.speed = ftsim::require_finite(args->speed_kn, "--speed-kn") * ftsim::units::knot;
      run.environment = ftsim::uniform_environment(given(dep, args->depth), given(ukc, args->ukc),
                                                   dep->count() ? "--depth" : "--ukc");
      if (dep->count() == 0 && ukc->count() == 0) run.environment.where = {};
      sc = ftsim::scenario_from_input_list(args->scenario, run);
    } else {
      for (CLI::Option* o : {spd, dep, ukc})
        if (o->count() > 0)
          throw ftsim::InputError(o->get_name() +
                                  " applies to a Table 10.1 input list; the scenario file "
                                  "gives the speed and the <environment>");
      sc = ftsim::load_scenario(args->scenario);
    }
    if (dur->count() > 0) {
      ftsim::require_finite(args->duration, "--duration");
      if (!(args->duration > 0)) throw ftsim::InputError("--duration must be positive");
      sc.duration = args->duration;
    }
    if (args->out.plot) args->out.waterway = ftsim::waterway_outline(sc.environment);
    ftsim::cli::run_and_finish(sc, args->out);
  });
});
}  // namespace
