// The actuator layer (sim/actuators.hpp): steering gear clamp, rate, status and dead time, the
// engine's limits, the limit flags, and the anti-windup they give the heading controllers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "ftsim/core/units.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/scenario/run_plan.hpp"
#include "ftsim/scenario/scenario_reader.hpp"
#include "ftsim/sim/actuators.hpp"

using namespace ftsim;

namespace {
RudderSpec gear_spec(double delay = 0) {
  RudderSpec r;
  r.id = 1;
  r.area = r.span = 1;
  r.max_angle = units::deg(35);
  r.max_rate = units::deg(2.32);
  r.delay = delay;
  return r;
}
}  // namespace

TEST(SteeringGear, RateStatusClampAndLimitFlag) {
  const double dt = 0.1;
  for (int status : {2, 1, 0}) {
    SteeringGear g(gear_spec(), 0.0);
    double t = 0;
    for (int k = 0; k < 50; ++k, t += dt) g.step(t, dt, units::deg(40), status);
    const double rate = status == 2 ? 2.32 : status == 1 ? 1.16 : 0.0;  // deg/s
    EXPECT_NEAR(units::to_deg(g.angle()), rate * 5.0, 1e-9) << status;
    EXPECT_EQ(g.limit(), 1) << "still short of the order";
  }
  SteeringGear g(gear_spec(), 0.0);
  double t = 0;
  for (int k = 0; k < 400; ++k, t += dt) g.step(t, dt, units::deg(-40), 2);
  EXPECT_NEAR(units::to_deg(g.angle()), -35.0, 1e-12);  // clamped at max_angle
  EXPECT_EQ(g.limit(), -1);                             // the order beyond the clamp
  for (int k = 0; k < 400; ++k, t += dt) g.step(t, dt, units::deg(10), 2);
  EXPECT_NEAR(units::to_deg(g.angle()), 10.0, 1e-12);
  EXPECT_EQ(g.limit(), 0);  // following
}

TEST(SteeringGear, DeadTimeHoldsTheInitialAngle) {
  const double dt = 0.1;
  SteeringGear g(gear_spec(1.0), units::deg(3));
  double t = 0;
  for (int k = 0; k < 10; ++k, t += dt) {
    g.step(t, dt, units::deg(20), 2);
    EXPECT_NEAR(units::to_deg(g.angle()), 3.0, 1e-12) << t;  // the order is not 1 s old yet
    EXPECT_EQ(g.limit(), 1);
  }
  g.step(t, dt, units::deg(20), 2);
  EXPECT_NEAR(units::to_deg(g.angle()), 3.0 + 0.232, 1e-9);
}

TEST(Engine, ClampRateAndLimitFlag) {
  PropellerSpec p;
  p.max_rps = 2.0;
  p.max_rps_rate = 0.1;
  Engine e(p, 1.0);
  e.step(1.0, 3.0);
  EXPECT_NEAR(e.rps(), 1.1, 1e-12);
  EXPECT_EQ(e.limit(), 1);
  for (int k = 0; k < 20; ++k) e.step(1.0, 3.0);
  EXPECT_NEAR(e.rps(), 2.0, 1e-12);
  EXPECT_EQ(e.limit(), 1);  // the order is above max_rps
  PropellerSpec q = p;
  q.max_rps_rate = 0;
  Engine f(q, 1.0);
  EXPECT_NEAR(f.step(1.0, 1.7), 1.7, 1e-12);
  EXPECT_EQ(f.limit(), 0);
}

// A 10 deg course change by the PID of l7_course_pid.xml with a half-rate steering gear
// (status 1): with the gear's limit flag the integrator does not wind up while the rudder
// lags, so the heading overshoots less than without it (LimitFeedback 0).
TEST(ActuatorLimitFlag, HalfRateGearOvershootsLessWithTheFlag) {
  std::ifstream in("config/autopilots/l7_course_pid.xml");
  std::stringstream ss;
  ss << in.rdbuf();
  auto overshoot = [&](int feedback) {
    std::string text = ss.str();
    text.replace(text.find("<row>1; 0; 2</row>"), 18, "<row>1; 0; 1</row>");
    text.replace(text.find("</autopilot>"), 12,
                 "<coeff name=\"LimitFeedback\" type=\"integer\" value=\"" +
                     std::to_string(feedback) + "\"/></autopilot>");
    Scenario s;
    s.ship = "config/ships/kvlcc2_mmg_l7";
    s.pilot = read_autopilot(io::parse_xml(text, "half_rate.xml"), "config/autopilots");
    s.autopilot_file = "config/autopilots/half_rate.xml";
    s.speed = 1.179;
    s.output_period = 0.1;
    s.dt = 0.01;
    const RunOutput o = run_scenario(s);
    const auto heading = o.result.trajectory.series("heading");
    double peak = 0;
    for (double h : heading) peak = std::max(peak, h > 180 ? h - 360 : h);
    return peak - 10.0;
  };
  const double with_flag = overshoot(1), without = overshoot(0);
  EXPECT_GT(without, 0.5) << "the half-rate gear makes the PID overshoot";
  EXPECT_LT(with_flag, without - 0.2) << with_flag << " vs " << without;
  std::cout << "overshoot with the limit flag " << with_flag << " deg, without " << without
            << " deg\n";
}
