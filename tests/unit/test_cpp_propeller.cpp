// Controllable-pitch propellers (thesis 10.2.2.2: "telegraafpositie bij CPP-propellers"): the
// equivalent advance angle of the tabular propeller (docs/tabular_model.md, "Controllable
// pitch"), the telegraph position -> pitch mapping of the autopilot and manoeuvre files, the
// pitch actuator, the self-propulsion pitch, and the named errors of a ship or file that cannot
// be run with a CPP.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "ftsim/autopilot/io/autopilot_config.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/environment/environment.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/manoeuvres/manoeuvre_spec.hpp"
#include "ftsim/model/tabular_propeller.hpp"
#include "ftsim/scenario/run_plan.hpp"
#include "ftsim/scenario/scenario_reader.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "ftsim/sim/actuators.hpp"
#include "ftsim/sim/steady_state.hpp"

using namespace ftsim;

namespace {

const std::string kRoot = FTSIM_SOURCE_DIR;
const std::string kCppShip = kRoot + "/tests/data/kvlcc2_cpp";

std::string num(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

/// C_T*(eps) = 0.3 sin(30 deg - eps), rows every 5 deg (zero at eps = 30 deg, on a row).
double ct_of(double eps_deg) { return 0.3 * std::sin(units::deg(30.0 - eps_deg)); }
/// thrust deduction f(eps) = 0.2 + 0.05 cos(eps).
double td_of(double eps_deg) { return 0.2 + 0.05 * std::cos(units::deg(eps_deg)); }

std::string table(const std::string& name, double (*f)(double)) {
  std::string s =
      "<table name=\"" + name + "\"><col name=\"eps\" unit=\"deg\"/><col name=\"T/h=0\"/>";
  for (int a = -180; a <= 180; a += 5)
    s += "<row>" + std::to_string(a) + "; " + num(f(a == 180 ? -180 : a)) + "</row>";
  return s + "</table>";
}

/// A small ship (L 100 m) with one propeller (D 4 m) and the synthetic tables above; `pitch`
/// goes into the propeller entry, `engine` after it.
std::string ship_xml(const std::string& pitch, const std::string& engine) {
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
      <coeff name="diameter" unit="m" value="4"/><coeff name="max_rps" unit="rps" value="3"/>)" +
         pitch + "</propeller>" + engine + R"(
    <component type="tabular_propeller" propeller="1">)" +
         table("CT_star", ct_of) + table("thrust_deduction", td_of) +
         R"(<coeff name="w" value="0.3"/><coeff name="xi1" value="0.1"/></component></ship>)";
}

const std::string kCppLines = R"(<coeff name="pitch_control" type="string" value="cpp"/>
      <coeff name="design_pitch_ratio" value="1.0"/><coeff name="shaft_rps" unit="rps" value="2"/>)";
const std::string kEngine = R"(<engine><table name="telegraph">
      <col name="position"/><col name="pitch_ratio"/>
      <row>1; 1.0</row><row>2; 0.5</row><row>3; 0</row><row>4; -0.5</row></table></engine>)";

std::shared_ptr<const ShipModel> load_text(const std::string& xml, const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string path =
      std::string(FTSIM_BINARY_DIR) + "/cpp_" + tag + "_" + info->name() + ".xml";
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

/// `xml` with the first `from` replaced by `to`.
std::string edit(std::string xml, const std::string& from, const std::string& to) {
  const auto at = xml.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) xml.replace(at, from.size(), to);
  return xml;
}

Vec6 propeller_force(const ShipModel& m, const Vec6& nu_r, const Actuators& act,
                     ForceScratch* out = nullptr) {
  EnvironmentSample env;
  ForceInput in;
  in.nu_r = nu_r;
  in.nu = nu_r;
  in.env = &env;
  in.act = &act;
  ForceScratch scratch;
  scratch.resize(m.propellers.size());
  const Vec6 f = m.find_component("propeller1")->forces(in, scratch);
  if (out) *out = scratch;
  return f;
}

