// The full 6-DOF tabular model (thesis 3.2.3, docs/tabular_model.md): two-argument tables, the
// linear damping/coupling terms, the added masses X_qdot and M_udot, the speed (Fn_h) effects,
// retardation (3.52)-(3.53), the propeller-induced hull forces (3.72)-(3.76), the rudder forces
// as (3.77)-(3.82) with drag; each against its formula on synthetic tables. The synthetic full
// ship (tests/data/synthetic_6dof) loads and runs, is port/starboard symmetric, and one place
// decides the heave/roll/pitch added mass and damping.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "ftsim/core/units.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/model/tabular_hull.hpp"
#include "ftsim/model/tabular_propeller.hpp"
#include "ftsim/model/tabular_rudder.hpp"
#include "ftsim/scenario/run_plan.hpp"
#include "ftsim/scenario/scenario_reader.hpp"
#include "ftsim/shipfile/depth_table_reader.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "ftsim/sim/dynamics.hpp"
#include "ftsim/sim/steady_state.hpp"

using namespace ftsim;

namespace {

const std::string kSynthetic = std::string(FTSIM_SOURCE_DIR) + "/tests/data/synthetic_6dof";

std::string read_text(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// Particulars and actuators of a small test ship (L 100 m, T 6 m), then `components`.
std::string ship_xml(const std::string& components, const std::string& hydro =
                                                        R"(<component type="hydrostatics">
      <coeff name="heave_added_mass" value="1.0"/> <coeff name="roll_added_inertia" value="0.2"/>
      <coeff name="pitch_added_inertia" value="1.0"/> <coeff name="heave_damping" value="0.2"/>
      <coeff name="roll_damping" value="0.05"/> <coeff name="pitch_damping" value="0.2"/>
    </component>)") {
  return R"(<ship name="t"><particulars>
      <coeff name="Lpp" unit="m" value="100"/><coeff name="B" unit="m" value="16"/>
      <coeff name="T" unit="m" value="6"/><coeff name="volume" unit="m3" value="6720"/>
      <coeff name="KG" unit="m" value="6.5"/><coeff name="Aw" unit="m2" value="1280"/>
      <coeff name="GM_T" unit="m" value="1.5"/><coeff name="GM_L" unit="m" value="150"/>
    </particulars>
    <rudder id="1"><coeff name="x" unit="m" value="-50"/><coeff name="z" unit="m" value="4"/>
      <coeff name="area" unit="m2" value="12"/><coeff name="span" unit="m" value="5"/>
      <coeff name="max_angle" unit="deg" value="35"/><coeff name="max_rate" unit="deg/s" value="2.5"/>
    </rudder>
    <propeller id="1"><coeff name="x" unit="m" value="-48"/><coeff name="z" unit="m" value="3.5"/>
      <coeff name="diameter" unit="m" value="4"/><coeff name="max_rps" unit="rps" value="3"/>
    </propeller>)" +
         components + hydro + "</ship>";
}

std::shared_ptr<const ShipModel> load_text(const std::string& xml, const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string path = std::string(FTSIM_BINARY_DIR) + "/t6dof_" + tag + "_" +
                           info->test_suite_name() + "." + info->name() + ".xml";
  std::ofstream(path) << xml;
  return load_ship(path);
}

