// ftsim autotune's engine on a short tuning set: the first 400 s of the tank folding line
// (LNG carrier, full-scale equivalent) from the IMC gains of the design chain. The optimiser
// must improve the weighted index by at least 10 % and report the start and best runs.
#include <gtest/gtest.h>

#include "ftsim/analysis/autotune.hpp"
#include "ftsim/autopilot/controllers/tuning.hpp"
#include "ftsim/scenario/scenario.hpp"

using namespace ftsim;
using namespace ftsim::analysis;

TEST(Autotune, ImprovesTheWeightedIndexOverTheImcStartByTenPercent) {
  Scenario s = load_scenario("config/scenarios/tank_folding_line.xml");
  s.duration = 400.0;
  // IMC of the chain (docs/design_workflow.md): K, T identified from the 8 kn zigzag, beta_c
  // 1.5 s on model scale (12.99 s full scale), adaptive coefficients at n = 0.9584 rps.
  const auto g = autopilot::adaptive_coefficients(
      autopilot::imc_pid(0.009489, 29.93, autopilot::beta_c_full_scale(1.5, 75)), 0.9584);
  AutotuneRequest q;
  q.scenarios = {s};
  q.fields = {{"COURSECONTROL_P", g.kp, g.kp / 5, g.kp * 5},
              {"COURSECONTROL_I", g.ki, g.ki / 5, g.ki * 5},
              {"COURSECONTROL_D", g.kd, g.kd / 5, g.kd * 5},
              {"cLookAhead", 1.0, 0.5, 2.0}};
  q.fixed = {{"ControllerType", 10}};
  q.max_evaluations = 10;
  const AutotuneResult r = autotune(q);
  EXPECT_DOUBLE_EQ(r.J_start, 1.0);
  EXPECT_LT(r.J_best, 0.9);
  EXPECT_LE(r.evaluations, 10);
  ASSERT_EQ(r.table.size(), 1u);
  EXPECT_TRUE(r.table[0].ok);
  // The weighted index is the mean of the index ratios (equal weights).
  double J = 0;
  for (std::size_t j = 0; j < 5; ++j) J += *r.table[0].after[j] / *r.table[0].before[j] / 5;
  EXPECT_NEAR(J, r.J_best, 1e-12);
  EXPECT_NEAR(r.start.at("COURSECONTROL_P"), g.kp, 1e-12);
  EXPECT_EQ(r.best.count("ControllerType"), 0u);
  const std::string csv = autotune_table_csv(r);
  EXPECT_NE(csv.find("tank_folding_line,MTE,"), std::string::npos);
}

TEST(Autotune, RejectsAStartThatDoesNotRun) {
  Scenario s = load_scenario("config/scenarios/tank_folding_line.xml");
  s.duration = 300.0;
  AutotuneRequest q;
  q.scenarios = {s};
  // A rudder that pushes the wrong way (negative gain) would be refused by the bounds check.
  q.fields = {{"COURSECONTROL_P", -1.0, 0.1, 10}};
  EXPECT_THROW(autotune(q), InputError);
  q.fields = {{"COURSECONTROL_P", 1.0, 0.1, 10}};
  q.weights = {1, 1};
  EXPECT_THROW(autotune(q), InputError);
}
