// Closed-loop autopilot runs on the KVLCC2 L7 model (1/45.714, L = 7 m, deep water) with the
// shipped autopilot files in config/autopilots/. Model-scale times (x 6.76 for full scale).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "autopilot_test_support.hpp"
#include "ftsim/autopilot/io/track.hpp"
#include "ftsim/autopilot/pmtc/volg_baan.hpp"

using namespace ftsim;
using namespace ftsim::aptest;

namespace {

io::XmlSection autopilot_file(const std::string& name) {
  return io::load_xml(source("config/autopilots/" + name));
}

struct CourseResult {
  double overshoot_deg = 0;  // beyond the set-point, deg
  double settle_s = 0;       // last time |e| > 1 deg
  double final_error_deg = 0;
  double tail_max_error_deg = 0;  // max |e| over the last 30 s
};

CourseResult course_run(const std::string& file, double psi0_deg, double t_max = 120.0) {
  const auto r = run_autopilot(l7(), autopilot_file(file), l7_speed(), units::deg(psi0_deg), t_max);
  const auto t = r.run.trajectory.series("time");
  const auto e = r.run.trajectory.series("heading_error");
  CourseResult c;
  const double sign = e.front() > 0 ? 1.0 : -1.0;  // direction of the initial error
  for (std::size_t i = 0; i < t.size(); ++i) {
    c.overshoot_deg = std::max(c.overshoot_deg, -sign * e[i]);
    if (std::abs(e[i]) > 1.0) c.settle_s = t[i];
    if (t[i] > t.back() - 30.0)
      c.tail_max_error_deg = std::max(c.tail_max_error_deg, std::abs(e[i]));
  }
  c.final_error_deg = e.back();
  return c;
}

double max_polyline_distance(const Trajectory& tr, const autopilot::Track& track) {
  const auto x = tr.series("x"), y = tr.series("y");
  double d = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    d = std::max(d, std::abs(autopilot::distance_to_track(track.points, x[i], y[i])));
  return d;
}

}  // namespace

TEST(ClosedLoop, CourseChangeOf10DegSettlesForEveryController) {
  for (const char* f :
       {"l7_course_pid.xml", "l7_course_adaptive_pid.xml", "l7_course_fuzzy_pid.xml",
        "l7_course_fuzzy.xml", "l7_course_backstepping.xml"}) {
    const auto c = course_run(f, 0.0);  // Heading = 10 deg
    EXPECT_LT(c.settle_s, 70.0) << f;
    EXPECT_LT(c.overshoot_deg, 4.0) << f;
    EXPECT_LT(std::abs(c.final_error_deg), 0.1) << f;
    EXPECT_LT(c.tail_max_error_deg, 0.3) << f;
    std::printf(
        "%-30s change 0->10 deg: overshoot %.2f deg, settled (1 deg) at %.1f s, final %.3f deg\n",
        f, c.overshoot_deg, c.settle_s, c.final_error_deg);
  }
}

TEST(ClosedLoop, CourseKeepingFrom10DegOffsetConvergesWithoutSteadyError) {
  for (const char* f : {"l7_course_pid.xml", "l7_course_adaptive_pid.xml",
                        "l7_course_fuzzy_pid.xml", "l7_course_fuzzy.xml"}) {
    const auto c = course_run(f, 20.0);  // 10 deg to starboard of the set course
    EXPECT_LT(std::abs(c.final_error_deg), 0.1) << f;
    EXPECT_LT(c.tail_max_error_deg, 0.3) << f;
    EXPECT_LT(c.settle_s, 70.0) << f;
    std::printf(
        "%-30s keep from +10 deg offset: overshoot %.2f deg, settled at %.1f s, final %.3f deg\n",
        f, c.overshoot_deg, c.settle_s, c.final_error_deg);
  }
}

TEST(ClosedLoop, EveryFilterStrategyStillConverges) {
  for (const char* f : {"l7_course_pid_sin_feedback.xml", "l7_course_pid_atan_feedback.xml",
                        "l7_course_pid_tanh_feedback.xml", "l7_course_pid_sin_decoration.xml",
                        "l7_course_pid_atan_decoration.xml", "l7_course_pid_tanh_decoration.xml"}) {
    const auto c = course_run(f, 0.0, 200.0);
    EXPECT_LT(std::abs(c.final_error_deg), 0.2) << f;
    EXPECT_LT(c.overshoot_deg, 6.0) << f;
  }
}