std::string load_error(const std::string& xml, const std::string& tag) {
  try {
    load_text(xml, tag);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string num(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

/// A one-argument table c * sin(angle) (or cos) at T/h = 0 and 0.5 (x 1, x 2).
std::string sine_table(const std::string& name, const std::string& arg, double c,
                       bool cosine = false) {
  std::string s = "<table name=\"" + name + "\"><col name=\"" + arg +
                  "\" unit=\"deg\"/><col name=\"T/h=0\"/><col name=\"T/h=0.5\"/>";
  for (int a = -180; a <= 180; a += 5) {
    const double x = units::deg(a);
    const double v = c * (cosine ? std::cos(x) : std::sin(x));
    s += "<row>" + std::to_string(a) + "; " + num(v) + "; " + num(2 * v) + "</row>";
  }
  return s + "</table>";
}

ForceInput input(const Vec6& nu_r, const EnvironmentSample& env, const Actuators& act) {
  ForceInput in;
  in.nu_r = nu_r;
  in.nu = nu_r;
  in.env = &env;
  in.act = &act;
  return in;
}

const ForceComponent& component(const ShipModel& m, const std::string& name) {
  const ForceComponent* c = m.find_component(name);
  if (!c) throw std::runtime_error("no component " + name);
  return *c;
}

}  // namespace

// ---- Two-argument tables ----

TEST(DepthTable6Dof, TwoArgumentTableIsBilinearAndLinearInDepth) {
  const auto s = io::parse_xml(R"(<c><table name="X_beta">
    <col name="beta" unit="deg"/><col name="eps" unit="deg"/><col name="T/h=0"/><col name="T/h=0.5"/>
    <row>-180; -180; 0; 0</row><row>-180; 0; 1; 2</row><row>-180; 180; 0; 0</row>
    <row>0; -180; 0; 0</row><row>0; 0; 3; 6</row><row>0; 180; 0; 0</row>
    <row>180; -180; 0; 0</row><row>180; 0; 1; 2</row><row>180; 180; 0; 0</row>
    </table></c>)");
  DepthTableSpec spec;
  spec.second = {{"eps", "rad", "deg", true}};
  const DepthTable t = read_depth_table(s, "X_beta", spec, true);
  EXPECT_EQ(t.second(), "eps");
  EXPECT_NEAR(t(0.0, 0.0, 0.0), 3.0, 1e-12);
  EXPECT_NEAR(t(0.0, 0.0, 0.25), 4.5, 1e-12);                         // linear in T/h
  EXPECT_NEAR(t(units::deg(-90), 0.0, 0.0), 2.0, 1e-12);              // halfway in beta
  EXPECT_NEAR(t(0.0, units::deg(90), 0.5), 3.0, 1e-12);               // halfway in eps
  EXPECT_NEAR(t(units::deg(-90), units::deg(-90), 0.0), 1.0, 1e-12);  // bilinear
  EXPECT_NEAR(t(units::deg(270), 0.0, 0.0), 2.0, 1e-12);              // periodic in beta
  EXPECT_DOUBLE_EQ(t.max_t_over_h(), 0.5);
  // A grid that is not full, an unknown second argument: named errors.
  const auto bad = io::parse_xml(R"(<c><table name="X_beta">
    <col name="beta" unit="deg"/><col name="eps" unit="deg"/><col name="T/h=0"/>
    <row>0; 0; 1</row><row>0; 10; 1</row><row>10; 0; 1</row></table></c>)");
  try {
    read_depth_table(bad, "X_beta", spec, true);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("full grid"), std::string::npos) << e.what();
  }
  try {
    read_depth_table(s, "X_beta", {}, true);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("must be named T/h=<value>"), std::string::npos)
        << e.what();
  }
}

// ---- Hull terms against their formulas ----

// Linear damping and coupling (3.59)-(3.61) and the added masses X_qdot, M_udot, on
// 1/2 rho L^n sqrt(g L) (K_up on 1/2 rho L^4) and 1/2 rho L^4.
TEST(TabularHull6Dof, DampingAndAddedMassTermsFollowTheirFormulas) {
  const auto ship = load_text(
      ship_xml(R"(<component type="tabular_hull">)" + sine_table("Y_beta", "beta", 0.3) + R"(
      <table name="damping"><col name="T/h"/><col name="K_p"/><col name="K_up"/><col name="Z_w"/>
        <col name="Z_q"/><col name="M_w"/><col name="M_q"/>
        <row>0; -1e-5; -2e-5; -0.03; -2e-5; -3e-5; -0.002</row>
        <row>0.5; -2e-5; -4e-5; -0.06; -4e-5; -6e-5; -0.004</row></table>
      <table name="added_mass"><col name="T/h"/><col name="X_qdot"/><col name="M_udot"/>
        <row>0; 1e-5; 2e-5</row><row>0.5; 3e-5; 4e-5</row></table>
      </component>)",
               R"(<component type="hydrostatics">
      <coeff name="heave_added_mass" value="1.0"/> <coeff name="roll_added_inertia" value="0.2"/>
      <coeff name="pitch_added_inertia" value="1.0"/></component>)"),
      "damp");
  const auto& hull = component(*ship, "hull");
  EnvironmentSample env;
  env.depth = 6.0 / 0.25;  // T/h = 0.25: halfway between the two rows
  Actuators act{{0.0}, {0.0}};
  Vec6 nu;
  nu << 5.0, 0.0, 0.1, 0.02, -0.003, 0.0;  // u, v, w, p, q, r
  ForceScratch scratch;
  scratch.resize(1);
  const Vec6 f = hull.forces(input(nu, env, act), scratch);
  const double L = 100, rho = env.rho, uref = std::sqrt(env.g * L);
  const double h2 = 0.5 * rho * L * L, h3 = h2 * L, h4 = h3 * L;
  EXPECT_NEAR(f[kRoll], h4 * (-1.5e-5 * uref - 3e-5 * 5.0) * 0.02, 1e-9 * h4);
  EXPECT_NEAR(f[kHeave], uref * (h2 * -0.045 * 0.1 + h3 * -3e-5 * -0.003), 1e-6);
  EXPECT_NEAR(f[kPitch], uref * (h3 * -4.5e-5 * 0.1 + h4 * -0.003 * -0.003), 1e-3);
  EXPECT_NEAR(f[kSway], 0.0, 1e-9);  // v = 0: no Y_beta force
  // Terms named for the output: the table term and the damping term, summing to the force.
  const auto names = hull.term_names();
  ASSERT_EQ(names.size(), 2u);
  EXPECT_EQ(names[0], "beta");
  EXPECT_EQ(names[1], "damping");
  std::vector<Vec6> terms(2, Vec6::Zero());
  scratch.terms = terms.data();
  hull.forces(input(nu, env, act), scratch);
  EXPECT_LT((terms[0] + terms[1] - f).norm(), 1e-9 * f.norm());
  // One place decides: the hull gives heave, roll and pitch damping (Z_w, K_p, M_q).
  EXPECT_EQ(hull.provides(), unsigned(kHeaveDamping | kRollDamping | kPitchDamping));
  Mat6 M = Mat6::Zero();
  hull.add_mass(input(nu, env, act), M);
  EXPECT_NEAR(M(kSurge, kPitch), -2e-5 * 0.5 * rho * std::pow(L, 4), 1e-6);
  EXPECT_NEAR(M(kPitch, kSurge), -3e-5 * 0.5 * rho * std::pow(L, 4), 1e-6);
}

