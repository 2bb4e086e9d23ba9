// Pilot plumbing without a hydrodynamic model: several rudders/propellers, steering status,
// output columns; the performance metrics of thesis 5.10.2; every shipped autopilot file loads.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "autopilot_test_support.hpp"
#include "ftsim/autopilot/metrics.hpp"
#include "ftsim/autopilot/pilots/heading_pilots.hpp"
#include "ftsim/io/csv.hpp"

using namespace ftsim;
using namespace ftsim::autopilot;

namespace {

ShipModel twin_ship() {
  ShipModel s;
  s.particulars.name = "twin";
  s.particulars.lpp = 100;
  s.particulars.beam = 20;
  for (int i = 1; i <= 2; ++i) {
    s.rudders.push_back(
        RudderSpec{i, -50, i == 1 ? -5.0 : 5.0, 3, 10, 5, units::deg(35), units::deg(3)});
    s.propellers.push_back(
        PropellerSpec{i, PropellerKind::Main, -48, i == 1 ? -5.0 : 5.0, 4, 5, 3, 0, i == 1});
  }
  return s;
}

Measurement measure(const ShipModel& s, double psi, double r = 0) {
  Measurement m;
  m.eta[5] = psi;
  m.nu[0] = m.nu_r[0] = 5;
  m.nu[5] = r;
  m.act.rudder.assign(s.rudders.size(), 0.0);
  m.act.rps.assign(s.propellers.size(), 1.2);
  m.model = &s;
  return m;
}

}  // namespace

TEST(Pilots, CourseControlDrivesEveryRudderAndHonoursStatus) {
  const ShipModel ship = twin_ship();
  const auto file = io::parse_xml(R"(<autopilot>
    <coeff name="type_auto" type="string" value="COURSECONTROL"/>
    <coeff name="Heading" unit="deg" value="30"/>
    <coeff name="ControllerType" type="integer" value="0"/>
    <coeff name="COURSECONTROL_P" value="2"/><coeff name="COURSECONTROL_I" value="0"/>
    <coeff name="COURSECONTROL_D" value="0"/>
    <coeff name="AANTAL_THRUSTERS" type="integer" value="2"/>
    <col name="nr" type="integer"/><col name="toeren" unit="omw/s"/><col name="type" type="integer"/>
    <row>1; 1.0; 0</row><row>2; 1.1; 0</row>
    <coeff name="AANTAL_ROEREN" type="integer" value="2"/>
    <col name="nr_roer" type="integer"/><col name="roerstand" unit="graden"/><col name="status" type="integer"/>
    <row>1; 0; 2</row><row>2; 4; 0</row>
    </autopilot>)",
                                  "twin.xml");
  PilotContext ctx;
  ctx.model = &ship;
  ctx.approach_rps = 1.2;
  auto p = make_pilot(file, ctx);
  Commands cmd;
  p->start(measure(ship, 0.0), cmd);
  ASSERT_EQ(cmd.rudder.size(), 2u);
  EXPECT_NEAR(cmd.rudder[1], units::deg(-4), 1e-12);  // 4 deg to port in the file
  EXPECT_EQ(cmd.rudder_status[1], 0);
  EXPECT_DOUBLE_EQ(cmd.rps[0], 1.0);
  EXPECT_DOUBLE_EQ(cmd.rps[1], 1.1);
  p->update(measure(ship, units::deg(20)), 0.1, cmd);
  EXPECT_NEAR(cmd.rudder[0], 2 * units::deg(10), 1e-12);  // starboard helm for +10 deg error
  EXPECT_NEAR(cmd.rudder[1], units::deg(-4), 1e-12);      // steering gear defect: unchanged
  // Output columns and their values.
  const auto cols = p->columns();
  ASSERT_EQ(cols.size(), 7u);
  EXPECT_EQ(cols[0].name, "cross_track");
  EXPECT_EQ(cols[1].name, "los_cross_track");
  EXPECT_EQ(cols[2].unit, "deg");
  std::vector<double> row;
  p->values(row);
  ASSERT_EQ(row.size(), 7u);
  EXPECT_NEAR(row[2], 10.0, 1e-9);  // heading_error [deg]
  EXPECT_NEAR(row[4], 30.0, 1e-9);  // desired_heading [deg]
  EXPECT_DOUBLE_EQ(row[5], 0.0);    // no waypoints for course control
}

