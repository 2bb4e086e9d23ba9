#pragma once
// Closed-loop helpers for the autopilot tests: the KVLCC2 L7 model (1/45.714, L = 7 m, branch
// mmg) from a steady approach in deep water, driven by an autopilot file.
#include <cmath>
#include <memory>
#include <string>

#include "ftsim/autopilot/metrics.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/environment/environment.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/pilotfile/pilot_registry.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "ftsim/sim/simulation.hpp"
#include "ftsim/sim/steady_state.hpp"

namespace ftsim::aptest {

inline std::string source(const std::string& rel) {
  return std::string(FTSIM_SOURCE_DIR) + "/" + rel;
}

inline const ShipModel& l7() {
  static const std::shared_ptr<const ShipModel> s = load_ship(source("config/ships/kvlcc2_mmg_l7"));
  return *s;
}

/// Model-scale speed of 15.5 kn full scale (the KVLCC2 design speed, Y&Y 2015).
inline double l7_speed() { return units::kn(15.5) / std::sqrt(l7().particulars.scale); }

struct ClosedLoop {
  RunResult run;
  double rps = 0;
};

/// Run the autopilot `file` (parsed) on `ship` from a steady approach at speed U on heading psi0.
inline ClosedLoop run_autopilot(const ShipModel& ship, const io::XmlSection& file, double U,
                                double psi0, double t_max, std::optional<double> rps = std::nullopt,
                                int control_every = 4, double x0 = 0.0, double y0 = 0.0) {
  UniformEnvironment env;
  const SteadyApproach s = steady_approach(ship, env, U, rps, psi0, x0, y0);
  PilotContext ctx;
  ctx.model = &ship;
  ctx.environment = &env;
  ctx.approach_speed = U;
  ctx.approach_rps = s.rps;
  ctx.initial_heading = psi0;
  auto pilot = make_pilot(file, ctx);
  SimConfig cfg;
  cfg.dt = default_dt(ship.particulars);
  cfg.control_every = control_every;
  cfg.output_every = 4;
  cfg.t_max = t_max;
  cfg.record_forces = false;
  return {Simulation(ship, env, cfg).run(s.init, *pilot), s.rps};
}

}  // namespace ftsim::aptest