// Fn_h: a second table argument and a speed factor; eps: the propellers' loading angle.
TEST(TabularHull6Dof, SpeedAndPropellerLoadingArgumentsFollowTheirFormulas) {
  std::string yg = R"(<table name="Y_gamma"><col name="gamma" unit="deg"/><col name="Fn_h"/>
      <col name="T/h=0"/><col name="T/h=0.5"/>)";
  for (int a = -180; a <= 180; a += 90)
    for (double fn : {0.0, 0.5}) {
      const double v = 0.1 * std::sin(units::deg(a)) * (1 + fn);
      yg += "<row>" + std::to_string(a) + "; " + std::to_string(fn) + "; " + std::to_string(v) +
            "; " + std::to_string(v) + "</row>";
    }
  yg += "</table>";
  std::string xb = R"(<table name="X_beta"><col name="beta" unit="deg"/><col name="eps" unit="deg"/>
      <col name="T/h=0"/>)";
  for (int a = -180; a <= 180; a += 180)
    for (int e = -180; e <= 180; e += 90)
      xb += "<row>" + std::to_string(a) + "; " + std::to_string(e) + "; " +
            std::to_string(-0.02 * (1 + 0.01 * std::abs(e))) + "</row>";
  xb += "</table>";
  const std::string nf = R"(<table name="N_gamma_speed_factor"><col name="Fn_h"/><col name="T/h=0"/>
      <col name="T/h=0.5"/><row>0; 1; 1</row><row>0.4; 1.4; 1.8</row></table>)";
  const auto ship = load_text(ship_xml(R"(<component type="tabular_hull">)" + yg + xb +
                                       sine_table("N_gamma", "gamma", -0.06) + nf + "</component>"),
                              "fnh");
  const auto& hull = component(*ship, "hull");
  EXPECT_EQ(hull.stage(), 2);  // reads the propeller loading: after the propellers
  EnvironmentSample env;
  env.depth = 24.0;  // T/h 0.25
  const double u = 3.0, r = 0.004, L = 100, T = 6, rho = env.rho;
  const double fnh = u / std::sqrt(env.g * 24.0);
  EXPECT_NEAR(depth_froude(u, 24.0, env.g), fnh, 1e-15);
  Actuators act{{0.0}, {1.0}};
  ForceScratch scratch;
  scratch.resize(1);
  scratch.advance_angle[0] = units::deg(45);
  Vec6 nu = Vec6::Zero();
  nu[kSurge] = u;
  nu[kYaw] = r;
  const Vec6 f = hull.forces(input(nu, env, act), scratch);
  const double gamma = std::atan2(r * L / 2, u), wg = u * u + std::pow(r * L / 2, 2);
  const double q = 0.5 * rho * L * T;
  // Y'(gamma, Fn_h): sampled at 90 deg steps -> linear in gamma between 0 and 90 deg.
  const double y_lin = 0.1 * (gamma / units::deg(90)) * (1 + fnh);
  EXPECT_NEAR(f[kSway], q * wg * y_lin, 1e-9 * q * wg);
  // X'(beta = 0, eps = 45 deg) = -0.02 (1 + 0.01 * 45) halfway between the 0 and 90 deg rows.
  EXPECT_NEAR(f[kSurge], q * u * u * -0.02 * (1 + 0.45), 1e-9 * q * u * u);
  // N'(gamma) times the factor at (Fn_h, T/h 0.25): 1 + (Fn_h/0.4) (0.4 + 0.8)/2.
  const double factor = 1 + fnh / 0.4 * 0.6;
  // N'(gamma) linear between the 0 and 5 deg rows; T/h 0.25: x 1.5.
  const double n_base = -0.06 * std::sin(units::deg(5)) * (gamma / units::deg(5)) * 1.5;
  EXPECT_NEAR(f[kYaw], q * L * wg * n_base * factor, 1e-9 * std::abs(q * L * wg * n_base));
}