TEST(Pilots, TrackControlNeedsATrackAndAShipThatMatches) {
  const ShipModel ship = twin_ship();
  PilotContext ctx;
  ctx.model = &ship;
  auto err = [&](const std::string& body) {
    try {
      make_pilot(io::parse_xml("<autopilot>" + body + "</autopilot>", "ap.xml"), ctx);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string base = R"(<coeff name="type_auto" type="string" value="TRACKCONTROL"/>
    <coeff name="vaarlengte" value="1000"/><coeff name="ControllerType" type="integer" value="0"/>
    <coeff name="COURSECONTROL_P" value="2"/><coeff name="COURSECONTROL_I" value="0"/>
    <coeff name="COURSECONTROL_D" value="0"/>)";
  EXPECT_NE(err(base).find("needs a track"), std::string::npos);
  EXPECT_NE(err(base + R"(<coeff name="track" type="string" value="/nonexistent/t.csv"/>)")
                .find("cannot open"),
            std::string::npos);
  EXPECT_NE(err(base + R"(<coeff name="AANTAL_ROEREN" type="integer" value="1"/>
    <col name="nr_roer" type="integer"/><col name="roerstand" unit="graden"/><row>1; 0</row>
    <coeff name="track" type="string" value=")" +
                aptest::source("tracks/straight_line.xml") + R"("/>)")
                .find("AANTAL_ROEREN"),
            std::string::npos);
}

TEST(Metrics, ThesisDefinitionsOnASyntheticRecord) {
  Trajectory tr;
  tr.columns = {{"time", "s"}, {"cross_track", "m"}, {"heading_error", "deg"}, {"rudder1", "deg"}};
  for (int i = 0; i <= 1000; ++i) {
    const double t = 0.1 * i;  // 0..100 s
    tr.rows.push_back({t, i == 500 ? -7.0 : 2.0, -3.0, 0.5 * t});
  }
  const auto m = performance_metrics(tr);
  EXPECT_DOUBLE_EQ(m.MTE_m, 7.0);
  EXPECT_NEAR(m.mTEI_m, 2.0 + 0.1 * 5.0 / 100.0, 1e-9);  // one spike sample (trapezoid)
  EXPECT_NEAR(m.mHEI_deg, 3.0, 1e-12);
  EXPECT_NEAR(m.mRI_deg, 25.0, 1e-9);  // mean of 0.5 t over 0..100 s
  // delta(t) - delta(t - 1 s) = 0.5 deg after the first second (delta(t<0) = delta(0)).
  EXPECT_NEAR(m.mRTV_deg, 0.5 - 0.5 * 0.5 / 100.0, 1e-9);
  const std::string j = metrics_json(m);
  for (const char* k : {"mTEI_m", "MTE_m", "mRI_deg", "mRTV_deg", "mHEI_deg"})
    EXPECT_NE(j.find(k), std::string::npos);
  // Window.
  EXPECT_NEAR(performance_metrics(tr, "rudder1", 60.0, 100.0).mRI_deg, 40.0, 1e-9);
  Trajectory bad = tr;
  bad.columns[1].name = "xtrack";
  EXPECT_THROW(performance_metrics(bad), SimulationError);
}

TEST(Pilots, EveryShippedAutopilotFileBuildsItsPilot) {
  const auto& l7 = aptest::l7();
  const auto full = load_ship(aptest::source("config/ships/kvlcc2_mmg"));
  const auto lng = load_ship(aptest::source("config/ships/qflex_lng"));
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(aptest::source("config/autopilots"))) {
    if (e.path().extension() != ".xml") continue;
    const auto file = io::load_xml(e.path().string());
    const auto cfg = read_autopilot_config(file);
    if (cfg.type_auto != "COURSECONTROL" && cfg.type_auto != "TRACKCONTROL" &&
        cfg.type_auto != "VOLG_BAAN")
      continue;  // standard manoeuvres belong to the manoeuvres module
    PilotContext ctx;
    const std::string name = e.path().filename().string();
    ctx.model = name.rfind("l7_", 0) == 0      ? &l7
                : name.rfind("qflex_", 0) == 0 ? lng.get()
                                               : full.get();
    ctx.approach_rps = 1.0;
    EXPECT_NO_THROW(make_pilot(file, ctx)) << e.path();
    ++n;
  }
  EXPECT_GE(n, 17);
}