Vec6 surge(double u, double v = 0.0, double r = 0.0) {
  Vec6 nu = Vec6::Zero();
  nu[kSurge] = u;
  nu[kSway] = v;
  nu[kYaw] = r;
  return nu;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

// At its design pitch a CPP is the fixed-pitch propeller of its tables: the same force, bit for
// bit, in every quadrant (the equivalent angle is eps* + 0).
TEST(CppPropeller, AtDesignPitchTheForceIsExactlyTheFixedPitchOne) {
  const auto fixed = load_text(ship_xml("", ""), "fixed");
  const auto cpp = load_text(ship_xml(kCppLines, kEngine), "cpp");
  ASSERT_TRUE(cpp->has_cpp());
  ASSERT_FALSE(fixed->has_cpp());
  for (double u : {-3.0, 0.0, 2.0, 6.0})
    for (double v : {-0.5, 0.0, 0.7})
      for (double n : {-2.0, 0.5, 2.0}) {
        const Actuators a{{0.0}, {n}, {1.0}};
        const Vec6 ff = propeller_force(*fixed, surge(u, v, 0.002), a);
        const Vec6 fc = propeller_force(*cpp, surge(u, v, 0.002), a);
        for (int k = 0; k < 6; ++k) EXPECT_EQ(ff[k], fc[k]) << u << " " << v << " " << n;
      }
  // The shipped tabular KVLCC2 and its CPP variant (tests/data/kvlcc2_cpp) in deep water.
  const auto k_fixed = load_ship(kRoot + "/config/ships/kvlcc2");
  const auto k_cpp = load_ship(kCppShip);
  const Actuators a{{0.0}, {1.6}, {0.721}};
  for (double u : {3.0, 7.0, 8.5}) {
    const Vec6 ff = propeller_force(*k_fixed, surge(u, 0.2), a);
    const Vec6 fc = propeller_force(*k_cpp, surge(u, 0.2), a);
    for (int k = 0; k < 6; ++k) EXPECT_EQ(ff[k], fc[k]) << u;
  }
}

// Off design, the tables are read at eps* + phi(P/D_design) - phi(P/D), phi(x) = atan(x/(0.7 pi)):
// the thrust and the thrust deduction against a computation by hand (linear interpolation
// between the 5-degree rows of the synthetic tables).
TEST(CppPropeller, PitchShiftsTheAdvanceAngleAsComputedByHand) {
  const auto cpp = load_text(ship_xml(kCppLines, kEngine), "cpp");
  const double n = 2.0, D = 4.0, rho = 1025.0, u = 5.0, w = 0.3, pd = 0.5;
  const double u_p = u * (1 - w);
  const double vt = 0.7 * units::pi * n * D;
  const double eps = std::atan2(u_p, vt);
  const double shift = std::atan(1.0 / (0.7 * units::pi)) - std::atan(pd / (0.7 * units::pi));
  EXPECT_NEAR(units::to_deg(shift), 24.4526 - 12.8092, 1e-3);  // 11.64 deg
  const double e_deg = units::to_deg(eps + shift);
  auto interp = [&](double (*f)(double)) {
    const double lo = 5.0 * std::floor(e_deg / 5.0);
    return f(lo) + (e_deg - lo) / 5.0 * (f(lo + 5.0) - f(lo));
  };
  const double T = interp(ct_of) * 0.5 * rho * (u_p * u_p + vt * vt) * 0.25 * units::pi * D * D;
  const double t = interp(td_of);  // quadrant 1, v = 0: no xi1 term
  ForceScratch sc;
  const Vec6 f = propeller_force(*cpp, surge(u), Actuators{{0.0}, {n}, {pd}}, &sc);
  EXPECT_NEAR(sc.thrust[0], T, 1e-9 * std::abs(T));
  EXPECT_NEAR(f[kSurge], (1 - t) * T, 1e-9 * std::abs(T));
  EXPECT_NEAR(sc.advance_angle[0], eps + shift, 1e-14);  // the loading angle the hull reads
  EXPECT_NEAR(cpp_equivalent_advance_angle(eps, 1.0, pd), eps + shift, 1e-15);
  EXPECT_NEAR(blade_pitch_angle(1.0), std::atan(1.0 / (0.7 * units::pi)), 1e-15);
  // Lower pitch at the same advance: less thrust.
  const Vec6 f_design = propeller_force(*cpp, surge(u), Actuators{{0.0}, {n}, {1.0}});
  EXPECT_LT(f[kSurge], f_design[kSurge]);
}

// With the rate positive, the thrust changes sign where the pitch goes astern far enough: at
// bollard (eps* = 0) C_T*(phi_d - phi(P/D)) = 0.3 sin(30 deg - phi_d + phi) vanishes at
// phi(P/D) = phi_d - 30 deg, P/D_0 = 0.7 pi tan(phi_d - 30 deg) = -0.2136 for P/D_d = 1.
TEST(CppPropeller, AsternPitchReversesTheThrustAtAPositiveRate) {
  const auto cpp = load_text(ship_xml(kCppLines, kEngine), "cpp");
  auto bollard = [&](double pd) {
    ForceScratch sc;
    propeller_force(*cpp, surge(0.0), Actuators{{0.0}, {2.0}, {pd}}, &sc);
    return sc.thrust[0];
  };
  EXPECT_GT(bollard(1.0), 0.0);
  EXPECT_GT(bollard(0.0), 0.0);
  EXPECT_LT(bollard(-0.5), 0.0);  // astern pitch, shaft still turning ahead
  const double pd0 =
      0.7 * units::pi * std::tan(std::atan(1.0 / (0.7 * units::pi)) - units::deg(30.0));
  EXPECT_NEAR(pd0, -0.2136, 1e-4);
  double lo = -0.5, hi = 0.0;
  for (int i = 0; i < 60; ++i) (bollard(0.5 * (lo + hi)) > 0 ? hi : lo) = 0.5 * (lo + hi);
  EXPECT_NEAR(0.5 * (lo + hi), pd0, 1e-9);
  // Ahead at speed, zero pitch windmills (drag), the full ahead pitch pushes.
  ForceScratch sc;
  propeller_force(*cpp, surge(5.0), Actuators{{0.0}, {2.0}, {0.0}}, &sc);
  EXPECT_LT(sc.thrust[0], 0.0);
}

TEST(CppPropeller, TelegraphPositionsMapToTheirPitchRatios) {
  const auto ship = load_ship(kCppShip);
  const SourceLocation w{"ap.xml", 7, "column 'toeren'"};
  EXPECT_EQ(ship->telegraph_pitch_ratio(1, w), 0.721);
  EXPECT_EQ(ship->telegraph_pitch_ratio(3, w), 0.40);
  EXPECT_EQ(ship->telegraph_pitch_ratio(6, w), -0.45);
  EXPECT_EQ(ship->telegraph_pitch_ratio(2.0, w), 0.55);
  EXPECT_EQ(ship->propellers[0].shaft_rps, 1.6);  // 96 rpm
  for (const auto& t : ship->telegraph) EXPECT_EQ(t.rps, 1.6);
  // An autopilot's thruster block as printed (thesis 10.2.2.2): the cell is a position.
  const auto cfg = autopilot::read_autopilot_config(io::parse_xml(R"(<autopilot>
    <coeff name="type_auto" type="string" value="COURSECONTROL"/>
    <coeff name="Heading" unit="deg" value="0"/>
    <coeff name="AANTAL_THRUSTERS" type="integer" value="1"/>
    <col name="toeren" type="real" unit="omw/s"/>
    <row>1; 2 ; 0</row>
    <coeff name="ControllerType" type="integer" value="0"/><coeff name="COURSECONTROL_P" value="1"/><coeff name="COURSECONTROL_I" value="0"/>
    <coeff name="COURSECONTROL_D" value="10"/></autopilot>)",
                                                                  "ap.xml"));
  autopilot::check_against_ship(cfg, *ship);
  const auto o = autopilot::thruster_orders(cfg, *ship);
  ASSERT_EQ(o.pitch.size(), 1u);
  EXPECT_EQ(o.pitch[0], 0.55);
  EXPECT_EQ(o.rps[0], 1.6);
  // A manoeuvre file's toeren rows likewise; ACCELERATION orders that pitch.
  const auto acc = manoeuvres::read_acceleration(io::parse_xml(R"(<autopilot>
    <coeff name="type_auto" type="string" value="ACCELERATION"/>
    <col name="nr"/><col name="toeren" unit="rps"/><row>1; 2</row></autopilot>)",
                                                               "acc.xml"),
                                                 ship.get());
  ASSERT_TRUE(acc.target_pitch_ratio.has_value());
  EXPECT_EQ(*acc.target_pitch_ratio, 0.55);
  EXPECT_EQ(acc.target_rps, 1.6);
  EXPECT_EQ(acc.common.telegraph, std::vector<int>{2});
  // ... and writes the position back (to_xml), which reads again to the same order.
  const auto again =
      manoeuvres::read_acceleration(io::parse_xml(acc.to_xml(), "w.xml"), ship.get());
  EXPECT_EQ(again.target_pitch_ratio, acc.target_pitch_ratio);
  // A fixed-pitch ship reads the same cell as a rate.
  const auto fixed = load_ship(kRoot + "/config/ships/kvlcc2");
  autopilot::check_against_ship(cfg, *fixed);
  const auto of = autopilot::thruster_orders(cfg, *fixed);
  EXPECT_TRUE(of.pitch.empty());
  EXPECT_EQ(of.rps[0], 2.0);
}

