#include "ftsim/scenario/run_plan.hpp"

#include <cmath>
#include <filesystem>

#include "ftsim/core/error.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/environment/confined_environment.hpp"
#include "ftsim/environment/environment_checks.hpp"
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/manoeuvres/kpi_registry.hpp"
#include "ftsim/manoeuvres/manoeuvre_spec.hpp"
#include "ftsim/model/plausibility.hpp"

namespace ftsim {

namespace fs = std::filesystem;

namespace {

constexpr double kMaxAngleDeg = 1e6;      // larger "angles" are unit or typing errors
constexpr double kMaxCoordinate = 1.0e7;  // m: no waterway is 10,000 km from its origin

/// The approach itself: finite, an angle, inside any waterway, a rate the engine can give.
void check_approach(const Scenario& s, const ShipModel& m) {
  if (!std::isfinite(s.speed) || s.speed < 0)
    throw InputError("approach speed must be a finite number >= 0 (got " + std::to_string(s.speed) +
                     ")");
  if (s.rps && !std::isfinite(*s.rps)) throw InputError("propeller rate must be a finite number");
  if (!std::isfinite(s.heading) || !std::isfinite(s.x0) || !std::isfinite(s.y0))
    throw InputError("initial position and heading must be finite numbers");
  // Guards at the edge (docs/bad_inputs.md).
  if (std::abs(s.heading) > units::deg(kMaxAngleDeg))
    throw InputError("initial heading " + std::to_string(units::to_deg(s.heading)) +
                     " deg is not an angle (|heading| <= " + std::to_string(kMaxAngleDeg) +
                     " deg)");
  if (std::abs(s.x0) > kMaxCoordinate || std::abs(s.y0) > kMaxCoordinate)
    throw InputError("initial position (" + std::to_string(s.x0) + ", " + std::to_string(s.y0) +
                     ") m is beyond any waterway (|x|, |y| <= 1e7 m in the local frame)");
  if (s.rps) {
    for (const auto& p : m.propellers)
      if (p.is_main() && std::abs(*s.rps) > p.max_rps)
        throw InputError("propeller rate " + std::to_string(*s.rps * 60) +
                         " rpm is above the ship's max_rps of propeller " + std::to_string(p.id) +
                         " (" + std::to_string(p.max_rps * 60) + " rpm)");
  }
}

}  // namespace

SimConfig run_config(const Scenario& s, const ShipModel& m) {
  SimConfig cfg;
  // Default step: the largest step <= default_dt(ship) that divides 1 s, so the default output
  // (every 1 s) falls on whole ticks (0.0833 s for a 320 m ship instead of 0.0894 s).
  // The autopilot's RunFreq (thesis Table 7.8) sets the control period unless the scenario does
  // (both: they must agree); the default step then divides that period.
  std::optional<double> control_period = s.control_period;
  if (const auto rf = s.pilot ? s.pilot->run_frequency() : std::nullopt) {
    const double f = rf->hz;
    if (!(f > 0)) throw InputError(rf->where, "RunFreq must be > 0 Hz");
    if (control_period && std::abs(*control_period * f - 1.0) > 1e-9)
      throw InputError(rf->where, "RunFreq " + rf->written +
                                      " Hz disagrees with the scenario's control_period " +
                                      std::to_string(*control_period) + " s");
    control_period = 1.0 / f;
  }
  const double dt_ship = default_dt(m.particulars);
  const double unit = control_period.value_or(1.0);  // default step divides this period
  cfg.dt = s.dt.value_or(dt_ship < unit ? unit / std::ceil(unit / dt_ship - 1e-9) : unit);
  if (!(cfg.dt > 0) || !std::isfinite(cfg.dt)) throw InputError("dt must be a positive number");
  cfg.control_every =
      control_period ? ticks_for_period(*control_period, cfg.dt, "control period") : 1;
  cfg.output_every = s.output_period
                         ? ticks_for_period(*s.output_period, cfg.dt, "output period")
                         : std::max(1, static_cast<int>(std::lround(1.0 / cfg.dt)));  // ~1 s
  cfg.t_max = s.duration.value_or(3600.0);
  if (!(cfg.t_max > 0) || !std::isfinite(cfg.t_max)) throw InputError("duration must be positive");
  cfg.integrator = s.integrator;
  cfg.stop_on_bank_contact = s.stop_on_bank_contact;
  cfg.bank_sampling = s.bank_sampling;
  cfg.cancel = s.cancel;
  return cfg;
}

RunPlan prepare(const Scenario& s, Resources& resources) {
  RunPlan p;
  p.scenario = s;
  p.ship = resources.ship(s.ship);
  const ShipModel& m = *p.ship;
  check_approach(s, m);
  const double heading = units::wrap_2pi(s.heading);
  if (!s.pilot) throw InputError("the scenario '" + s.name + "' has no autopilot");
  const std::string type = s.pilot->type();
  if (!(s.speed > 0) && type != "ACCELERATION")
    throw InputError("approach speed 0: a " + type +
                     " needs headway (only ACCELERATION may start from rest)");
  EnvironmentSpec env_spec = s.environment;  // + the run's absolute start and level offset
  env_spec.start_time = s.start_time;
  env_spec.water_level_offset += s.water_level_offset;
  check_environment_for_ship(env_spec, m);
  p.environment = make_environment(env_spec, m.particulars, resources);
  const Environment& env = *p.environment;
  p.config = run_config(s, m);

  p.approach = steady_approach(m, env, s.speed, s.rps, heading, s.x0, s.y0);
  p.depth =
      env.sample(0.0, p.approach.init.state.eta, p.approach.init.state.nu, m.particulars).depth;
  // The ship's tables cover T/h in [0, max]: a start beyond is a clamped extrapolation.
  const double t_over_h = m.particulars.draft / p.depth;
  // (1e-3: the tables' T/h column names are rounded, e.g. "T/h=0.8333" for h/T = 1.2)
  if (std::isfinite(p.depth) && t_over_h > m.max_t_over_h() * (1 + 1e-3))
    throw InputError("water depth " + std::to_string(p.depth) + " m (T/h " +
                     std::to_string(t_over_h) + ", UKC " +
                     std::to_string(100.0 * (p.depth / m.particulars.draft - 1.0)) +
                     " %) is shallower than the ship's tables cover (T/h <= " +
                     std::to_string(m.max_t_over_h()) +
                     ", UKC >= " + std::to_string(100.0 * (1.0 / m.max_t_over_h() - 1.0)) + " %)");

  PilotContext& ctx = p.pilot_context;
  ctx.model = p.ship.get();
  ctx.environment = p.environment.get();
  ctx.jobs = s.pilot_jobs;
  ctx.base_dir =
      s.autopilot_file.empty() ? s.base_dir : fs::path(s.autopilot_file).parent_path().string();
  ctx.approach_speed = s.speed;
  ctx.approach_rps = p.approach.rps;
  ctx.initial_heading = heading;
  // The spec as it reads on this ship (a file's CPP telegraph positions, the rows against the
  // ship's propellers and rudders, with the file's lines), then the pilot's own checks.
  p.pilot = s.pilot;
  if (PilotSpecPtr on_ship = p.pilot->for_ship(m)) p.pilot = std::move(on_ship);
  p.pilot->make(ctx);
  p.manoeuvre = p.pilot->type();
  return p;
}

RunOutput execute(const RunPlan& p, const RunRecording& rec) {
  RunOutput o;
  o.ship = p.ship;
  o.approach = p.approach;
  o.config = p.config;
  o.depth = p.depth;
  o.manoeuvre = p.manoeuvre;
  const std::unique_ptr<Pilot> pilot = p.pilot->make(p.pilot_context);
  Simulation sim(*p.ship, *p.environment, p.config);
  // A run that went wrong reports no KPIs (its numbers would look like results).
  if (rec.keep_trajectory) {
    TrajectorySink all;
    TeeSink tee({&all, rec.sink});
    o.result = sim.run(p.approach.init, *pilot, tee);
    o.result.trajectory = all.take();
    o.kpis = o.result.failure.empty() ? manoeuvres::extract_kpis(o.result.trajectory, *p.pilot)
                                      : nlohmann::json::object();
  } else {
    auto kpi = manoeuvres::make_kpi_sink(p.pilot);
    TeeSink tee({kpi.get(), rec.sink});
    o.result = sim.run(p.approach.init, *pilot, tee);
    o.kpis = o.result.failure.empty() ? kpi->kpis() : nlohmann::json::object();
  }
  for (const auto& w : pilot->warnings()) o.result.warnings.push_back(w);
  for (const auto& w : implausible_values(*p.ship)) o.result.warnings.push_back(w);  // accepted
  if (const auto* ce = dynamic_cast<const ConfinedEnvironment*>(p.environment.get())) {
    o.environment_notes = ce->notes;  // e.g. the PROJ operation that placed a mesh
    for (const auto& w : ce->warnings) o.result.warnings.push_back(w);
  }
  o.summary = summarize(p, o);
  return o;
}

RunOutput run_scenario(const Scenario& s, Resources& resources, const RunRecording& rec) {
  return execute(prepare(s, resources), rec);
}

std::optional<std::pair<double, double>> run_time_window(const Scenario& s) {
  if (!s.start_time || !std::isfinite(*s.start_time)) return std::nullopt;
  constexpr double kMargin = 3600.0;  // s
  const double duration = s.duration.value_or(3600.0);
  if (!std::isfinite(duration)) return std::nullopt;
  return std::make_pair(*s.start_time - kMargin, *s.start_time + duration + kMargin);
}

std::optional<std::pair<double, double>> runs_time_window(
    const std::vector<const Scenario*>& scenarios) {
  std::optional<std::pair<double, double>> u;
  for (const Scenario* s : scenarios)
    if (const auto w = s ? run_time_window(*s) : std::nullopt)
      u = u ? std::make_pair(std::min(u->first, w->first), std::max(u->second, w->second)) : *w;
  return u;
}

RunOutput run_scenario(const Scenario& s, std::shared_ptr<const ShipModel> ship,
                       const RunRecording& rec) {
  Resources resources;  // this run's own: a mesh is read for its time window only
  if (const auto w = run_time_window(s)) resources.set_time_window(w->first, w->second);
  if (ship) resources.put_ship(s.ship, std::move(ship));
  return run_scenario(s, resources, rec);
}

}  // namespace ftsim
