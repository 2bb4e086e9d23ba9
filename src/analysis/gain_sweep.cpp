#include "ftsim/analysis/gain_sweep.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "ftsim/autopilot/controllers/tuning.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/core/path_checks.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/manoeuvres/manoeuvre_spec.hpp"
#include "ftsim/study/batch.hpp"

namespace ftsim::analysis {

SweepResult sweep_gains(const SweepRequest& q) {
  namespace fs = std::filesystem;
  if (q.speeds.size() < 2) throw InputError("tune --sweep needs at least two speeds");
  if (!(q.beta_c > 0) && !(q.beta_ratio > 0))
    throw InputError("tune --sweep needs --beta > 0 or --beta-ratio > 0");
  if (q.out_dir.empty()) throw InputError("tune --sweep needs --out DIR for the zigzag runs");
  if (!paths::exists(q.ship))
    throw InputError("--ship: ship folder '" + q.ship + "' does not exist");
  std::vector<BatchCase> cases;
  for (double u : q.speeds) {
    if (!(u > 0) || !std::isfinite(u)) throw InputError("--speeds-kn must be positive");
    auto z = std::make_shared<manoeuvres::ZigzagSpec>();
    z->rudder = units::deg(q.rudder_deg);
    z->heading_change = units::deg(q.heading_deg);
    z->side = +1;
    z->executes = 5;
    BatchCase c;
    char id[64];
    std::snprintf(id, sizeof id, "zigzag_%.4gkn", units::to_kn(u));
    c.id = id;
    c.scenario.name = c.id;
    c.scenario.ship = q.ship;
    c.scenario.speed = u;
    c.scenario.environment = q.environment;
    c.scenario.pilot = z;
    c.scenario.output_period = 1.0;
    cases.push_back(std::move(c));
  }
  const auto results = run_batch(cases, q.jobs, q.out_dir);
  SweepResult out;
  std::vector<double> n, kp, ki, kd;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (!results[i].ok)
      throw SimulationError("zigzag at " + std::to_string(units::to_kn(q.speeds[i])) +
                            " kn failed: " + results[i].error);
    const fs::path dir = fs::path(q.out_dir) / cases[i].id;
    SweepPoint p;
    p.id = cases[i].id;
    p.speed = q.speeds[i];
    std::ifstream sj(dir / "summary.json");
    p.n = nlohmann::json::parse(sj).at("rps").get<double>();
    p.fit = identify_steering(read_steering_record((dir / "trajectory.csv").string()),
                              SteeringModel::Nomoto1, q.method);
    p.beta_c = q.beta_ratio > 0 ? q.beta_ratio * p.fit.p.T : q.beta_c;
    const auto g = autopilot::imc_pid(p.fit.p.K, p.fit.p.T, p.beta_c);
    p.kp = g.kp;
    p.ki = g.ki;
    p.kd = g.kd;
    n.push_back(p.n);
    kp.push_back(p.kp);
    ki.push_back(p.ki);
    kd.push_back(p.kd);
    out.points.push_back(p);
  }
  out.fit = fit_adaptive_gains(n, kp, ki, kd);
  return out;
}

}  // namespace ftsim::analysis