TEST(CppPropeller, BadTelegraphPositionsNameTheValidOnes) {
  const auto ship = load_ship(kCppShip);
  const SourceLocation w{"ap.xml", 7, "column 'toeren'"};
  const std::string e7 = error_of([&] { ship->telegraph_pitch_ratio(7, w); });
  EXPECT_NE(e7.find("ap.xml:7: column 'toeren': telegraph position 7 is not in the ship's "
                    "telegraph table"),
            std::string::npos)
      << e7;
  EXPECT_NE(e7.find("1 (P/D 0.721), 2 (P/D 0.55), 3 (P/D 0.4), 4 (P/D 0.3), 5 (P/D 0), "
                    "6 (P/D -0.45)"),
            std::string::npos)
      << e7;
  const std::string e_rate = error_of([&] { ship->telegraph_pitch_ratio(1.0373, w); });
  EXPECT_NE(e_rate.find("is not a whole number"), std::string::npos) << e_rate;
  EXPECT_NE(e_rate.find("not a rate"), std::string::npos) << e_rate;
  // Through the autopilot reader, with the row's line.
  const auto cfg = autopilot::read_autopilot_config(io::parse_xml(R"(<autopilot>
    <coeff name="type_auto" type="string" value="COURSECONTROL"/>
    <coeff name="Heading" unit="deg" value="0"/>
    <coeff name="AANTAL_THRUSTERS" type="integer" value="1"/>
    <col name="toeren" type="real" unit="omw/s"/>
    <row>1; 1.0373 ; 0</row>
    <coeff name="ControllerType" type="integer" value="0"/><coeff name="COURSECONTROL_P" value="1"/><coeff name="COURSECONTROL_I" value="0"/>
    <coeff name="COURSECONTROL_D" value="10"/></autopilot>)",
                                                                  "ap.xml"));
  const std::string e = error_of([&] { autopilot::thruster_orders(cfg, *ship); });
  EXPECT_NE(e.find("ap.xml:6: table row 1, column 'toeren': telegraph position 1.037300 is not "
                   "a whole number"),
            std::string::npos)
      << e;
  // A manoeuvre file: ACCELERATION with a rate field, STOP without toeren rows.
  const std::string e_acc = error_of([&] {
    manoeuvres::read_acceleration(io::parse_xml(R"(<autopilot>
      <coeff name="type_auto" type="string" value="ACCELERATION"/>
      <coeff name="rps" value="1.2"/></autopilot>)",
                                                "acc.xml"),
                                  ship.get());
  });
  EXPECT_NE(e_acc.find("acc.xml:3: coeff 'rps'"), std::string::npos) << e_acc;
  EXPECT_NE(e_acc.find("controllable-pitch at a constant shaft rate"), std::string::npos) << e_acc;
  const std::string e_stop = error_of([&] {
    manoeuvres::read_stop(io::parse_xml(R"(<autopilot>
      <coeff name="type_auto" type="string" value="STOP"/></autopilot>)",
                                        "stop.xml"),
                          ship.get());
  });
  EXPECT_NE(e_stop.find("STOP on a ship with controllable-pitch propellers needs the toeren "
                        "rows with a telegraph position"),
            std::string::npos)
      << e_stop;
}

