// The shipped thesis set-ups run end to end (thesis 7.4.2 folding line in the tank, 7.6 Panama
// Canal) with the calibrated LNG carrier, and stay on their tracks.
#include <gtest/gtest.h>

#include <cmath>

#include "ftsim/scenario/run_plan.hpp"

using namespace ftsim;

namespace {
RunOutput run(const std::string& name) {
  return run_scenario(load_scenario(std::string(FTSIM_SOURCE_DIR) + "/config/scenarios/" + name));
}
int count(const RunResult& r, const std::string& kind) {
  int n = 0;
  for (const auto& e : r.events) n += e.kind == kind;
  return n;
}
}  // namespace

// Thesis 7.4.2 (full-scale equivalent of the 1/75 tank test): the track is followed to its end
// with a cross-track error well below half the beam (25 m), without touching the tank walls.
TEST(ThesisScenarios, TankFoldingLineLngAdaptivePid) {
  const RunOutput out = run("tank_folding_line.xml");
  EXPECT_EQ(out.result.end_reason, "end of track");
  EXPECT_EQ(count(out.result, "bank_contact"), 0);
  EXPECT_EQ(count(out.result, "grounding"), 0);
  const double B = out.ship->particulars.beam;
  EXPECT_LT(out.kpis["MTE_m"].get<double>(), 0.5 * B);
  EXPECT_GT(out.kpis["MTE_m"].get<double>(), 0.0);
}

// Thesis 7.6: the LNG carrier at 8 kn through the Panama Canal (218 m bottom width, 14.4 m deep)
// with the adaptive PID and the speed controller reaches the end of the track inside the canal:
// no grounding, no bank contact, cross-track error within the half bottom width less half the beam,
// the speed held near 8 kn, and a positive under-keel clearance with squat.
TEST(ThesisScenarios, PanamaCanalLngAdaptivePidWithSpeedControl) {
  const RunOutput out = run("panama_canal.xml");
  EXPECT_EQ(out.result.end_reason, "end of track");
  EXPECT_EQ(count(out.result, "bank_contact"), 0);
  EXPECT_EQ(count(out.result, "grounding"), 0);
  EXPECT_LT(out.kpis["MTE_m"].get<double>(), 0.5 * 218.0 - 0.5 * out.ship->particulars.beam);
  // With the gains and look-ahead of the design chain (docs/design_workflow.md) the whole transit
  // stays within the thesis's +-20 m (7.6.2, about 0.4 B).
  EXPECT_LT(out.kpis["MTE_m"].get<double>(), 20.0);
  const auto& tr = out.result.trajectory;
  const auto speed = tr.series("speed"), ukc = tr.series("ukc"), sink = tr.series("sinkage");
  for (std::size_t i = 0; i < speed.size(); ++i) {
    EXPECT_NEAR(speed[i], 8.0, 0.5) << "row " << i;
    EXPECT_GT(ukc[i], 0.0) << "row " << i;
  }
  EXPECT_GT(sink[sink.size() / 2], 0.1);  // squat at h/T = 1.2
  // Bank forces appear in the bends (the ship is off the canal axis there).
  double max_bank = 0;
  for (double y : tr.series("Y_bank")) max_bank = std::max(max_bank, std::abs(y));
  EXPECT_GT(max_bank, 1e4);
}

// Issue 9: the fast-time work (closed-form canal geometry, segment index, first-same-as-last
// RK4, cached LU, shared table brackets) left the Panama results of the code before it unchanged
// (bench/BASELINE.md: MTE 11.0393 m, mTEI 1.66722 m with the autotuned gains, identical to every
// printed digit). Since then the actuator layer feeds limit flags to the controllers, and the
// design chain re-run on that code rewrote the shipped autopilot (docs/design_workflow.md), and
// the LNG carrier was recalibrated on every recorded case (issue 15, session 5: MTE 12.0264 ->
// 16.8808 m, mTEI 1.79323 -> 3.60101 m with the same autopilot, within the thesis's +-20 m); this
// pins the current values within 1 %, with the 39 waypoint events and the track end, so later speed
// work is checked against them.
TEST(ThesisScenarios, PanamaResultsUnchangedByTheFastTimeWork) {
  Scenario s = load_scenario(std::string(FTSIM_SOURCE_DIR) + "/config/scenarios/panama_canal.xml");
  const RunOutput stage = run_scenario(s, nullptr, RunRecording{nullptr, false});
  const double mte = stage.kpis["MTE_m"].get<double>(), mtei = stage.kpis["mTEI_m"].get<double>();
  EXPECT_NEAR(mte, 16.8808, 0.01 * 16.8808);
  EXPECT_NEAR(mtei, 3.60101, 0.01 * 3.60101);
  std::vector<double> wp;
  for (const auto& e : stage.result.events)
    if (e.kind == "waypoint") wp.push_back(e.t);
  ASSERT_EQ(wp.size(), 39u);
  EXPECT_EQ(stage.result.events.back().kind, "track_end");
  EXPECT_NEAR(stage.result.sailed_time, 6431.0, 0.01 * 6431.0);
  EXPECT_EQ(stage.result.end_reason, "end of track");
}

