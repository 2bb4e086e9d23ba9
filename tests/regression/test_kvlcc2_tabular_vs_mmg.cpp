// The tabular KVLCC2 (fitted by `ftsim tabulate`) against its source, the MMG KVLCC2, on the
// same manoeuvres at 15.5 kn in deep water (issue: turning advance and tactical diameter within
// 3 %, 10/10 and 20/20 first and second overshoots within 1 deg), at full and at model scale.
#include <gtest/gtest.h>

#include <cmath>

#include "ftsim/core/units.hpp"
#include "ftsim/manoeuvres/kpi.hpp"
#include "ftsim/manoeuvres/pilots.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "ftsim/sim/simulation.hpp"
#include "ftsim/sim/steady_state.hpp"

using namespace ftsim;
using namespace ftsim::manoeuvres;

namespace {

struct Results {
  double advance = 0, tactical = 0;                       // in L
  double zz10_1 = 0, zz10_2 = 0, zz20_1 = 0, zz20_2 = 0;  // deg
  double rps = 0;
};

Results run_all(const std::string& name, double speed) {
  const auto ship = load_ship(std::string(FTSIM_SOURCE_DIR) + "/config/ships/" + name);
  UniformEnvironment env;
  env.rho = ship->particulars.rho;
  const SteadyApproach ap = steady_approach(*ship, env, speed);
  SimConfig cfg;
  cfg.dt = default_dt(ship->particulars);
  cfg.output_every = 1;
  cfg.t_max = 4000.0 * std::sqrt(ship->particulars.lpp / 320.0);
  cfg.record_forces = false;
  Simulation sim(*ship, env, cfg);
  Results out;
  out.rps = ap.rps;
  const double L = ship->particulars.lpp;
  {
    TurningCircleSpec s;
    s.rudder = units::deg(35);
    s.end_heading_change = units::deg(200);
    TurningCirclePilot p(s);
    const auto r = sim.run(ap.init, p);
    const auto& tr = r.trajectory;
    const auto k =
        turning_kpis(tr.series("time"), tr.series("x"), tr.series("y"), unwrap_angle([&] {
                       auto h = tr.series("heading");
                       for (auto& v : h) v = units::deg(v);
                       return h;
                     }()),
                     {}, {}, +1, 0.0);
    out.advance = k.advance.value_or(NAN) / L;
    out.tactical = k.tactical_diameter.value_or(NAN) / L;
  }
  for (double a : {10.0, 20.0}) {
    ZigzagSpec s;
    s.rudder = units::deg(a);
    s.heading_change = units::deg(a);
    s.executes = 3;
    ZigzagPilot p(s);
    const auto r = sim.run(ap.init, p);
    const auto& tr = r.trajectory;
    auto h = tr.series("heading");
    for (auto& v : h) v = units::deg(v);
    const auto k = zigzag_kpis(tr.series("time"), unwrap_angle(h), units::deg(a), +1, 0.0);
    (a == 10.0 ? out.zz10_1 : out.zz20_1) = units::to_deg(k.first_overshoot.value_or(NAN));
    (a == 10.0 ? out.zz10_2 : out.zz20_2) = units::to_deg(k.second_overshoot.value_or(NAN));
  }
  return out;
}

void compare(const Results& tab, const Results& mmg) {
  EXPECT_NEAR(tab.advance, mmg.advance, 0.03 * mmg.advance);
  EXPECT_NEAR(tab.tactical, mmg.tactical, 0.03 * mmg.tactical);
  EXPECT_NEAR(tab.zz10_1, mmg.zz10_1, 1.0);
  EXPECT_NEAR(tab.zz10_2, mmg.zz10_2, 1.0);
  EXPECT_NEAR(tab.zz20_1, mmg.zz20_1, 1.0);
  EXPECT_NEAR(tab.zz20_2, mmg.zz20_2, 1.0);
  EXPECT_NEAR(tab.rps, mmg.rps, 0.01 * mmg.rps);
  std::printf(
      "  advance %.4f / %.4f L, tactical %.4f / %.4f L, 10/10 %.2f %.2f / %.2f %.2f deg, "
      "20/20 %.2f %.2f / %.2f %.2f deg, rps %.4f / %.4f (tabular / MMG)\n",
      tab.advance, mmg.advance, tab.tactical, mmg.tactical, tab.zz10_1, tab.zz10_2, mmg.zz10_1,
      mmg.zz10_2, tab.zz20_1, tab.zz20_2, mmg.zz20_1, mmg.zz20_2, tab.rps, mmg.rps);
}

}  // namespace

TEST(Kvlcc2TabularVsMmg, FullScale) {
  compare(run_all("kvlcc2", units::kn(15.5)), run_all("kvlcc2_mmg", units::kn(15.5)));
}

TEST(Kvlcc2TabularVsMmg, ModelScaleAndFroudeScaling) {
  const double lambda = 45.714;
  const Results model = run_all("kvlcc2_l7", units::kn(15.5) / std::sqrt(lambda));
  compare(model, run_all("kvlcc2_mmg_l7", units::kn(15.5) / std::sqrt(lambda)));
  // Froude similarity of the tabular ship itself: full vs model scale, lengths in L, angles.
  const Results full = run_all("kvlcc2", units::kn(15.5));
  EXPECT_NEAR(model.advance, full.advance, 0.005 * full.advance);
  EXPECT_NEAR(model.tactical, full.tactical, 0.005 * full.tactical);
  EXPECT_NEAR(model.zz20_1, full.zz20_1, 0.1);
  EXPECT_NEAR(model.rps / std::sqrt(lambda), full.rps, 0.005 * full.rps);
}