TEST(CppPropeller, MissingPiecesOfACppShipAreNamed) {
  const std::string good = ship_xml(kCppLines, kEngine);
  EXPECT_EQ(load_error(good, "good"), "no error");
  auto has = [](const std::string& e, const std::string& what) {
    return e.find(what) != std::string::npos;
  };
  std::string e = load_error(edit(good, "value=\"cpp\"", "value=\"cpq\""), "typo");
  EXPECT_TRUE(has(e, "pitch_control must be 'fixed' or 'cpp'") && has(e, "did you mean 'cpp'"))
      << e;
  e = load_error(edit(good, "<coeff name=\"design_pitch_ratio\" value=\"1.0\"/>", ""), "nopd");
  EXPECT_TRUE(has(e, "missing required field 'design_pitch_ratio'")) << e;
  e = load_error(edit(good, "<coeff name=\"shaft_rps\" unit=\"rps\" value=\"2\"/>", ""), "norps");
  EXPECT_TRUE(has(e, "missing required field 'shaft_rps'")) << e;
  e = load_error(edit(good, "value=\"2\"/>", "value=\"4\"/>"), "fast");
  EXPECT_TRUE(has(e, "shaft_rps must be > 0 and <= max_rps")) << e;
  e = load_error(ship_xml(kCppLines, ""), "noengine");
  EXPECT_TRUE(has(e, "needs an <engine> telegraph table with a pitch_ratio column")) << e;
  e = load_error(ship_xml("", kEngine), "fixedengine");
  EXPECT_TRUE(has(e, "pitch_ratio column but no propeller has pitch_control cpp")) << e;
  e = load_error(ship_xml("<coeff name=\"shaft_rps\" value=\"2\"/>", ""), "forgot");
  EXPECT_TRUE(has(e, "shaft_rps is a field of a controllable-pitch propeller")) << e;
  e = load_error(edit(good, "<row>2; 0.5</row>", "<row>1; 0.5</row>"), "twice");
  EXPECT_TRUE(has(e, "telegraph position 1 given twice")) << e;
  std::string comb = edit(good, "<col name=\"pitch_ratio\"/>",
                          "<col name=\"pitch_ratio\"/><col name=\"rpm_full\" unit=\"rpm\"/>");
  comb = edit(comb, "<row>1; 1.0</row><row>2; 0.5</row><row>3; 0</row><row>4; -0.5</row>",
              "<row>1; 1.0; 120</row><row>2; 0.5; 100</row><row>3; 0; 120</row>"
              "<row>4; -0.5; 120</row>");
  e = load_error(comb, "combinator");
  EXPECT_TRUE(has(e, "telegraph position 2 gives rpm_full 100") && has(e, "combinator")) << e;
  EXPECT_EQ(load_error(edit(comb, "; 100</row>", "; 120</row>"), "shaft"), "no error");
  e = load_error(edit(good, "<component type=\"tabular_propeller\" propeller=\"1\">",
                      "<component type=\"tabular_propeller\" propeller=\"1\"><table "
                      "name=\"induced_added_mass\"><col name=\"T/h\"/><col "
                      "name=\"Y_vdot_n\"/><row>0; 0.01</row></table>"),
                 "induced");
  EXPECT_TRUE(has(e, "not modelled for pitch_control cpp")) << e;
  // The MMG propeller: K_T(J) is a first-quadrant fit.
  std::string mmg = good.substr(0, good.find("<component type=\"tabular_propeller\""));
  mmg += R"(<component type="mmg_propeller" propeller="1"><coeff name="t_P" value="0.2"/>
    <coeff name="w_P0" value="0.3"/><coeff name="k0" value="0.3"/><coeff name="k1" value="-0.3"/>
    <coeff name="k2" value="-0.1"/><coeff name="C1" value="2"/><coeff name="C2_pos" value="1.6"/>
    <coeff name="C2_neg" value="1.1"/></component></ship>)";
  e = load_error(mmg, "mmg");
  EXPECT_TRUE(has(e, "controllable pitch needs a tabular_propeller")) << e;
  // A bow thruster cannot be a CPP.
  e = load_error(edit(good, kCppLines,
                      kCppLines + "<coeff name=\"kind\" type=\"string\" "
                                  "value=\"bow\"/>"),
                 "bow");
  EXPECT_TRUE(has(e, "pitch_control cpp is for main propellers")) << e;
}