// Issue 15 item 5, thesis 7.4.2: with the thesis's own gains (adaptive PID Kpn 3.71, Kin 0.03,
// Kdn 43.18; IMC Kp 3.73, Ki 0.03 1/s, Kd 48.65 s; fuzzy Ke 0.33 1/deg, Kc 0.75, Ku 11.66 deg)
// the LNG carrier follows the folding line at 8 kn, 20 % UKC with a maximum trajectory error of
// 0.16 m model scale (the thesis) and the heading deviation within +-6 deg. ftsim runs the
// Froude-scaled full-scale equivalent (x 75). The LOS settings 7.4.2 leaves open are chosen in the
// autopilot files (docs/autopilot.md; the fuzzy K_c is a model-scale value). Measured: 0.169,
// 0.169 and 0.188 m.
TEST(ThesisScenarios, FoldingLineWithTheThesisGains) {
  const struct {
    const char* scenario;
    double rel_tolerance;
  } cases[] = {{"tank_folding_line_thesis_adaptive_pid.xml", 0.20},
               {"tank_folding_line_thesis_imc.xml", 0.20},
               {"tank_folding_line_thesis_fuzzy.xml", 0.20}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.scenario);
    const RunOutput out = run(c.scenario);
    EXPECT_EQ(out.result.end_reason, "end of track");
    EXPECT_EQ(count(out.result, "bank_contact"), 0);
    const double mte_model = out.kpis["MTE_m"].get<double>() / 75.0;
    EXPECT_NEAR(mte_model, 0.16, c.rel_tolerance * 0.16);
    double max_heading_error = 0;
    for (double e : out.result.trajectory.series("heading_error"))
      max_heading_error = std::max(max_heading_error, std::abs(e));
    EXPECT_LT(max_heading_error, 6.0);
  }
}

// Issue 9 item 4: how often the bank geometry is sampled. The shipped Panama scenario
// extrapolates it over the RK4 stages from the last two tick ends (bank_sampling extrapolate,
// docs/environment.md); the exact reference (the default) samples it at every stage. On the Panama
// transit the KPIs and the events of the two stay within 1 % (measured: equal to 6 digits).
TEST(ThesisScenarios, PanamaBankGeometryExtrapolatedMatchesThePerStageReference) {
  Scenario s = load_scenario(std::string(FTSIM_SOURCE_DIR) + "/config/scenarios/panama_canal.xml");
  EXPECT_EQ(s.bank_sampling, BankSampling::extrapolate);  // as the shipped file sets it
  s.bank_sampling = BankSampling::stage;
  const RunOutput ref = run_scenario(s, nullptr, RunRecording{nullptr, false});
  s.bank_sampling = BankSampling::extrapolate;
  const RunOutput ext = run_scenario(s, nullptr, RunRecording{nullptr, false});
  for (const char* k : {"MTE_m", "mTEI_m"}) {
    const double r = ref.kpis[k].get<double>(), e = ext.kpis[k].get<double>();
    EXPECT_NEAR(e, r, 0.01 * std::abs(r)) << k;
  }
  ASSERT_EQ(ext.result.events.size(), ref.result.events.size());
  for (std::size_t i = 0; i < ref.result.events.size(); ++i) {
    EXPECT_EQ(ext.result.events[i].kind, ref.result.events[i].kind) << "event " << i;
    EXPECT_NEAR(ext.result.events[i].t, ref.result.events[i].t, 0.01 * ref.result.sailed_time)
        << "event " << i;
  }
  EXPECT_NEAR(ext.result.sailed_time, ref.result.sailed_time, 0.01 * ref.result.sailed_time);
  EXPECT_EQ(ext.result.end_reason, ref.result.end_reason);
}