// Retardation (3.52)-(3.53): the instantaneous value, the kernel convolution, and a run.
TEST(TabularHull6Dof, RetardationFollowsItsFormulaAndKernel) {
  const auto ship = load_text(
      ship_xml(R"(<component type="tabular_hull">)" + sine_table("Y_beta", "beta", 0.3) + R"(
      <table name="retardation"><col name="T/h"/><col name="Z_udot"/><col name="Z_vdot"/>
        <col name="Z_rdot"/><col name="M_vdot"/><col name="M_rdot"/>
        <row>0; 1e-3; 2e-3; 3e-4; 4e-4; 5e-5</row></table>
      <table name="retardation_kernel"><col name="t" unit="s"/><col name="k" unit="1/s"/>
        <row>0; 0.2</row><row>5; 0.2</row></table></component>)"),
      "ret");
  const auto& hull = component(*ship, "hull");
  ASSERT_TRUE(hull.has_acceleration_forces());
  ASSERT_NE(hull.acceleration_kernel(), nullptr);
  EnvironmentSample env;
  Actuators act{{0.0}, {0.0}};
  Vec6 a;
  a << 0.01, -0.02, 0, 0, 0, 0.0003;
  const Vec6 f = hull.acceleration_forces(input(Vec6::Zero(), env, act), a);
  const double k3 = 0.5 * env.rho * 1e6, k4 = k3 * 100, k5 = k4 * 100;
  EXPECT_NEAR(f[kHeave], k3 * 1e-3 * 0.01 + k3 * 2e-3 * 0.02 + k4 * 3e-4 * 0.0003, 1e-6);
  EXPECT_NEAR(f[kPitch], k4 * 4e-4 * 0.02 + k5 * 5e-5 * 0.0003, 1e-4);
  EXPECT_EQ(f[kSurge], 0.0);
  // Box kernel 0.2 1/s over 5 s: a constant input for longer than 5 s gives itself; an input
  // that started 2 s ago (after zero) gives 2/5 of itself (trapezoids on 0.5 s samples).
  std::deque<std::pair<double, Vec6>> hist;
  Vec6 one = Vec6::Ones();
  for (int i = 0; i <= 40; ++i) hist.emplace_back(0.5 * i, one);
  EXPECT_NEAR(convolve_kernel(*hull.acceleration_kernel(), hist, 20.25, one)[0], 1.0, 1e-12);
  std::deque<std::pair<double, Vec6>> step;
  for (int i = 0; i <= 4; ++i) step.emplace_back(0.5 * i, one);
  EXPECT_NEAR(convolve_kernel(*hull.acceleration_kernel(), step, 2.0, one)[0], 0.4, 1e-12);
}

// ---- Propeller-induced hull forces (3.72)-(3.76) ----

