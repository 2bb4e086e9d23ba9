// Manoeuvre pilots driven with synthetic measurements (no ship model): the orders they give.
#include <gtest/gtest.h>

#include "ftsim/core/units.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/manoeuvres/pilots.hpp"
#include "ftsim/pilotfile/pilot_registry.hpp"

using namespace ftsim;
using namespace ftsim::manoeuvres;

namespace {
Measurement at(double t, double psi, double u = 5.0) {
  Measurement m;
  m.t = t;
  m.eta[kYaw] = psi;
  m.nu_r[kSurge] = u;
  return m;
}
Commands one_rudder() {
  Commands c;
  c.rudder = {0.0};
  c.rps = {1.0};
  c.rudder_status = {2};
  return c;
}
}  // namespace

// The heading follows the rudder like a pure integrator (psi_dot = 0.1 delta): the pilot must
// reverse exactly when |deviation| reaches b on the side it is turning to, and stop after N.
TEST(ZigzagPilot, ReversesAtBAndEndsAfterTheGivenReversals) {
  ZigzagSpec s;
  s.rudder = units::deg(20);
  s.heading_change = units::deg(10);
  s.side = -1;  // port first
  s.executes = 3;
  ZigzagPilot p(s);
  Commands c = one_rudder();
  const double dt = 0.1, psi0 = units::deg(350);  // across north: wrap must not matter
  double psi = psi0;
  p.start(at(0, psi), c);
  std::vector<double> reversal_dev;
  double last = 0;
  for (int i = 0; i < 100000 && !p.finished(); ++i) {
    p.update(at(i * dt, psi), dt, c);
    if (i > 0 && c.rudder[0] != last) reversal_dev.push_back(units::to_deg(p.heading_change()));
    if (i == 0) {
      EXPECT_NEAR(c.rudder[0], -s.rudder, 1e-12);  // port helm first
    }
    last = c.rudder[0];
    psi = units::wrap_2pi(psi + 0.1 * c.rudder[0] * dt);
  }
  ASSERT_TRUE(p.finished());
  EXPECT_EQ(p.reversals(), 3);
  ASSERT_EQ(reversal_dev.size(), 3u);
  // deviation -10, +10, -10 deg: reached (never early), and late by at most one step of
  // 0.1 x 20 deg x 0.1 s = 0.2 deg
  const double sign[3] = {-1, +1, -1};
  for (int k = 0; k < 3; ++k) {
    EXPECT_GE(sign[k] * reversal_dev[k], 10.0 - 1e-9) << k;
    EXPECT_LE(sign[k] * reversal_dev[k], 10.2 + 1e-6) << k;
  }
  const auto ev = p.take_events();
  ASSERT_EQ(ev.size(), 4u);  // order + 3 executes
  EXPECT_EQ(ev[0].kind, "rudder_order");
  EXPECT_EQ(ev[3].kind, "execute");
}

TEST(ManoeuvrePilots, StartTimeAndDurationAreHonoured) {
  TurningCircleSpec s;
  s.rudder = units::deg(35);
  s.side = +1;
  s.end_heading_change = units::deg(360);
  s.common.start_time = 10.0;
  s.common.duration = 50.0;
  TurningCirclePilot p(s);
  Commands c = one_rudder();
  p.start(at(0, 0), c);
  p.update(at(5.0, 0), 1.0, c);
  EXPECT_EQ(c.rudder[0], 0.0);  // straight approach before start_time
  p.update(at(10.0, 0), 1.0, c);
  EXPECT_NEAR(c.rudder[0], units::deg(35), 1e-12);
  EXPECT_FALSE(p.finished());
  p.update(at(50.0, 0.1), 1.0, c);
  EXPECT_TRUE(p.finished());
  EXPECT_EQ(p.finish_reason(), "duration reached");
}

TEST(ManoeuvrePilots, StopEndsBelowEndSpeedAndAccelerationWhenSteady) {
  SpeedChangeSpec s;
  s.target_rps = -0.5;
  s.end_speed = 0.2;
  SpeedChangePilot stop(s, true);
  Commands c = one_rudder();
  stop.start(at(0, 0, 5.0), c);
  stop.update(at(0, 0, 5.0), 1.0, c);
  EXPECT_EQ(c.rps[0], -0.5);
  stop.update(at(1, 0, 1.0), 1.0, c);
  EXPECT_FALSE(stop.finished());
  stop.update(at(2, 0, 0.1), 1.0, c);
  EXPECT_TRUE(stop.finished());

  SpeedChangeSpec a;
  a.target_rps = 2.0;
  a.steady_accel = 1e-3;
  a.steady_window = 10.0;
  SpeedChangePilot acc(a, false);
  Commands c2 = one_rudder();
  acc.start(at(0, 0, 3.0), c2);
  double u = 3.0;
  int i = 0;
  for (; i < 10000 && !acc.finished(); ++i) {
    acc.update(at(i, 0, u), 1.0, c2);
    u += 0.02 * (6.0 - u);  // first-order approach to 6 m/s
  }
  EXPECT_TRUE(acc.finished());
  EXPECT_NEAR(u, 6.0, 0.06);  // |du/dt| < 1e-3 means within 0.05 of 6
}

TEST(ManoeuvrePilots, RegisteredByTypeAuto) {
  for (const char* k : {"ZIGZAG", "TURNINGCIRCLE", "RUDDERSTEP", "ACCELERATION", "STOP"})
    EXPECT_TRUE(PilotRegistry::instance().has(k)) << k;
  const auto f = io::parse_xml(R"(<autopilot><coeff name="type_auto" type="string" value="Zigzag"/>
    <coeff name="rudder_angle" unit="deg" value="20"/><coeff name="heading_change" unit="deg" value="20"/></autopilot>)");
  PilotContext ctx;
  auto p = make_pilot(f, ctx);
  EXPECT_NE(dynamic_cast<ZigzagPilot*>(p.get()), nullptr);
}