// The pitch moves to its order at max_pitch_rate; the shaft turns at its constant rate, and an
// order of another rate is refused (no pilot may set it).
TEST(CppPropeller, PitchMovesAtItsRateAndTheShaftRateIsHeld) {
  const auto ship = load_ship(kCppShip);
  EXPECT_EQ(ship->propellers[0].max_pitch_rate, 0.1);
  const auto defaults = load_text(ship_xml(kCppLines, kEngine), "cpp");
  EXPECT_NEAR(defaults->propellers[0].max_pitch_rate, kDefaultMaxPitchRate, 1e-15);
  ActuatorLayer layer(*ship, Actuators{{0.0}, {1.6}, {0.3}});
  Actuators a;
  for (int i = 0; i < 10; ++i) a = layer.step(0.1 * i, 0.1, {0.0}, {2}, {1.6}, {0.721});
  EXPECT_NEAR(a.pitch[0], 0.4, 1e-12);  // 1 s at 0.1 P/D per second
  EXPECT_EQ(a.rps[0], 1.6);
  for (int i = 0; i < 50; ++i) a = layer.step(1 + 0.1 * i, 0.1, {0.0}, {2}, {1.6}, {0.721});
  EXPECT_EQ(a.pitch[0], 0.721);
  EXPECT_THROW(layer.step(6, 0.1, {0.0}, {2}, {1.2}, {0.721}), SimulationError);
  EXPECT_THROW(ActuatorLayer(*ship, Actuators{{0.0}, {1.6}}), SimulationError);  // no pitch
}