TEST(TabularPropeller6Dof, InducedHullForcesFollowTheirFormula) {
  const auto ship = load_text(read_text(kSynthetic + "/ship.xml"), "prop");
  const auto* prop = dynamic_cast<const TabularPropeller*>(&component(*ship, "propeller1"));
  ASSERT_NE(prop, nullptr);
  EnvironmentSample env;
  env.depth = 12.0;  // T/h 0.5
  Actuators act{{0.0}, {2.0}};
  Vec6 nu = Vec6::Zero();
  nu[kSurge] = 4.0;
  nu[kSway] = -0.3;
  nu[kYaw] = 0.002;
  ForceScratch scratch;
  scratch.resize(1);
  ForceInput in = input(nu, env, act);
  in.t = 3.0;
  std::vector<Vec6> terms(2, Vec6::Zero());
  scratch.terms = terms.data();
  const Vec6 f = prop->forces(in, scratch);
  const double T_P = scratch.thrust[0], eps = scratch.advance_angle[0];
  const HydroAngles ang = hydrodynamic_angles(4.0, -0.3, 0.002, 100.0);
  // Y_P = K1 T_P (Y_PT(beta, eps) + Y_PT(gamma, eps)), K1 = 1.
  const double ypt =
      prop->induced[0][0](ang.beta, eps, 0.5) + prop->induced[0][1](ang.gamma, eps, 0.5);
  EXPECT_NEAR(terms[1][kSway], T_P * ypt, 1e-9 * std::abs(T_P));
  // Z_P = K3 T_P (...) + K2 T_P Z_PTA cos(omega t + phi_Z): omega 2 rad/s, Z_PTA 0.01, phi 0.
  const double zpt =
      prop->induced[1][0](ang.beta, eps, 0.5) + prop->induced[1][1](ang.gamma, eps, 0.5);
  EXPECT_NEAR(terms[1][kHeave], T_P * zpt + 0.5 * T_P * 0.01 * std::cos(2.0 * 3.0), 1e-9 * T_P);
  // M_P = L T_P (...) + K2 L T_P M_PTA cos(omega t + 90 deg).
  const double mpt =
      prop->induced[3][0](ang.beta, eps, 0.5) + prop->induced[3][1](ang.gamma, eps, 0.5);
  EXPECT_NEAR(terms[1][kPitch],
              100 * T_P * mpt + 0.5 * 100 * T_P * 0.002 * std::cos(6.0 + units::pi / 2),
              1e-9 * 100 * T_P);
  EXPECT_GT(std::abs(terms[1][kSway]), 1.0);
  EXPECT_LT((terms[0] + terms[1] - f).norm(), 1e-9 * f.norm());
  // |n / n_max| added mass: twice the rate, twice the added mass.
  Mat6 m1 = Mat6::Zero(), m2 = Mat6::Zero();
  prop->add_mass(in, m1);
  Actuators act2{{0.0}, {1.0}};
  prop->add_mass(input(nu, env, act2), m2);
  const double k3 = 0.5 * env.rho * 1e6;
  EXPECT_NEAR(m1(kSway, kSway), -(2.0 / 3.0) * (-1e-4 * 1.6) * k3, 1e-6 * k3);
  EXPECT_NEAR(m1(kSway, kSway), 2 * m2(kSway, kSway), 1e-9 * k3);
}

// ---- Rudder (3.77)-(3.82) ----

TEST(TabularRudder6Dof, XrIsFxUnlessTheFileGivesTheMmgFactorAndDragActsAlongTheInflow) {
  const std::string rudder_body = sine_table("C_N", "alpha", 2.5) + R"(
      <coeff name="a_H" value="0.3"/><coeff name="x_H" value="-0.45"/><coeff name="epsilon" value="1"/>
      <coeff name="kappa" value="0.5"/><coeff name="gamma_R_plus" value="0.5"/>
      <coeff name="gamma_R_minus" value="0.5"/><coeff name="l_R" value="-0.7"/>)";
  const std::string hull =
      R"(<component type="tabular_hull">)" + sine_table("Y_beta", "beta", 0.3) + "</component>";
  auto load = [&](const std::string& extra, const std::string& tag) {
    return load_text(ship_xml(hull + R"(<component type="tabular_rudder" rudder="1">)" +
                              rudder_body + extra + "</component>"),
                     tag);
  };
  const auto plain = load("", "plain");
  const auto mmg = load(R"(<coeff name="t_R" value="0.4"/>)", "mmg");
  const auto drag = load(sine_table("C_D", "alpha", 0.1, true), "drag");
  EnvironmentSample env;
  const double delta = units::deg(20);
  Actuators act{{delta}, {0.0}};
  Vec6 nu = Vec6::Zero();
  nu[kSurge] = 5.0;
  ForceScratch scratch;
  scratch.resize(1);
  const ForceInput in = input(nu, env, act);
  const Vec6 fp = component(*plain, "rudder1").forces(in, scratch);
  const Vec6 fm = component(*mmg, "rudder1").forces(in, scratch);
  // Straight ahead, no propeller: u_R = 5, v_R = 0, alpha = delta; F_N = 1/2 rho A U^2 C_N.
  const double fn = 0.5 * env.rho * 12 * 25 * 2.5 * std::sin(delta);
  EXPECT_NEAR(fp[kSurge], -fn * std::sin(delta), 1e-6 * fn);          // (3.77): X_R = F_X
  EXPECT_NEAR(fm[kSurge], -0.6 * fn * std::sin(delta), 1e-6 * fn);    // MMG form on request
  EXPECT_NEAR(fp[kSway], -1.3 * fn * std::cos(delta), 1e-6 * fn);     // (3.78)
  EXPECT_NEAR(fp[kRoll], 4.0 * fn * std::cos(delta), 1e-6 * fn * 4);  // (3.80), z_H = 0
  EXPECT_NEAR(fp[kPitch], 4.0 * fp[kSurge], 1e-6 * fn * 4);           // (3.81), z_HX = z_R
  EXPECT_NEAR(fp[kYaw], (-50 + 0.3 * -45) * -fn * std::cos(delta), 1e-6 * fn * 60);  // (3.82)
  EXPECT_NEAR(fm[kSway], fp[kSway], 1e-9 * fn);
  // Drag: D = 1/2 rho A U^2 C_D(alpha) along the inflow (here straight aft).
  const auto& rd = component(*drag, "rudder1");
  ASSERT_EQ(rd.term_names().size(), 2u);
  std::vector<Vec6> terms(2, Vec6::Zero());
  scratch.terms = terms.data();
  const Vec6 fd = rd.forces(in, scratch);
  const double d = 0.5 * env.rho * 12 * 25 * 0.1 * std::cos(delta);
  EXPECT_NEAR(terms[1][kSurge], -d, 1e-6 * d);
  EXPECT_NEAR(terms[1][kSway], 0.0, 1e-9);
  EXPECT_NEAR(fd[kSurge], fp[kSurge] - d, 1e-6 * d);
}

