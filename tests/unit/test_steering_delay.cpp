// Steering dead time (RudderSpec::delay): the gear acts on the order given `delay` seconds ago,
// then moves at its rate limit. Closed-form check on the rudder angle time history.
#include <gtest/gtest.h>

#include <cmath>

#include "ftsim/core/units.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "ftsim/sim/simulation.hpp"
#include "ftsim/sim/steady_state.hpp"

namespace {

using namespace ftsim;

TEST(SteeringDelay, RudderWaitsThenSlews) {
  const auto ship = load_ship(std::string(FTSIM_SOURCE_DIR) + "/config/ships/qflex_lng_base");
  const double delay = ship->rudders.at(0).delay, rate = ship->rudders.at(0).max_rate;
  ASSERT_NEAR(delay, 0.8 * std::sqrt(75.0), 1e-3);  // 0.8 s at model scale, Froude-scaled
  UniformEnvironment env;
  env.rho = ship->particulars.rho;
  const SteadyApproach ap = steady_approach(*ship, env, units::kn(8));
  SimConfig cfg;
  cfg.dt = 0.1;
  cfg.output_every = 1;
  cfg.t_max = 20.0;
  cfg.record_forces = false;
  Commands c;
  c.rudder.assign(ship->rudders.size(), units::deg(10));
  FixedPilot pilot(c);
  const RunResult res = Simulation(*ship, env, cfg).run(ap.init, pilot);
  const auto t = res.trajectory.series("time");
  const auto d1 = res.trajectory.series("rudder1");
  const auto d2 = res.trajectory.series("rudder2");
  for (std::size_t i = 0; i < t.size(); ++i) {
    // Order at t = 0 reaches the gear at t = delay (the first tick at or after it).
    const double t_act = std::ceil(delay / cfg.dt - 1e-9) * cfg.dt;
    const double expected = std::min(10.0, std::max(0.0, units::to_deg(rate) * (t[i] - t_act)));
    EXPECT_NEAR(d1[i], expected, 1e-6) << "t = " << t[i];
    EXPECT_NEAR(d2[i], d1[i], 1e-12);
  }
  EXPECT_NEAR(d1.back(), 10.0, 1e-9);  // 20 s > delay + 10 deg / 2.6 deg/s
}

}  // namespace
