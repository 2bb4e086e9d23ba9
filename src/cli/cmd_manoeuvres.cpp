// The standard-manoeuvre commands: ftsim zigzag | turn | step | accel | stop. Each builds the
// manoeuvre's typed spec and a scenario in memory, then runs it exactly like `ftsim run` would;
// the spec is also written to DIR/autopilot.xml in the thesis dialect (for reproducibility).
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "command.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/manoeuvres/manoeuvre_spec.hpp"
#include "ftsim/scenario/scenario.hpp"
#include "run_output.hpp"

namespace {

using ftsim::InputError;
using ftsim::cli::finite;

struct Common {
  std::string ship;
  double speed_kn = 0, rps = 0, rpm = 0, depth = 0, ukc = 0, heading0 = 0, dt = 0, output = 0,
         duration = 0;
  std::string integrator = "rk4";
  ftsim::cli::OutputOptions out;
  CLI::Option *o_rps = nullptr, *o_rpm = nullptr, *o_depth = nullptr, *o_ukc = nullptr,
              *o_dt = nullptr, *o_output = nullptr, *o_duration = nullptr;
};

void add_common(CLI::App* s, Common& c, const char* rps_help) {
  s->add_option("--ship", c.ship, "ship folder (with ship.xml), e.g. config/ships/kvlcc2")
      ->required();
  s->add_option("--speed-kn", c.speed_kn, "approach speed through the water (kn)")->required();
  c.o_rps = s->add_option("--rps", c.rps, rps_help);
  c.o_rpm = s->add_option("--rpm", c.rpm, "the same in rpm")->excludes(c.o_rps);
  c.o_depth = s->add_option("--depth", c.depth, "water depth (m); default deep water");
  c.o_ukc =
      s->add_option("--ukc", c.ukc, "under-keel clearance in % of the draft: h = T (1 + UKC/100)")
          ->excludes(c.o_depth);
  s->add_option("--initial-heading", c.heading0, "initial heading (deg from north)");
  s->add_option("--integrator", c.integrator, "rk4 | cvode")
      ->check(CLI::IsMember({"rk4", "cvode"}));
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

/// Optional rate from --rps / --rpm (in 1/s).
std::optional<double> rate(const Common& c) {
  if (c.o_rps->count()) return finite(c.rps, "--rps");
  if (c.o_rpm->count()) return finite(c.rpm, "--rpm") / 60.0;
  return std::nullopt;
}

ftsim::Scenario scenario(const Common& c, ftsim::PilotSpecPtr pilot, bool rps_is_approach,
                         std::optional<double> default_duration = std::nullopt) {
  namespace fs = std::filesystem;
  ftsim::Scenario s;
  if (!fs::exists(c.ship)) throw InputError("--ship: ship folder '" + c.ship + "' does not exist");
  s.ship = c.ship;
  s.name = "command line";
  s.speed = finite(c.speed_kn, "--speed-kn") * ftsim::units::knot;
  if (s.speed < 0) throw InputError("--speed-kn must be >= 0");
  if (rps_is_approach) s.rps = rate(c);
  const std::optional<double> depth =
      c.o_depth->count() ? std::optional<double>(finite(c.depth, "--depth")) : std::nullopt;
  const std::optional<double> ukc =
      c.o_ukc->count() ? std::optional<double>(finite(c.ukc, "--ukc")) : std::nullopt;
  if (depth && !(*depth > 0)) throw InputError("--depth must be positive");
  s.environment = ftsim::uniform_environment(depth, ukc, c.o_depth->count() ? "--depth" : "--ukc");
  s.heading = ftsim::units::deg(finite(c.heading0, "--initial-heading"));
  s.integrator = c.integrator;
  if (c.o_dt->count()) {
    if (!(finite(c.dt, "--dt") > 0)) throw InputError("--dt must be positive");
    s.dt = c.dt;
  }
  if (c.o_output->count()) s.output_period = finite(c.output, "--output-period");
  if (c.o_duration->count()) {
    if (!(finite(c.duration, "--duration") > 0)) throw InputError("--duration must be positive");
    s.duration = c.duration;
  } else {
    s.duration = default_duration;
  }
  s.pilot = std::move(pilot);
  s.autopilot_file = (fs::path(c.out.out_dir) / "autopilot.xml").string();
  return s;
}

void run(const Common& c, const ftsim::Scenario& s) {
  // Keep the spec next to the results (same dialect as config/autopilots).
  const std::string name = std::filesystem::path(s.autopilot_file).filename().string();
  ftsim::cli::run_and_finish(s, c.out, {{name, s.pilot->to_xml()}});
}

int side(const std::string& s) {
  return ftsim::manoeuvres::parse_side(s, {"<command line>", 0, "--first/--side"});
}
double deg(double v, const char* option) { return ftsim::units::deg(finite(v, option)); }

const char* kApproachRps = "approach propeller rate (1/s); default: self-propulsion at the speed";

const ftsim::cli::Registrar zigzag_reg("zigzag", [](CLI::App& app) {
  auto c = std::make_shared<Common>();
  auto a = std::make_shared<std::tuple<double, double, std::string, int>>(0, 0, "starboard", 5);
  auto* s = app.add_subcommand("zigzag", "Zigzag a/b manoeuvre (ITTC/IMO) from a steady approach");
  add_common(s, *c, kApproachRps);
  s->add_option("--rudder", std::get<0>(*a), "rudder angle a (deg)")->required();
  s->add_option("--heading", std::get<1>(*a), "heading change b that triggers a reversal (deg)")
      ->required();
  s->add_option("--first", std::get<2>(*a), "first rudder side: starboard | port");
  s->add_option("--executes", std::get<3>(*a), "rudder reversals before the run ends (default 5)");
  s->callback([c, a] {
    auto z = std::make_shared<ftsim::manoeuvres::ZigzagSpec>();
    z->rudder = deg(std::get<0>(*a), "--rudder");
    z->side = side(std::get<2>(*a));
    z->heading_change = deg(std::get<1>(*a), "--heading");
    z->executes = std::get<3>(*a);
    run(*c, scenario(*c, z, true));
  });
});

const ftsim::cli::Registrar turn_reg("turn", [](CLI::App& app) {
  auto c = std::make_shared<Common>();
  auto a = std::make_shared<std::tuple<double, std::string, double>>(35, "starboard", 540);
  auto* s = app.add_subcommand("turn", "Turning circle from a steady approach");
  add_common(s, *c, kApproachRps);
  s->add_option("--rudder", std::get<0>(*a), "rudder angle (deg, default 35)");
  s->add_option("--side,--first", std::get<1>(*a), "starboard | port");
  s->add_option("--end-heading", std::get<2>(*a),
                "heading change at which the run ends (deg, default 540)");
  s->callback([c, a] {
    auto t = std::make_shared<ftsim::manoeuvres::TurningCircleSpec>();
    t->rudder = deg(std::get<0>(*a), "--rudder");
    t->side = side(std::get<1>(*a));
    t->end_heading_change = deg(std::get<2>(*a), "--end-heading");
    run(*c, scenario(*c, t, true));
  });
});

const ftsim::cli::Registrar step_reg("step", [](CLI::App& app) {
  auto c = std::make_shared<Common>();
  auto a = std::make_shared<std::pair<double, std::string>>(10, "starboard");
  auto* s = app.add_subcommand("step",
                               "Rudder step (thesis 5.2.2.1): rudder to a fixed angle and hold "
                               "(default duration 600 s)");
  add_common(s, *c, kApproachRps);
  s->add_option("--rudder", a->first, "rudder angle (deg, default 10)");
  s->add_option("--side,--first", a->second, "starboard | port");
  s->callback([c, a] {
    auto p = std::make_shared<ftsim::manoeuvres::RudderStepSpec>();
    p->rudder = deg(a->first, "--rudder");
    p->side = side(a->second);
    run(*c, scenario(*c, p, true, 600.0));
  });
});

const ftsim::cli::Registrar accel_reg("accel", [](CLI::App& app) {
  auto c = std::make_shared<Common>();
  auto* s = app.add_subcommand("accel",
                               "Acceleration: from the approach, propellers to --rps/--rpm "
                               "until the speed is steady");
  add_common(s, *c, "propeller rate ordered at the start (1/s) (required, or --rpm)");
  s->callback([c] {
    const auto n = rate(*c);
    if (!n) throw InputError("accel needs the ordered propeller rate: --rps or --rpm");
    auto p = std::make_shared<ftsim::manoeuvres::SpeedChangeSpec>();
    p->target_rps = *n;
    run(*c, scenario(*c, p, false));
  });
});

const ftsim::cli::Registrar stop_reg("stop", [](CLI::App& app) {
  auto c = std::make_shared<Common>();
  auto end_speed = std::make_shared<double>(0.1);
  auto* s = app.add_subcommand("stop",
                               "Stopping: propellers to --rps (default 0; < 0 astern) until "
                               "the speed through the water is below --end-speed");
  add_common(s, *c, "propeller rate ordered at the start (1/s; default 0, negative = astern)");
  s->add_option("--end-speed", *end_speed, "speed (m/s) at which the ship counts as stopped");
  s->callback([c, end_speed] {
    auto p = std::make_shared<ftsim::manoeuvres::SpeedChangeSpec>();
    p->stop = true;
    p->target_rps = rate(*c).value_or(0.0);
    p->end_speed = finite(*end_speed, "--end-speed");
    run(*c, scenario(*c, p, false));
  });
});

}  // namespace