// ---- One place decides the heave/roll/pitch added mass and damping ----

TEST(TabularHull6Dof, AddedMassGivenTwiceIsRefusedAndMissingOneIsNamed) {
  const std::string hull = R"(<component type="tabular_hull">)" +
                           sine_table("Y_beta", "beta", 0.3) +
                           R"(<table name="added_mass"><col name="T/h"/><col name="Z_wdot"/>
        <row>0; -0.0134</row></table></component>)";
  const std::string twice = load_error(ship_xml(hull), "twice");
  EXPECT_NE(twice.find("heave added mass is given by both 'hull' and 'hydrostatics'"),
            std::string::npos)
      << twice;
  const std::string hydro_without_heave = R"(<component type="hydrostatics">
      <coeff name="roll_added_inertia" value="0.2"/>
      <coeff name="pitch_added_inertia" value="1.0"/> <coeff name="heave_damping" value="0.2"/>
      <coeff name="roll_damping" value="0.05"/> <coeff name="pitch_damping" value="0.2"/>
    </component>)";
  EXPECT_NO_THROW(load_text(ship_xml(hull, hydro_without_heave), "once"));
  const std::string plain_hull =
      R"(<component type="tabular_hull">)" + sine_table("Y_beta", "beta", 0.3) + "</component>";
  const std::string none = load_error(ship_xml(plain_hull, hydro_without_heave), "none");
  EXPECT_NE(none.find("missing required field 'heave_added_mass'"), std::string::npos) << none;
}

// ---- The synthetic full 6-DOF ship ----

TEST(Synthetic6Dof, EveryTableGroupIsPresentAndTheTermsAreNamedInTheOutput) {
  const auto ship = load_ship(kSynthetic);
  const auto* hull = dynamic_cast<const TabularHull*>(ship->find_component("hull"));
  ASSERT_NE(hull, nullptr);
  for (int d = 0; d < 6; ++d)
    for (int a = 0; a < 3; ++a) EXPECT_FALSE(hull->tables[d][a].empty()) << d << " " << a;
  for (const auto& t : hull->added_mass) EXPECT_FALSE(t.empty());
  for (const auto& t : hull->damping) EXPECT_FALSE(t.empty());
  for (const auto& t : hull->retardation) EXPECT_FALSE(t.empty());
  EXPECT_FALSE(hull->retardation_kernel.empty());
  EXPECT_EQ(hull->term_names(),
            (std::vector<std::string>{"beta", "gamma", "chi", "damping", "retardation"}));
  const auto* prop = dynamic_cast<const TabularPropeller*>(ship->find_component("propeller1"));
  ASSERT_NE(prop, nullptr);
  for (const auto& d : prop->induced)
    for (const auto& t : d) EXPECT_FALSE(t.empty());
  EXPECT_EQ(ship->find_component("rudder1")->term_names().size(), 2u);
  EXPECT_EQ(ship->find_component("hydrostatics")->provides(), 0u);  // all from the hull
}