TEST(ClosedLoop, PanamaCanalFullScaleAdaptivePid) {
  // Thesis 7.6 (without the canal banks, which are the environment module's): KVLCC2 at full
  // scale, 8 kn, deep water, through the 41 waypoints of Table 7.5.
  const auto ship = load_ship(aptest::source("config/ships/kvlcc2_mmg"));
  const auto r = aptest::run_autopilot(
      *ship, io::load_xml(aptest::source("config/autopilots/kvlcc2_track_panama_adaptive_pid.xml")),
      units::kn(8), std::atan2(4092.0 - 6354.0, 18743.0 - 20507.0), 8000.0, std::nullopt, 1,
      20507.0, 6354.0);  // at WP1 on the heading of the first leg
  EXPECT_EQ(r.run.end_reason, "end of track");
  const auto m = performance_metrics(r.run.trajectory);
  EXPECT_LT(m.MTE_m, 0.5 * ship->particulars.beam);  // PIANC criterion used in thesis 7.6.1
  std::printf(
      "Panama (no banks), adaptive PID: MTE %.2f m (B = %.1f m), mTEI %.2f m, mRI %.2f deg, time "
      "%.0f s\n",
      m.MTE_m, ship->particulars.beam, m.mTEI_m, m.mRI_deg, r.run.sailed_time);
}

TEST(AutopilotCli, MetricsAndCheckAutopilot) {
  Trajectory tr;
  tr.columns = {{"time", "s"}, {"cross_track", "m"}, {"heading_error", "deg"}, {"rudder1", "deg"}};
  for (int i = 0; i <= 100; ++i) tr.rows.push_back({0.1 * i, 1.5, 2.0, 4.0});
  const std::string dir = std::string(FTSIM_BINARY_DIR);
  io::write_trajectory_csv(dir + "/ap_cli_traj.csv", tr);
  const std::string exe = dir + "/ftsim";
  ASSERT_EQ(
      std::system(
          (exe + " metrics " + dir + "/ap_cli_traj.csv > " + dir + "/ap_cli_out.json").c_str()),
      0);
  std::ifstream in(dir + "/ap_cli_out.json");
  const std::string out((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(out.find("\"MTE_m\": 1.5"), std::string::npos) << out;
  EXPECT_NE(out.find("\"mRI_deg\": 4.0"), std::string::npos) << out;
  EXPECT_EQ(std::system((exe + " check-autopilot " +
                         aptest::source("config/autopilots/l7_course_pid.xml") + " --ship " +
                         aptest::source("config/ships/kvlcc2_mmg_l7") + " > /dev/null")
                            .c_str()),
            0);
  {
    std::ofstream bad(dir + "/ap_cli_bad.xml");
    bad << R"(<autopilot><coeff name="type_auto" type="string" value="COURSECONTROL"/>
      <coeff name="Heading" value="5"/><coeff name="ControllerType" type="integer" value="25"/></autopilot>)";
  }
  const int rc =
      std::system((exe + " check-autopilot " + dir + "/ap_cli_bad.xml --ship " +
                   aptest::source("config/ships/kvlcc2_mmg_l7") + " 2> " + dir + "/ap_cli_err.txt")
                      .c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  std::ifstream e(dir + "/ap_cli_err.txt");
  const std::string err((std::istreambuf_iterator<char>(e)), std::istreambuf_iterator<char>());
  EXPECT_NE(err.find("ControllerType"), std::string::npos) << err;
}