TEST(ClosedLoop, TrackControlFollowsTheFoldingLine) {
  const auto track = autopilot::read_track(source("tracks/folding_line.xml"));
  const double half_beam = 0.5 * l7().particulars.beam;
  const double U8 = units::kn(8) / std::sqrt(l7().particulars.scale);  // thesis 7.4: 8 kn
  for (const char* f : {"l7_track_folding_fuzzy.xml", "l7_track_folding_adaptive_pid.xml"}) {
    const auto r = run_autopilot(l7(), autopilot_file(f), U8, 0.0, 300.0);
    EXPECT_EQ(r.run.end_reason, "end of track") << f;
    const auto m = autopilot::performance_metrics(r.run.trajectory);
    // cross_track is the distance to the track; check it against the recorded positions.
    const double poly = max_polyline_distance(r.run.trajectory, track);
    EXPECT_NEAR(m.MTE_m, poly, 0.03) << f;
    EXPECT_LT(m.MTE_m, half_beam) << f;
    double los_max = 0;
    for (double v : r.run.trajectory.series("los_cross_track"))
      los_max = std::max(los_max, std::abs(v));
    int waypoints = 0;
    for (const auto& e : r.run.events) waypoints += e.kind == "waypoint";
    EXPECT_EQ(waypoints, 5) << f;  // targets WP3..WP7
    std::printf(
        "folding line, %s: MTE %.3f m (0.5 B = %.3f m), mTEI %.3f m, mRI %.2f deg, mRTV %.2f deg, "
        "mHEI %.2f deg; max |dy(4.14)| %.3f m\n",
        f, m.MTE_m, half_beam, m.mTEI_m, m.mRI_deg, m.mRTV_deg, m.mHEI_deg, los_max);
  }
}

TEST(ClosedLoop, AdaptivePidPathIsNearlySpeedIndependent) {
  // The point of 5.4: gains follow n, so the path in space hardly depends on the speed.
  const auto f = autopilot_file("l7_track_folding_adaptive_pid.xml");
  const auto a = run_autopilot(l7(), f, l7_speed(), 0.0, 300.0);
  const auto b = run_autopilot(l7(), f, 0.5 * l7_speed(), 0.0, 300.0);
  const auto ma = autopilot::performance_metrics(a.run.trajectory);
  const auto mb = autopilot::performance_metrics(b.run.trajectory);
  EXPECT_NEAR(ma.MTE_m, mb.MTE_m, 0.1 * ma.MTE_m);
  EXPECT_NEAR(ma.mTEI_m, mb.mTEI_m, 0.1 * ma.mTEI_m);
}

TEST(ClosedLoop, SpeedControllerHoldsTheTableWithinTheTriggerBand) {
  // A 600 m straight track, desired 1.0 m/s from the start; the ship approaches at 1.179 m/s.
  const std::string track = std::string(FTSIM_BINARY_DIR) + "/ap_long_straight.csv";
  {
    std::ofstream o(track);
    o << "x [m],y [m]\n0,0\n300,0\n600,0\n";
  }
  auto text = io::parse_xml(R"(<autopilot>
    <coeff name="type_auto" type="string" value="TRACKCONTROL"/>
    <coeff name="vaarlengte" value="600"/>
    <coeff name="track" type="string" value=")" +
                                track + R"("/>
    <coeff name="ControllerType" type="integer" value="0"/>
    <coeff name="COURSECONTROL_P" value="3.228"/><coeff name="COURSECONTROL_I" unit="1/s" value="0.1061"/>
    <coeff name="COURSECONTROL_D" unit="s" value="18.18"/>
    <col name="auto_positie" unit="m"/><col name="auto_snelheid" unit="m/s"/>
    <row>0; 1.0</row><row>600; 1.0</row>
    <coeff name="SpeedControl" type="integer" value="1"/>
    <coeff name="Psnelheid" value="10.04"/><coeff name="Isnelheid" value="1.004"/>
    <coeff name="Zelfpropulsie" value="0.09963"/><coeff name="Vtrigger" unit="m/s" value="0.01"/>
    <coeff name="Nlimiter" value="1.1"/><coeff name="Nlimiterlow" value="0.9"/>
    </autopilot>)",
                            "speed.xml");
  const auto r = run_autopilot(l7(), text, l7_speed(), 0.0, 900.0);
  const auto t = r.run.trajectory.series("time"), u = r.run.trajectory.series("u");
  const auto ud = r.run.trajectory.series("desired_speed");
  const auto n = r.run.trajectory.series("n1");
  double worst = 0, nmin = 1e9, nmax = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (ud[i] != 1.0) {
      ADD_FAILURE() << "desired_speed " << ud[i] << " at t = " << t[i];
      break;
    }
    if (t[i] > 200.0) worst = std::max(worst, std::abs(u[i] - 1.0));
    if (t[i] > 1.0) nmin = std::min(nmin, n[i] / 60), nmax = std::max(nmax, n[i] / 60);
  }
  EXPECT_GT(t.back(), 400.0);
  EXPECT_LT(worst, 0.01 + 0.003);  // Vtrigger plus what the ship drifts within one correction
  const double n_exp = 1.0 / 0.09963;
  EXPECT_GE(nmin, 0.9 * n_exp - 1e-9);  // limiter (5.60)
  EXPECT_LE(nmax, 1.1 * n_exp + 1e-9);
  std::printf(
      "speed control: max |u - u_d| after 200 s = %.4f m/s (Vtrigger 0.01), n in [%.3f, %.3f] "
      "rps\n",
      worst, nmin, nmax);
}

