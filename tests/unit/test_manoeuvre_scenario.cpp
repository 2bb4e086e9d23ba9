// The manoeuvre scenarios that `ftsim zigzag | turn | step | accel | stop` and the Python
// package both build (scenario/manoeuvre_scenario.hpp): the defaults of each kind, the generated
// autopilot file read back by the manoeuvre readers, and the messages of bad values.
#include <gtest/gtest.h>

#include <cmath>

#include "ftsim/core/error.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/manoeuvres/manoeuvre_spec.hpp"
#include "ftsim/scenario/manoeuvre_scenario.hpp"

using namespace ftsim;

namespace {
ManoeuvreRequest request(const std::string& kind) {
  ManoeuvreRequest r;
  r.kind = kind;
  r.ship = "config/ships/kvlcc2";
  r.speed_kn = 10;
  return r;
}

std::string message(const ManoeuvreRequest& r) {
  try {
    manoeuvre_scenario(r, "");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ManoeuvreScenario, ZigzagRoundTripsThroughTheAutopilotFile) {
  ManoeuvreRequest r = request("zigzag");
  r.rudder = 20;
  r.heading = 5;
  r.side = "port";
  r.ukc = 20;
  r.rpm = 60;
  const Scenario s = manoeuvre_scenario(r, "out/autopilot.xml");
  EXPECT_EQ(s.autopilot_file, "out/autopilot.xml");
  EXPECT_DOUBLE_EQ(s.speed, 10 * units::knot);
  ASSERT_TRUE(s.rps.has_value());
  EXPECT_DOUBLE_EQ(*s.rps, 1.0);
  EXPECT_FALSE(s.duration.has_value());  // the zigzag ends itself (default limit of the run)
  // The generated file reads back to the same spec.
  const auto file = io::parse_xml(autopilot_xml(s), "<test>");
  const auto z = manoeuvres::read_zigzag(file);
  EXPECT_DOUBLE_EQ(z.rudder, units::deg(20));
  EXPECT_DOUBLE_EQ(z.heading_change, units::deg(5));
  EXPECT_EQ(z.side, -1);
  EXPECT_EQ(z.executes, 5);
}

TEST(ManoeuvreScenario, DefaultsOfEachKind) {
  const auto turn = manoeuvres::read_turning_circle(
      io::parse_xml(autopilot_xml(manoeuvre_scenario(request("turn"), ""))));
  EXPECT_DOUBLE_EQ(turn.rudder, units::deg(35));
  EXPECT_DOUBLE_EQ(turn.end_heading_change, units::deg(540));
  const Scenario step = manoeuvre_scenario(request("step"), "");
  EXPECT_EQ(step.duration.value_or(0), 600.0);
  EXPECT_DOUBLE_EQ(manoeuvres::as<manoeuvres::RudderStepSpec>(*step.pilot)->rudder, units::deg(10));
  ManoeuvreRequest a = request("accel");
  a.rps = 1.2;
  const Scenario accel = manoeuvre_scenario(a, "");
  EXPECT_FALSE(accel.rps.has_value());  // the rate is the order, not the approach
  EXPECT_DOUBLE_EQ(manoeuvres::as<manoeuvres::SpeedChangeSpec>(*accel.pilot)->target_rps, 1.2);
  const auto stop = manoeuvres::read_stop(
      io::parse_xml(autopilot_xml(manoeuvre_scenario(request("stop"), "")), "<test>"));
  EXPECT_EQ(stop.target_rps, 0.0);
  EXPECT_DOUBLE_EQ(stop.end_speed, 0.1);
}

TEST(ManoeuvreScenario, BadValuesNameTheirOption) {
  ManoeuvreRequest z = request("zigzag");
  EXPECT_EQ(message(z), "zigzag needs the rudder angle --rudder (deg)");
  z.rudder = NAN;
  z.heading = 5;
  EXPECT_EQ(message(z), "--rudder must be a finite number");
  ManoeuvreRequest t = request("turn");
  t.rps = 1;
  t.rpm = 60;
  EXPECT_EQ(message(t), "give either --rps or --rpm, not both");
  t.rpm.reset();
  t.depth = 30;
  t.ukc = 20;
  EXPECT_EQ(message(t), "give either --depth or --ukc, not both");
  EXPECT_EQ(message(request("accel")), "accel needs the ordered propeller rate: --rps or --rpm");
  ManoeuvreRequest s = request("step");
  s.ship = "config/ships/none";
  EXPECT_EQ(message(s), "--ship: ship folder 'config/ships/none' does not exist");
  s = request("step");
  s.speed_kn = -1;
  EXPECT_EQ(message(s), "--speed-kn must be >= 0");
  s.speed_kn = 1;
  s.integrator = "euler";
  EXPECT_EQ(message(s), "--integrator: unknown integrator 'euler' (rk4 | cvode)");
  EXPECT_EQ(message(request("spiral")),
            "unknown manoeuvre 'spiral' (zigzag, turn, step, accel, stop)");
}
