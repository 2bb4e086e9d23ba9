// Unit checks of the tabular model components (thesis 3.57-3.82) and their file readers.
#include <gtest/gtest.h>

#include <cmath>

#include "ftsim/core/units.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/model/tabular_hull.hpp"
#include "ftsim/shipfile/depth_table_reader.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "ftsim/sim/dynamics.hpp"

using namespace ftsim;

namespace {
std::string error_of(const std::string& xml) {
  try {
    read_depth_table(io::parse_xml(xml, "t.xml"), "Y_beta", {}, true);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(DepthTable, InterpolatesInAngleAndDepth) {
  const auto s = io::parse_xml(R"(<c><table name="Y_beta">
    <col name="beta" unit="deg"/><col name="T/h=0"/><col name="T/h=0.5"/>
    <row>-180; 0; 0</row><row>-90; -1; -2</row><row>0; 0; 0</row><row>90; 1; 2</row>
    <row>180; 0; 0</row></table></c>)");
  const DepthTable t = read_depth_table(s, "Y_beta", {}, true);
  EXPECT_NEAR(t(units::deg(45), 0.0), 0.5, 1e-12);
  EXPECT_NEAR(t(units::deg(45), 0.25), 0.75, 1e-12);
  EXPECT_NEAR(t(units::deg(135), 0.5), 1.0, 1e-12);
  EXPECT_NEAR(t(units::deg(-135) + 4 * units::pi, 0.5), -1.0, 1e-12);  // periodic
  EXPECT_NEAR(t(0.0, 0.9), 0.0, 1e-12);                                // clamped in T/h
}

TEST(DepthTable, MalformedTablesAreNamedErrors) {
  EXPECT_NE(error_of(R"(<c><table name="Y_beta"><col name="beta" unit="deg"/><col name="deep"/>
    <row>0; 1</row><row>10; 2</row></table></c>)")
                .find("must be named T/h=<value>"),
            std::string::npos);
  EXPECT_NE(error_of(R"(<c><table name="Y_beta"><col name="beta" unit="deg"/><col name="T/h=0"/>
    <row>-180; 1</row><row>0; 2</row><row>180; 3</row></table></c>)")
                .find("+180 deg differs from -180"),
            std::string::npos);
  EXPECT_NE(error_of(R"(<c><table name="Y_beta"><col name="beta" unit="deg"/><col name="T/h=0"/>
    <row>10; 1</row><row>0; 2</row></table></c>)")
                .find("not strictly increasing"),
            std::string::npos);
  EXPECT_NE(error_of(R"(<c><table name="Y_beta"><col name="beta" unit="deg"/><col name="T/h=1.5"/>
    <row>0; 1</row><row>10; 2</row></table></c>)")
                .find("T/h must be in [0, 1)"),
            std::string::npos);
  EXPECT_NE(error_of("<c/>").find("missing table 'Y_beta'"), std::string::npos);
}

TEST(TabularHull, HydrodynamicAnglesAndTuck) {
  const auto a = hydrodynamic_angles(5.0, -1.0, 0.01, 200.0);
  EXPECT_NEAR(a.beta, std::atan2(1.0, 5.0), 1e-15);   // thesis (3.63)
  EXPECT_NEAR(a.gamma, std::atan2(1.0, 5.0), 1e-15);  // (3.64): r L/2 = 1
  EXPECT_NEAR(a.chi, std::atan2(1.0, -1.0), 1e-15);   // (3.65), four quadrants
  // Tuck parameter Fr_h^2 / sqrt(1 - Fr_h^2); zero in deep water; grows as depth decreases.
  const double g = 9.81;
  EXPECT_EQ(tuck_parameter(5.0, INFINITY, g), 0.0);
  const double fr = 5.0 / std::sqrt(g * 20.0);
  EXPECT_NEAR(tuck_parameter(5.0, 20.0, g), fr * fr / std::sqrt(1 - fr * fr), 1e-15);
  EXPECT_GT(tuck_parameter(5.0, 15.0, g), tuck_parameter(5.0, 20.0, g));
}

// The shipped tabular KVLCC2: mirror symmetry of the hull (v, r -> -v, -r gives X, Z, M unchanged
// and Y, K, N reversed; the fit ties port and starboard) and no side force on a straight course.
// (The whole KVLCC2 is NOT mirror symmetric: its single right-handed propeller makes Y&Y's wake
// and rudder flow-straightening coefficients depend on the sign of the drift, C2 and gamma_R.)
TEST(TabularHull, ShippedKvlcc2ForcesAreMirrorSymmetric) {
  const auto ship = load_ship(std::string(FTSIM_SOURCE_DIR) + "/config/ships/kvlcc2");
  UniformEnvironment env;
  env.depth = 30.0;
  ShipDynamics dyn(*ship, env);
  DynamicsBreakdown b1, b2, b0;
  StateVector x = StateVector::Zero(), xm, xd;
  x[6] = 7.0;
  x[7] = -0.4;
  x[11] = 0.004;
  xm = x;
  xm[7] = -x[7];
  xm[11] = -x[11];
  Actuators a{{units::deg(12)}, {1.6}}, am{{units::deg(-12)}, {1.6}}, a0{{0.0}, {1.6}};
  dyn.derivative(0, x, a, xd, &b1);
  dyn.derivative(0, xm, am, xd, &b2);
  const Vec6 h1 = b1.component_forces[0], h2 = b2.component_forces[0];  // the hull
  ASSERT_EQ(ship->components()[0]->name(), "hull");
  for (int k : {0, 2, 4}) EXPECT_NEAR(h1[k], h2[k], 1e-9 * (1 + std::abs(h1[k])));
  for (int k : {1, 3, 5}) EXPECT_NEAR(h1[k], -h2[k], 1e-9 * (1 + std::abs(h1[k])));
  EXPECT_GT(std::abs(h1[kSway]), 1e5);  // not trivially zero
  StateVector xs = StateVector::Zero();
  xs[6] = 7.0;
  dyn.derivative(0, xs, a0, xd, &b0);
  EXPECT_NEAR(b0.total[kSway], 0.0, 1e-6 * std::abs(b0.total[kSurge]));
  EXPECT_NEAR(b0.total[kYaw], 0.0, 1e-6 * std::abs(b0.total[kSurge]) * 320);
  // Starboard helm turns the ship to starboard: positive yaw moment from the rudder.
  dyn.derivative(0, xs, a, xd, &b1);
  EXPECT_GT(b1.total[kYaw], 0.0);
  EXPECT_LT(b1.total[kSway], 0.0);  // rudder side force to port
}