// Self-propulsion of a CPP ship is a pitch at the shaft rate; a given rate is refused.
TEST(CppPropeller, SelfPropulsionIsAPitchAtTheShaftRate) {
  const auto ship = load_ship(kCppShip);
  UniformEnvironment env;
  const SteadyApproach a = steady_approach(*ship, env, units::kn(12));
  ASSERT_TRUE(a.pitch_ratio.has_value());
  EXPECT_GT(*a.pitch_ratio, 0.3);
  EXPECT_LT(*a.pitch_ratio, 0.721);
  EXPECT_EQ(a.rps, 1.6);
  EXPECT_EQ(a.init.actuators.rps[0], 1.6);
  EXPECT_EQ(a.init.actuators.pitch[0], *a.pitch_ratio);
  EXPECT_NEAR(surge_acceleration(*ship, env, a.init.state, *a.pitch_ratio), 0.0, 1e-8);
  EXPECT_EQ(self_propulsion_pitch(*ship, env, units::kn(12)), *a.pitch_ratio);
  EXPECT_NE(
      error_of([&] { steady_approach(*ship, env, units::kn(12), 1.2); }).find("drop the rate"),
      std::string::npos);
  EXPECT_NE(error_of([&] {
              self_propulsion_rps(*ship, env, units::kn(12));
            }).find("its self-propulsion is a pitch"),
            std::string::npos);
}

