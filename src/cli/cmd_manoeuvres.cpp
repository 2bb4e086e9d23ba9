// The standard-manoeuvre commands: ftsim zigzag | turn | step | accel | stop. Each fills a
// ManoeuvreRequest (scenario/manoeuvre_scenario.hpp: the same one the Python package fills), whose
// scenario is run exactly like `ftsim run` would; the generated autopilot file is kept as
// DIR/autopilot.xml for reproducibility.
#include <filesystem>

#include "command.hpp"
#include "ftsim/scenario/manoeuvre_scenario.hpp"
#include "ftsim/sim/integrator.hpp"
#include "run_output.hpp"

namespace {

struct Common {
  ftsim::ManoeuvreRequest req;
  double rps = 0, rpm = 0, depth = 0, ukc = 0, dt = 0, output = 0, duration = 0, rudder = 0,
         heading = 0;
  ftsim::cli::OutputOptions out;
  CLI::Option *o_rps = nullptr, *o_rpm = nullptr, *o_depth = nullptr, *o_ukc = nullptr,
              *o_dt = nullptr, *o_output = nullptr, *o_duration = nullptr, *o_rudder = nullptr;
};

void add_common(CLI::App* s, Common& c, const char* rps_help) {
  s->add_option("--ship", c.req.ship, "ship folder (with ship.xml), e.g. config/ships/kvlcc2")
      ->required();
  s->add_option("--speed-kn", c.req.speed_kn, "approach speed through the water (kn)")->required();
  c.o_rps = s->add_option("--rps", c.rps, rps_help);
  c.o_rpm = s->add_option("--rpm", c.rpm, "the same in rpm")->excludes(c.o_rps);
  c.o_depth = s->add_option("--depth", c.depth, "water depth (m); default deep water");
  c.o_ukc =
      s->add_option("--ukc", c.ukc, "under-keel clearance in % of the draft: h = T (1 + UKC/100)")
          ->excludes(c.o_depth);
  s->add_option("--initial-heading", c.req.initial_heading_deg, "initial heading (deg from north)");
  s->add_option("--integrator", c.req.integrator, "rk4 | cvode")
      ->check(CLI::IsMember(ftsim::integrator_names()));
  c.o_dt = s->add_option(
      "--dt", c.dt,
      "integration step (s); default: the largest step <= 0.005 sqrt(Lpp) dividing 1 s");
  c.o_output = s->add_option("--output-period", c.output, "output period (s, multiple of dt)");
  c.o_duration = s->add_option("--duration", c.duration, "time limit of the run (s)");
  s->add_option("--out,-o", c.out.out_dir, "output folder (trajectory.csv, summary.json)")
      ->required();
  s->add_flag("--json", c.out.json, "print the summary as one JSON object on stdout");
  s->add_flag("--plot", c.out.plot, "also write plot.png");
}

std::optional<double> given(const CLI::Option* o, double v) {
  return o && o->count() ? std::optional<double>(v) : std::nullopt;
}

/// Complete the request from the parsed options, build its scenario and run it.
void run(Common& c, const char* kind) {
  ftsim::ManoeuvreRequest& r = c.req;
  r.kind = kind;
  r.rps = given(c.o_rps, c.rps);
  r.rpm = given(c.o_rpm, c.rpm);
  r.depth = given(c.o_depth, c.depth);
  r.ukc = given(c.o_ukc, c.ukc);
  r.dt = given(c.o_dt, c.dt);
  r.output_period = given(c.o_output, c.output);
  r.duration = given(c.o_duration, c.duration);
  r.rudder = given(c.o_rudder, c.rudder);
  if (r.kind == "zigzag") r.heading = c.heading;
  const std::string file = "autopilot.xml";
  const ftsim::Scenario s =
      ftsim::manoeuvre_scenario(r, (std::filesystem::path(c.out.out_dir) / file).string());
  ftsim::cli::run_and_finish(s, c.out, {{file, ftsim::autopilot_xml(s)}});
}

const char* kApproachRps = "approach propeller rate (1/s); default: self-propulsion at the speed";

const ftsim::cli::Registrar zigzag_reg("zigzag", [](CLI::App& app) {
  auto c = std::make_shared<Common>();
  auto* s = app.add_subcommand("zigzag", "Zigzag a/b manoeuvre (ITTC/IMO) from a steady approach");
  add_common(s, *c, kApproachRps);
  c->o_rudder = s->add_option("--rudder", c->rudder, "rudder angle a (deg)")->required();
  s->add_option("--heading", c->heading, "heading change b that triggers a reversal (deg)")
      ->required();
  s->add_option("--first", c->req.side, "first rudder side: starboard | port");
  s->add_option("--executes", c->req.executes, "rudder reversals before the run ends (default 5)");
  s->callback([c] { run(*c, "zigzag"); });
});

const ftsim::cli::Registrar turn_reg("turn", [](CLI::App& app) {
  auto c = std::make_shared<Common>();
  auto* s = app.add_subcommand("turn", "Turning circle from a steady approach");
  add_common(s, *c, kApproachRps);
  c->o_rudder = s->add_option("--rudder", c->rudder, "rudder angle (deg, default 35)");
  s->add_option("--side,--first", c->req.side, "starboard | port");
  s->add_option("--end-heading", c->req.end_heading,
                "heading change at which the run ends (deg, default 540)");
  s->callback([c] { run(*c, "turn"); });
});

const ftsim::cli::Registrar step_reg("step", [](CLI::App& app) {
  auto c = std::make_shared<Common>();
  auto* s = app.add_subcommand("step",
                               "Rudder step (thesis 5.2.2.1): rudder to a fixed angle and hold "
                               "(default duration 600 s)");
  add_common(s, *c, kApproachRps);
  c->o_rudder = s->add_option("--rudder", c->rudder, "rudder angle (deg, default 10)");
  s->add_option("--side,--first", c->req.side, "starboard | port");
  s->callback([c] { run(*c, "step"); });
});

const ftsim::cli::Registrar accel_reg("accel", [](CLI::App& app) {
  auto c = std::make_shared<Common>();
  auto* s = app.add_subcommand("accel",
                               "Acceleration: from the approach, propellers to --rps/--rpm "
                               "until the speed is steady");
  add_common(s, *c, "propeller rate ordered at the start (1/s) (required, or --rpm)");
  s->callback([c] { run(*c, "accel"); });
});

const ftsim::cli::Registrar stop_reg("stop", [](CLI::App& app) {
  auto c = std::make_shared<Common>();
  auto* s = app.add_subcommand("stop",
                               "Stopping: propellers to --rps (default 0; < 0 astern) until "
                               "the speed through the water is below --end-speed");
  add_common(s, *c, "propeller rate ordered at the start (1/s; default 0, negative = astern)");
  s->add_option("--end-speed", c->req.end_speed, "speed (m/s) at which the ship counts as stopped");
  s->callback([c] { run(*c, "stop"); });
});

}  // namespace