namespace {
RunOutput synthetic_zigzag(double first_rudder_deg, double duration) {
  Scenario s;
  s.ship = kSynthetic;
  s.pilot = read_autopilot(io::parse_xml(
                               R"(<autopilot><coeff name="type_auto" type="string" value="ZIGZAG"/>
      <coeff name="roerstand" unit="deg" value=")" +
                                   std::to_string(-first_rudder_deg) + R"("/>
      <coeff name="heading_change" unit="deg" value="10"/></autopilot>)",
                               "zigzag"),
                           ".");
  s.environment = uniform_environment(12.0, std::nullopt);  // T/h 0.5
  s.speed = units::kn(8);
  s.duration = duration;
  return run_scenario(s);
}
}  // namespace

// The full ship sails a zigzag in shallow water: finite, every term column in the output, the
// retardation and propeller-induced terms non-zero; and port/starboard mirror symmetry: the
// zigzag to port is the mirror image of the one to starboard. (Slow: two runs with the 30 s
// retardation kernel, ~20 s at -O1 on a loaded machine.)
TEST(Synthetic6DofSlow, ZigzagRunsAndIsTheMirrorImageOfItsPortTwin) {
  const RunOutput sb = synthetic_zigzag(10, 300);
  const RunOutput ps = synthetic_zigzag(-10, 300);
  ASSERT_TRUE(sb.result.failure.empty()) << sb.result.failure;
  const auto& tr = sb.result.trajectory;
  for (const char* c :
       {"X_hull_beta", "K_hull_damping", "Z_hull_retardation", "N_hull_chi", "Y_propeller1_hull",
        "Z_propeller1_thrust", "X_rudder1_drag", "Y_rudder1_lift"})
    EXPECT_TRUE(tr.has(c)) << c;
  double ret = 0, ind = 0;
  for (double v : tr.series("Z_hull_retardation")) ret = std::max(ret, std::abs(v));
  for (double v : tr.series("Y_propeller1_hull")) ind = std::max(ind, std::abs(v));
  EXPECT_GT(ret, 0.0);
  EXPECT_GT(ind, 0.0);
  const auto y1 = tr.series("y"), y2 = ps.result.trajectory.series("y");
  const auto r1 = tr.series("roll"), r2 = ps.result.trajectory.series("roll");
  const auto z1 = tr.series("z"), z2 = ps.result.trajectory.series("z");
  ASSERT_EQ(y1.size(), y2.size());
  double ymax = 0, rmax = 0;
  for (std::size_t i = 0; i < y1.size(); ++i) {
    ymax = std::max(ymax, std::abs(y1[i]));
    rmax = std::max(rmax, std::abs(r1[i]));
    EXPECT_NEAR(y1[i], -y2[i], 1e-6 * (1 + std::abs(y1[i]))) << i;
    EXPECT_NEAR(r1[i], -r2[i], 1e-6 * (1 + std::abs(r1[i]))) << i;
    EXPECT_NEAR(z1[i], z2[i], 1e-9 + 1e-6 * std::abs(z1[i])) << i;
  }
  EXPECT_GT(ymax, 10.0);  // it did zigzag
  EXPECT_GT(rmax, 0.01);  // and heeled (deg)
}

// All tables zero except one: a ship whose only heave term is the hull's Z_w damping decays in
// heave as the damped oscillator it makes, z'' (m + A) + B z' + C z = 0: log decrement
// 2 pi zeta / sqrt(1 - zeta^2), zeta = B / (2 sqrt(C (m + A))).
TEST(Synthetic6Dof, HeaveDecayWithOnlyTheZwTermIsItsDampedOscillator) {
  const double zw = -0.02, za = -0.0134;
  const std::string hull = R"(<component type="tabular_hull">)" +
                           sine_table("Y_beta", "beta", 0.0) +
                           R"(<table name="added_mass"><col name="T/h"/><col name="Z_wdot"/>
        <row>0; )" + std::to_string(za) +
                           R"(</row></table><table name="damping"><col name="T/h"/><col name="Z_w"/>
        <row>0; )" + std::to_string(zw) +
                           R"(</row></table></component>)";
  const std::string hydro = R"(<component type="hydrostatics">
      <coeff name="roll_added_inertia" value="0.2"/> <coeff name="pitch_added_inertia" value="1.0"/>
      <coeff name="roll_damping" value="0.05"/> <coeff name="pitch_damping" value="0.2"/>
    </component>)";
  const auto ship = load_text(ship_xml(hull, hydro), "heave");
  UniformEnvironment env;
  ShipDynamics dyn(*ship, env);
  const double L = 100, rho = 1025, g = 9.80665;
  const double m = rho * 6720, A = -za * 0.5 * rho * L * L * L;
  const double C = rho * g * 1280, B = -zw * 0.5 * rho * L * L * std::sqrt(g * L);
  const double zeta = B / (2 * std::sqrt(C * (m + A)));
  // RK4 by hand at a small step from z = 0.5 m, at rest, no actuators acting.
  StateVector x = StateVector::Zero(), k1, k2, k3, k4;
  x[kHeave] = 0.5;
  const Actuators act{{0.0}, {0.0}};
  const double h = 0.01;
  std::vector<double> peaks;
  double zp = x[kHeave], zpp = zp;
  for (int i = 0; i < 6000 && peaks.size() < 3; ++i) {
    dyn.derivative(0, x, act, k1);
    dyn.derivative(0, x + 0.5 * h * k1, act, k2);
    dyn.derivative(0, x + 0.5 * h * k2, act, k3);
    dyn.derivative(0, x + h * k3, act, k4);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    if (zp > zpp && zp > x[kHeave] && i > 2) peaks.push_back(zp);
    zpp = zp;
    zp = x[kHeave];
  }
  ASSERT_EQ(peaks.size(), 3u);
  const double decrement = std::log(peaks[1] / peaks[2]);
  EXPECT_NEAR(decrement, 2 * units::pi * zeta / std::sqrt(1 - zeta * zeta), 2e-3);
  EXPECT_GT(zeta, 0.05);
}