TEST(ClosedLoop, ShippedTrackExamplesRun) {
  for (const char* f : {"l7_track_straight_speed.xml", "l7_track_step_fuzzy.xml"}) {
    const auto r = run_autopilot(l7(), autopilot_file(f), l7_speed(), 0.0, 300.0);
    EXPECT_EQ(r.run.end_reason, "end of track") << f;
    const auto m = autopilot::performance_metrics(r.run.trajectory);
    EXPECT_LT(m.MTE_m, 0.5 * l7().particulars.beam) << f;
    std::printf("%s: MTE %.3f m mTEI %.3f m\n", f, m.MTE_m, m.mTEI_m);
  }
}

TEST(ClosedLoop, VolgBaanFollowsTheFoldingLine) {
  const auto track = autopilot::read_track(source("tracks/folding_line.xml"));
  const double U8 = units::kn(8) / std::sqrt(l7().particulars.scale);
  const auto r = run_autopilot(l7(), autopilot_file("l7_volg_baan_folding.xml"), U8, 0.0, 300.0);
  EXPECT_EQ(r.run.end_reason, "end of track");
  const auto m = autopilot::performance_metrics(r.run.trajectory);
  EXPECT_NEAR(m.MTE_m, max_polyline_distance(r.run.trajectory, track), 0.03);
  EXPECT_LT(m.MTE_m, 0.5 * l7().particulars.beam);
  std::printf("VOLG_BAAN folding line: MTE %.3f m, mTEI %.3f m, mRI %.2f deg\n", m.MTE_m, m.mTEI_m,
              m.mRI_deg);
}

TEST(ClosedLoop, VolgBaanSpeedTermExtensionFollowsTheSpeedTable) {
  // Extension, not in the thesis (PMTC_SpeedWeight): + c_u (u(dt) - u_ref)^2 in (7.1). With a
  // weight that dominates the distances, the joint search picks the telegraph rates that hold
  // the table's 1.0 m/s (below the 1.179 m/s approach); orders are only telegraph rates.
  auto f = io::parse_xml(R"(<autopilot>
    <coeff name="type_auto" type="string" value="VOLG_BAAN"/>
    <coeff name="vaarlengte" value="58"/>
    <coeff name="track" type="string" value=")" +
                             source("tracks/straight_line.xml") + R"("/>
    <coeff name="PMTC_cF" value="1"/><coeff name="PMTC_cM" value="1"/><coeff name="PMTC_cA" value="1"/>
    <coeff name="PMTC_LookAhead" unit="m" value="7"/><coeff name="PMTC_RudderPeriod" unit="s" value="0.5"/>
    <coeff name="PMTC_RudderStep" unit="deg" value="5"/>
    <coeff name="PMTC_PropellerPeriod" unit="s" value="2"/><coeff name="PMTC_PredictionStep" unit="s" value="1"/>
    <coeff name="PMTC_SpeedWeight" value="1000"/>
    <col name="telegraaf_toeren" unit="omw/s"/>
    <row>6</row><row>8</row><row>10</row><row>13</row>
    <col name="auto_positie" unit="m"/><col name="auto_snelheid" unit="m/s"/>
    <row>0; 1.0</row>
    </autopilot>)",
                         "pmtc.xml");
  const auto r = run_autopilot(l7(), f, l7_speed(), 0.0, 200.0);
  EXPECT_EQ(r.run.end_reason, "end of track");
  const auto t = r.run.trajectory.series("time"), n = r.run.trajectory.series("n1");
  const auto u = r.run.trajectory.series("u");
  for (std::size_t i = 0; i < n.size(); ++i) {  // after the first decision: telegraph rates only
    if (t[i] < 1e-9) continue;
    double best = 1e9;
    for (double c : {6.0, 8.0, 10.0, 13.0}) best = std::min(best, std::abs(n[i] / 60.0 - c));
    ASSERT_LT(best, 1e-9) << "t " << t[i] << " n " << n[i] / 60.0;
  }
  EXPECT_NEAR(u.back(), 1.0, 0.03);  // slowed from 1.179 m/s to the table's 1.0 m/s
  std::printf("VOLG_BAAN speed term: n %.2f rps at the end, u %.3f -> %.3f m/s\n", n.back() / 60.0,
              u.front(), u.back());
}
