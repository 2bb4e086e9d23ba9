// Reading standard-manoeuvre autopilot files (thesis 10.2 dialect): conventions and errors.
#include <gtest/gtest.h>

#include "ftsim/core/units.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/manoeuvres/manoeuvre_spec.hpp"

using namespace ftsim;
using namespace ftsim::manoeuvres;

namespace {
io::XmlSection xml(const std::string& body) {
  return io::parse_xml("<autopilot>\n" + body + "</autopilot>", "test.xml");
}
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ManoeuvreSpec, ZigzagWithMagnitudeAndSide) {
  const auto z = read_zigzag(xml(R"(<coeff name="type_auto" type="string" value="zigzag"/>
    <coeff name="rudder_angle" unit="deg" value="10"/>
    <coeff name="side" type="string" value="BB"/>
    <coeff name="heading_change" unit="deg" value="5"/>
    <coeff name="executes" type="integer" value="7"/>)"));
  EXPECT_NEAR(z.rudder, units::deg(10), 1e-12);
  EXPECT_NEAR(z.heading_change, units::deg(5), 1e-12);
  EXPECT_EQ(z.side, -1);  // BB = bakboord = port
  EXPECT_EQ(z.executes, 7);
}

// The thesis's roerstand is positive to PORT: -35 means 35 deg starboard helm (internal +).
TEST(ManoeuvreSpec, ThesisSignedRudderIsPositiveToPort) {
  const auto t =
      read_turning_circle(xml(R"(<coeff name="type_auto" type="string" value="TURNINGCIRCLE"/>
    <coeff name="roerstand" unit="graden" type="real" value="-35"/>)"));
  EXPECT_EQ(t.side, +1);
  EXPECT_NEAR(t.rudder, units::deg(35), 1e-12);
  EXPECT_NEAR(t.end_heading_change, units::deg(540), 1e-12);
  const auto p = read_rudder_step(xml(R"(<coeff name="type_auto" type="string" value="RUDDERSTEP"/>
    <coeff name="roerstand" unit="graden" type="real" value="10"/>)"));
  EXPECT_EQ(p.side, -1);
}

// Thesis 10.2.2.2/10.2.2.3 rows: toeren (omw/s) and nr_roer; roerstand; status; vaarlengte in
// steps of 0.1 s.
TEST(ManoeuvreSpec, ThesisThrusterAndRudderRows) {
  const auto a =
      read_acceleration(xml(R"(<coeff name="type_auto" type="string" value="ACCELERATION"/>
    <coeff name="vaarlengte" unit="-" type="real" value="27300"/>
    <coeff name="AANTAL_THRUSTERS" unit="-" type="integer" value="2"/>
    <col name="nr" type="integer" unit="-"/><col name="toeren" type="real" unit="omw/s"/><col name="pitch" type="real" unit="-"/>
    <row>1; 1.0373 ; 0</row>
    <row>2; 1.0373 ; 0</row>
    <coeff name="AANTAL_ROEREN" unit="-" type="integer" value="2"/>
    <col name="nr_roer" type="integer" unit="-"/><col name="roerstand" type="real" unit="graden"/><col name="status" type="integer" unit="-"/>
    <row>1; 5 ; 2</row>
    <row>2; 5 ; 1</row>
    <coeff name="ControllerType" type="integer" value="0"/>)"));
  EXPECT_NEAR(a.target_rps, 1.0373, 1e-12);
  ASSERT_TRUE(a.common.duration);
  EXPECT_NEAR(*a.common.duration, 2730.0, 1e-9);
  ASSERT_EQ(a.common.initial_rudder.size(), 2u);
  EXPECT_NEAR(a.common.initial_rudder[0], units::deg(-5), 1e-12);  // 5 deg to port
  EXPECT_EQ(a.common.rudder_status[1], 1);
}

TEST(ManoeuvreSpec, ErrorsNameTheField) {
  EXPECT_NE(error_of([] {
              read_zigzag(xml(R"(<coeff name="type_auto" type="string" value="ZIGZAG"/>
      <coeff name="rudder_angle" unit="deg" value="20"/>
      <coeff name="heading_chnage" unit="deg" value="20"/>)"));
            }).find("heading_chnage"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              read_zigzag(xml(R"(<coeff name="type_auto" type="string" value="ZIGZAG"/>
      <coeff name="rudder_angle" unit="deg" value="20"/>)"));
            }).find("heading_change"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              read_zigzag(xml(R"(<coeff name="type_auto" type="string" value="ZIGZAG"/>
      <coeff name="rudder_angle" unit="deg" value="20"/><coeff name="side" type="string" value="left"/>
      <coeff name="heading_change" unit="deg" value="20"/>)"));
            }).find("left"),
            std::string::npos);
  EXPECT_NE(
      error_of([] {
        read_turning_circle(xml(R"(<coeff name="type_auto" type="string" value="TURNINGCIRCLE"/>
      <coeff name="rudder_angle" unit="deg" value="35"/><coeff name="roerstand" unit="deg" value="-35"/>)"));
      }).find("not both"),
      std::string::npos);
  EXPECT_NE(error_of([] {
              read_zigzag(xml(R"(<coeff name="type_auto" type="string" value="ZIGZAG"/>
      <coeff name="rudder_angle" unit="m" value="20"/><coeff name="heading_change" unit="deg" value="20"/>)"));
            }).find("not a unit of rad"),
            std::string::npos);
  // the line of the offending field is named
  EXPECT_NE(error_of([] {
              read_stop(xml(R"(<coeff name="type_auto" type="string" value="STOP"/>
      <coeff name="end_speed" unit="m/s" value="-1"/>)"));
            }).find("test.xml"),
            std::string::npos);
  // a STOP file is not a ZIGZAG
  EXPECT_FALSE(error_of([] {
                 read_zigzag(xml(R"(<coeff name="type_auto" type="string" value="STOP"/>)"));
               }).empty());
}

TEST(ManoeuvreSpec, RudderBeyondTheShipsLimitIsAnError) {
  ShipModel m;
  RudderSpec r;
  r.id = 1;
  r.max_angle = units::deg(35);
  m.rudders.push_back(r);
  const auto f = xml(R"(<coeff name="type_auto" type="string" value="TURNINGCIRCLE"/>
    <coeff name="rudder_angle" unit="deg" value="40"/>)");
  EXPECT_THROW(read_turning_circle(f, &m), InputError);
  const auto ok = xml(R"(<coeff name="type_auto" type="string" value="TURNINGCIRCLE"/>
    <coeff name="rudder_angle" unit="deg" value="35"/>)");
  EXPECT_NO_THROW(read_turning_circle(ok, &m));
}

// The thesis's own style: Type= in capitals, open/close coeff elements, Dutch comments, the
// other autopilot fields next to the manoeuvre ones.
TEST(ManoeuvreSpec, AcceptsTheThesisFileStyle) {
  const auto z = read_zigzag(io::parse_xml(R"(<autopilot>
<coeff name="type_auto" unit="-" Type="string" value="ZIGZAG" comment="Kies het type autopilot"></coeff>
<coeff name="roerhoek" unit="graden" Type="real" value="10" comment="roerhoek"></coeff>
<coeff name="kant" unit="-" Type="string" value="bakboord"></coeff>
<coeff name="koersverandering" unit="graden" Type="real" value="2.5"></coeff>
<coeff name="Heading" unit="deg" type="real" value="-10.0" comment="gewenste koershoek"></coeff>
<coeff name="cLookAhead" type="real" value="1.7" />
</autopilot>)"));
  EXPECT_EQ(z.side, -1);
  EXPECT_NEAR(z.rudder, units::deg(10), 1e-12);
  EXPECT_NEAR(z.heading_change, units::deg(2.5), 1e-12);
}

// A spec built by code (the manoeuvre commands, calibration) is written to autopilot.xml beside
// the results; reading that file back gives the same spec, value for value.
TEST(ManoeuvreSpec, CodeBuiltSpecsRoundTripThroughTheirXml) {
  ZigzagSpec z;
  z.rudder = units::deg(20.0 / 3.0);  // not a short decimal: the XML must keep every bit
  z.heading_change = units::deg(5);
  z.side = -1;
  z.executes = 7;
  z.common.start_time = 12.5;
  z.common.duration = 900;
  z.common.rps = {1.25, 1.5};
  z.common.initial_rudder = {units::deg(3), units::deg(-2)};
  z.common.rudder_status = {2, 1};
  const ZigzagSpec r = read_zigzag(io::parse_xml(z.to_xml(), "autopilot.xml"));
  EXPECT_EQ(r.rudder, z.rudder);
  EXPECT_EQ(r.heading_change, z.heading_change);
  EXPECT_EQ(r.side, z.side);
  EXPECT_EQ(r.executes, z.executes);
  EXPECT_EQ(r.common.start_time, z.common.start_time);
  EXPECT_EQ(r.common.duration, z.common.duration);
  EXPECT_EQ(r.common.rps, z.common.rps);
  ASSERT_EQ(r.common.initial_rudder.size(), 2u);
  EXPECT_NEAR(r.common.initial_rudder[0], z.common.initial_rudder[0], 1e-15);
  EXPECT_NEAR(r.common.initial_rudder[1], z.common.initial_rudder[1], 1e-15);
  EXPECT_EQ(r.common.rudder_status, z.common.rudder_status);

  TurningCircleSpec t;
  t.rudder = units::deg(35);
  t.side = +1;
  t.end_heading_change = units::deg(400);
  const TurningCircleSpec tr = read_turning_circle(io::parse_xml(t.to_xml(), "a.xml"));
  EXPECT_EQ(tr.rudder, t.rudder);
  EXPECT_EQ(tr.end_heading_change, t.end_heading_change);

  SpeedChangeSpec s;
  s.stop = true;
  s.target_rps = -0.75;
  s.end_speed = 0.2;
  const SpeedChangeSpec sr = read_stop(io::parse_xml(s.to_xml(), "a.xml"));
  EXPECT_TRUE(sr.stop);
  EXPECT_EQ(sr.target_rps, s.target_rps);
  EXPECT_EQ(sr.end_speed, s.end_speed);
  EXPECT_EQ(sr.type(), "STOP");

  SpeedChangeSpec a;
  a.target_rps = 1.1;
  const SpeedChangeSpec ar = read_acceleration(io::parse_xml(a.to_xml(), "a.xml"));
  EXPECT_FALSE(ar.stop);
  EXPECT_EQ(ar.target_rps, a.target_rps);
  EXPECT_EQ(ar.steady_accel, a.steady_accel);
  EXPECT_EQ(ar.steady_window, a.steady_window);
}

// The checks a reader makes with line numbers also hold for specs built by code.
TEST(ManoeuvreSpec, CodeBuiltSpecsAreCheckedWhenThePilotIsMade) {
  ShipModel m;
  RudderSpec r;
  r.id = 1;
  r.max_angle = units::deg(35);
  m.rudders.push_back(r);
  PilotContext ctx;
  ctx.model = &m;
  ZigzagSpec z;
  z.rudder = units::deg(40);
  z.heading_change = units::deg(10);
  EXPECT_NE(error_of([&] { z.make(ctx); }).find("exceeds the ship's maximum"), std::string::npos);
  z.rudder = units::deg(20);
  z.heading_change = units::deg(190);
  EXPECT_NE(error_of([&] { z.make(ctx); }).find("heading_change must be in (0, 180)"),
            std::string::npos);
  z.heading_change = units::deg(10);
  EXPECT_NO_THROW(z.make(ctx));
  TurningCircleSpec t;
  t.rudder = 0;
  EXPECT_NE(error_of([&] { t.make(ctx); }).find("magnitude > 0"), std::string::npos);
}