// What cannot act on a CPP is a named error: the PI speed controller (it orders a rate), the
// prescience controller VOLG_BAAN, a scenario's approach rate.
TEST(CppPropeller, RateOrdersOnACppShipAreNamedErrors) {
  auto run = [&](const std::string& body) {
    return error_of([&] {
      Scenario s;
      s.ship = kCppShip;
      s.pilot = read_autopilot(io::parse_xml("<autopilot>" + body + "</autopilot>", "ap.xml"), ".");
      s.speed = units::kn(10);
      s.duration = 5;
      run_scenario(s);
    });
  };
  const std::string course = R"(<coeff name="type_auto" type="string" value="COURSECONTROL"/>
    <coeff name="Heading" unit="deg" value="0"/>
    <coeff name="ControllerType" type="integer" value="0"/><coeff name="COURSECONTROL_P" value="1"/><coeff name="COURSECONTROL_I" value="0"/>
    <coeff name="COURSECONTROL_D" value="10"/>)";
  EXPECT_EQ(run(course), "no error");
  const std::string e = run(course + R"(<coeff name="SpeedControl" type="integer" value="1"/>
    <col name="auto_positie" unit="m"/><col name="auto_snelheid" unit="m/s"/><row>0; 5</row>
    <coeff name="Psnelheid" value="1"/><coeff name="Isnelheid" value="0.1"/>
    <coeff name="Zelfpropulsie" value="4"/><coeff name="Vtrigger" value="0.05"/>
    <coeff name="Nlimiter" value="1.1"/><coeff name="Nlimiterlow" value="0.9"/>)");
  EXPECT_NE(e.find("ap.xml:4: coeff 'SpeedControl': SpeedControl 1 orders a propeller rate"),
            std::string::npos)
      << e;
  const std::string v = run(R"(<coeff name="type_auto" type="string" value="VOLG_BAAN"/>
    <coeff name="vaarlengte" value="1000"/><coeff name="PMTC_Setting" type="integer" value="1"/>
    <coeff name="track" type="string" value=")" +
                            kRoot + R"(/tracks/straight_line.xml"/>)");
  EXPECT_NE(v.find("the prescience controller is not modelled for controllable pitch"),
            std::string::npos)
      << v;
  const std::string r = error_of([&] {
    Scenario s;
    s.ship = kCppShip;
    s.pilot = read_autopilot(io::parse_xml("<autopilot>" + course + "</autopilot>", "ap.xml"), ".");
    s.speed = units::kn(10);
    s.rps = 1.5;
    run_scenario(s);
  });
  EXPECT_NE(r.find("controllable-pitch at their constant shaft rate"), std::string::npos) << r;
  // The propeller-adaptive PID runs, with a warning: its gains follow a rate that stays.
  Scenario s;
  s.ship = kCppShip;
  std::string adaptive = course;
  adaptive.replace(adaptive.find("value=\"0\"/><coeff name=\"COURSECONTROL_P\""), 9,
                   "value=\"10\"");
  s.pilot = read_autopilot(io::parse_xml("<autopilot>" + adaptive + "</autopilot>", "ap.xml"), ".");
  s.speed = units::kn(10);
  s.duration = 5;
  const RunOutput out = run_scenario(s);
  ASSERT_EQ(out.result.warnings.size(), 1u);
  EXPECT_NE(out.result.warnings[0].find("ControllerType 10 adapts its gains to the propeller rate"),
            std::string::npos);
}