// ---- Lateral thruster ----

// A bow thruster at rest: Y = T_bollard (n/n_max)|n/n_max|, N = x_T Y, K = -z_T Y; with forward
// speed the table's effectiveness f(U / u_jet), u_jet = sqrt(T / (rho pi D^2 / 4)).
TEST(LateralThruster, SideForceFollowsTheBollardThrustAndTheSpeedFactor) {
  std::string xml = ship_xml(
      R"(<component type="tabular_hull">)" + sine_table("Y_beta", "beta", 0.3) +
      sine_table("X_beta", "beta", -0.02, true) + R"(</component>
      <component type="tabular_propeller" propeller="1">)" +
      sine_table("CT_star", "eps", 0.2, true) + sine_table("thrust_deduction", "eps", 0.0) +
      R"(<coeff name="w" value="0.3"/></component>
      <component type="lateral_thruster" propeller="2">
        <coeff name="bollard_thrust" unit="N" value="200000"/>
        <table name="speed_factor"><col name="U/u_jet"/><col name="factor"/>
          <row>0; 1</row><row>1; 0.5</row><row>3; 0.5</row></table>
      </component>)");
  const std::string second = R"(<propeller id="2"><coeff name="x" unit="m" value="40"/>
      <coeff name="z" unit="m" value="4"/><coeff name="diameter" unit="m" value="2"/>
      <coeff name="max_rps" unit="rps" value="5"/><coeff name="kind" type="string" value="bow"/>
    </propeller>)";
  xml.insert(xml.find("</propeller>") + 12, second);
  const auto ship = load_text(xml, "bow");
  ASSERT_EQ(ship->propellers.size(), 2u);
  EXPECT_FALSE(ship->propellers[1].is_main());
  const auto& bow = component(*ship, "bow_thruster2");
  EnvironmentSample env;
  Actuators act{{0.0}, {0.0, -2.5}};
  ForceScratch scratch;
  scratch.resize(2);
  const Vec6 f0 = bow.forces(input(Vec6::Zero(), env, act), scratch);
  EXPECT_NEAR(f0[kSway], -200e3 * 0.25, 1e-6);  // half rate to port: a quarter of the thrust
  EXPECT_NEAR(f0[kYaw], 40 * f0[kSway], 1e-6);
  EXPECT_NEAR(f0[kRoll], -4 * f0[kSway], 1e-6);
  const double u_jet = std::sqrt(50e3 / (env.rho * units::pi));  // A = pi m2
  Vec6 nu = Vec6::Zero();
  nu[kSurge] = 0.5 * u_jet;
  const Vec6 f1 = bow.forces(input(nu, env, act), scratch);
  EXPECT_NEAR(f1[kSway], 0.75 * f0[kSway], 1e-9 * 50e3);
  // Self-propulsion leaves the thruster idle.
  UniformEnvironment uenv;
  const SteadyApproach a = steady_approach(*ship, uenv, 3.0);
  EXPECT_GT(a.init.actuators.rps[0], 0.0);
  EXPECT_EQ(a.init.actuators.rps[1], 0.0);
  EXPECT_NE(load_error(xml.replace(xml.find("value=\"bow\""), 11, "value=\"aft\""), "bad"),
            "no error");
}
