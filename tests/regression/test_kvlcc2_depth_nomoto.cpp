// Thesis 6.7.1: the Nomoto K and T identified from 20/5 zigzags decrease as the water gets
// shallower. KVLCC2 (tabular, with depth columns from the Ankudinov-corrected MMG sources) at
// 10 kn in deep water and at h/T = 2.0, 1.5, 1.3, 1.2; K, T from identify_nomoto.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ftsim/analysis/nomoto.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/manoeuvres/pilots.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "ftsim/sim/simulation.hpp"
#include "ftsim/sim/steady_state.hpp"

using namespace ftsim;

namespace {
analysis::NomotoFit zigzag_20_5(const ShipModel& ship, double depth) {
  UniformEnvironment env;
  env.depth = depth;
  env.rho = ship.particulars.rho;
  const SteadyApproach ap = steady_approach(ship, env, units::kn(10));
  SimConfig cfg;
  cfg.dt = default_dt(ship.particulars);
  cfg.output_every = 1;
  cfg.t_max = 3000;
  cfg.record_forces = false;
  Simulation sim(ship, env, cfg);
  manoeuvres::ZigzagSpec z;
  z.rudder = units::deg(20);
  z.heading_change = units::deg(5);
  z.executes = 6;
  manoeuvres::ZigzagPilot p(z);
  const RunResult r = sim.run(ap.init, p);
  auto rr = r.trajectory.series("r"), d = r.trajectory.series("rudder1");
  for (auto& v : rr) v = units::deg(v);
  for (auto& v : d) v = units::deg(v);
  return analysis::identify_nomoto(r.trajectory.series("time"), rr, d);
}
}  // namespace

TEST(Kvlcc2Depth, NomotoKAndTDecreaseWithDecreasingDepth) {
  const auto ship = load_ship(std::string(FTSIM_SOURCE_DIR) + "/config/ships/kvlcc2");
  const double T = ship->particulars.draft;
  double k_prev = std::numeric_limits<double>::infinity(), t_prev = k_prev;
  for (double h_over_t : {100.0, 2.0, 1.5, 1.3, 1.2}) {
    const auto f = zigzag_20_5(*ship, h_over_t * T);
    std::printf("  h/T %5.2f: K %.5f 1/s, T %.2f s (rms %.2e)\n", h_over_t, f.K, f.T, f.rms_error);
    EXPECT_LT(f.K, k_prev) << "h/T " << h_over_t;
    EXPECT_LT(f.T, t_prev) << "h/T " << h_over_t;
    EXPECT_GT(f.K, 0.0);
    k_prev = f.K;
    t_prev = f.T;
  }
}

// Squat: sinkage of the KVLCC2 grows with speed and as the water gets shallower.
TEST(Kvlcc2Depth, SinkageGrowsWithSpeedAndShallowness) {
  const auto ship = load_ship(std::string(FTSIM_SOURCE_DIR) + "/config/ships/kvlcc2");
  auto sinkage = [&](double kn, double h_over_t) {
    UniformEnvironment env;
    env.depth = h_over_t * ship->particulars.draft;
    return steady_approach(*ship, env, units::kn(kn)).sinkage;
  };
  EXPECT_GT(sinkage(8, 1.3), 0.0);
  EXPECT_GT(sinkage(12, 1.3), sinkage(8, 1.3));
  EXPECT_GT(sinkage(8, 1.2), sinkage(8, 1.5));
  EXPECT_GT(sinkage(8, 1.5), sinkage(8, 3.0));
}
