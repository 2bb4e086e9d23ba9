// ftsim metrics: controller performance metrics (thesis 5.10.2) of a recorded trajectory.
// ftsim check-autopilot: read an autopilot file (and its track) against a ship, report the
// settings or the first InputError.
#include <iostream>

#include "command.hpp"
#include "ftsim/autopilot/io/autopilot_config.hpp"
#include "ftsim/autopilot/io/track.hpp"
#include "ftsim/autopilot/metrics.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/pilotfile/pilot_registry.hpp"
#include "ftsim/shipfile/ship_loader.hpp"

namespace {

struct MetricsArgs {
  std::string csv, rudder = "rudder1";
  double t0 = -1e300, t1 = 1e300;
};

const ftsim::cli::Registrar kMetrics("metrics", [](CLI::App& app) {
  auto a = std::make_shared<MetricsArgs>();
  auto* s = app.add_subcommand("metrics", "mTEI, MTE, mRI, mRTV, mHEI of a trajectory CSV (JSON)");
  s->add_option("trajectory", a->csv, "trajectory CSV written by ftsim")->required();
  s->add_option("--rudder", a->rudder, "rudder column (default rudder1)");
  s->add_option("--from", a->t0, "start of the window (s)");
  s->add_option("--to", a->t1, "end of the window (s)");
  s->callback([a] {
    const auto tr = ftsim::io::read_trajectory_csv(a->csv);
    std::cout << ftsim::autopilot::metrics_json(
                     ftsim::autopilot::performance_metrics(tr, a->rudder, a->t0, a->t1))
              << "\n";
  });
});

struct CheckArgs {
  std::string autopilot, ship;
};

const ftsim::cli::Registrar kCheck("check-autopilot", [](CLI::App& app) {
  auto a = std::make_shared<CheckArgs>();
  auto* s = app.add_subcommand("check-autopilot",
                               "Validate an autopilot file (and its track) against a ship");
  s->add_option("autopilot", a->autopilot, "autopilot XML")->required();
  s->add_option("--ship", a->ship, "ship folder")->required();
  s->callback([a] {
    using namespace ftsim;
    const auto file = io::load_xml(a->autopilot);
    io::expect_root(file, {"autopilot"});
    const auto ship = load_ship(a->ship);
    const auto cfg = autopilot::read_autopilot_config(file);
    PilotContext ctx;
    ctx.model = ship.get();
    ctx.approach_rps = 1.0;
    make_pilot(file, ctx);     // builds controller, filter, speed controller, track
    io::check_consumed(file);  // a field no reader knows is a misspelling, not an option
    std::cout << a->autopilot << ": type_auto " << cfg.type_auto << ", ControllerType "
              << static_cast<int>(cfg.controller) << ", Strategy "
              << static_cast<int>(cfg.strategy);
    if (cfg.heading) std::cout << ", Heading " << units::to_deg(*cfg.heading) << " deg";
    if (!cfg.track_file.empty()) {
      const auto t = autopilot::read_track(cfg.track_file);
      std::cout << ", track " << cfg.track_file << " (" << t.points.size() << " waypoints, "
                << t.length() << " m)";
    }
    std::cout << ", SpeedControl " << (cfg.speed.enabled ? 1 : 0) << ": OK\n";
  });
});

}  // namespace
