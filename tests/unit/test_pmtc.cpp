// The PMTC (VOLG_BAAN, thesis 7.2.1): settings of Table 7.8, the joint rudder x telegraph search
// on (7.1), the pruned search against the exhaustive one, parallel against serial, the
// prediction step against the full model at a fine step, and (suite PmtcCanalSlow) the canal
// transits of the three settings.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "ftsim/autopilot/pmtc/volg_baan.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/scenario/run_plan.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "ftsim/sim/steady_state.hpp"
#include "ftsim/study/pmtc_study.hpp"

namespace ftsim {
namespace {

using autopilot::VolgBaanPilot;

std::string src(const std::string& rel) { return std::string(FTSIM_SOURCE_DIR) + "/" + rel; }

/// A shipped study scenario with its ship, environment and steady approach, and a PMTC built
/// from its autopilot file (fields overridden by `extra`, appended to the file's coeffs).
struct PmtcCase {
  Scenario sc;
  std::shared_ptr<const ShipModel> ship;
  std::unique_ptr<Environment> env;
  SteadyApproach app;
  explicit PmtcCase(const std::string& scenario) : sc(load_scenario(src(scenario))) {
    ship = load_ship(sc.ship);
    env = make_environment(sc.environment, ship->particulars);
    app = steady_approach(*ship, *env, sc.speed, sc.rps, sc.heading, sc.x0, sc.y0);
  }
  std::unique_ptr<VolgBaanPilot> pilot(const std::vector<io::XmlCoeff>& extra = {},
                                       int jobs = 1) const {
    io::XmlSection ap = io::load_xml(sc.autopilot_file);
    for (const auto& c : extra) {
      bool replaced = false;
      for (auto& a : ap.coeffs)
        if (a.name == c.name) a = c, replaced = true;
      if (!replaced) ap.coeffs.push_back(c);
    }
    PilotContext ctx;
    ctx.model = ship.get();
    ctx.environment = env.get();
    ctx.jobs = jobs;
    ctx.approach_speed = sc.speed;
    ctx.approach_rps = app.rps;
    ctx.base_dir = std::filesystem::path(sc.autopilot_file).parent_path().string();
    auto cfg = autopilot::read_autopilot_config(ap, ctx.base_dir);
    auto track = autopilot::load_config_track(cfg);
    return std::make_unique<VolgBaanPilot>(std::move(cfg), ctx, std::move(track));
  }
  /// Measurement of the approach state moved `offset` m to starboard, heading turned by dpsi.
  Measurement measure(double offset, double dpsi = 0, double rudder = 0) const {
    RigidState st = app.init.state;
    st.eta[0] += -std::sin(st.eta[5]) * offset;
    st.eta[1] += std::cos(st.eta[5]) * offset;
    st.eta[5] += dpsi;
    Measurement m;
    m.t = 0;
    m.eta = st.eta;
    m.nu = st.nu;
    m.act = app.init.actuators;
    for (auto& d : m.act.rudder) d = rudder;
    m.model = ship.get();
    ShipDynamics dyn(*ship, *env);
    DynamicsBreakdown bd;
    StateVector xd;
    dyn.derivative(0.0, pack(st), m.act, xd, &bd);
    m.nu_r = bd.nu_r;
    m.env = bd.env;
    return m;
  }
};

io::XmlCoeff coeff(const std::string& name, const std::string& value,
                   const std::string& unit = "") {
  io::XmlCoeff c;
  c.name = name;
  c.value = value;
  c.unit = unit;
  const bool integer = value.find_first_not_of("-0123456789") == std::string::npos;
  const bool real = !integer && value.find_first_not_of("-0123456789.e") == std::string::npos;
  c.type = integer ? "integer" : real ? "real" : "string";
  return c;
}

Commands started(VolgBaanPilot& p, const Measurement& m) {
  Commands cmd;
  cmd.rudder = m.act.rudder;
  cmd.rps = m.act.rps;
  p.start(m, cmd);
  return cmd;
}

TEST(PmtcConfig, Table78SettingsAreTheDefaults) {
  const double w[3][3] = {{1.0, 0.5, 0.0}, {1.0, 1.0, 0.5}, {0.0, 1.0, 0.0}};
  for (int k = 1; k <= 3; ++k) {
    const auto f =
        io::load_xml(src("config/autopilots/qflex_pmtc" + std::to_string(k) + "_panama.xml"));
    const auto c = autopilot::read_autopilot_config(f);
    EXPECT_EQ(c.pmtc.setting, k);
    EXPECT_DOUBLE_EQ(c.pmtc.c_fore, w[k - 1][0]);
    EXPECT_DOUBLE_EQ(c.pmtc.c_mid, w[k - 1][1]);
    EXPECT_DOUBLE_EQ(c.pmtc.c_aft, w[k - 1][2]);
    EXPECT_DOUBLE_EQ(c.pmtc.horizon, 90.0);
    EXPECT_DOUBLE_EQ(c.pmtc.look_ahead, 0.0);
    EXPECT_NEAR(units::to_deg(c.pmtc.rudder_step), 2.0, 1e-12);
    EXPECT_DOUBLE_EQ(c.pmtc.rudder_period, 2.0);
    EXPECT_DOUBLE_EQ(c.pmtc.propeller_period, 60.0);
    ASSERT_TRUE(c.run_frequency.has_value());
    EXPECT_DOUBLE_EQ(*c.run_frequency, 5.0);
    EXPECT_FALSE(c.pmtc.integrated_cost);
    EXPECT_EQ(c.pmtc.speed_weight, 0.0);
  }
  // The FuzzyTC file: Table 7.8 right-hand column.
  const auto fz = autopilot::read_autopilot_config(
      io::load_xml(src("config/autopilots/qflex_fuzzytc_panama.xml")));
  EXPECT_NEAR(units::to_deg(fz.fuzzy.max_main_error), 9.0, 1e-12);
  EXPECT_NEAR(units::to_deg(fz.fuzzy.max_derived_error), 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(fz.c_look_ahead, 1.05);
  EXPECT_DOUBLE_EQ(fz.waypoint_select, 0.5);
  EXPECT_DOUBLE_EQ(fz.speed.kp, 0.1429);
  EXPECT_DOUBLE_EQ(fz.speed.ki, 0.0143);
  EXPECT_DOUBLE_EQ(*fz.run_frequency, 40.0);
}

TEST(PmtcConfig, BadFieldsAreNamedErrors) {
  const std::string head =
      R"(<autopilot><coeff name="type_auto" type="string" value="VOLG_BAAN"/>
         <coeff name="vaarlengte" value="100"/>)";
  auto expect_error = [&](const std::string& body, const std::string& word) {
    try {
      autopilot::read_autopilot_config(io::parse_xml(head + body + "</autopilot>", "ap.xml"));
      FAIL() << "no error for " << body;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  expect_error("", "PMTC_Setting");  // neither a setting nor weights
  expect_error(R"(<coeff name="PMTC_Setting" type="integer" value="4"/>)", "unknown code 4");
  expect_error(R"(<coeff name="PMTC_Setting" type="integer" value="1"/>
                  <coeff name="PMTC_Horizon" unit="s" value="90"/>
                  <coeff name="PMTC_LookAhead" unit="m" value="300"/>)",
               "not both");
  expect_error(R"(<coeff name="PMTC_Setting" type="integer" value="1"/>
                  <coeff name="PMTC_Search" type="string" value="greedy"/>)",
               "exhaustive");
  expect_error(R"(<coeff name="PMTC_Setting" type="integer" value="1"/>
                  <coeff name="PMTC_PredictionIntegrator" type="string" value="rk5"/>)",
               "rk4");
  expect_error(R"(<coeff name="PMTC_Setting" type="integer" value="1"/>
                  <coeff name="PMTC_RudderStep" unit="deg" value="0"/>)",
               "must be > 0");
}

TEST(PmtcConfig, TelegraphPositionsComeFromTheShip) {
  const PmtcCase s("config/scenarios/panama_deep_pmtc1.xml");
  ASSERT_EQ(s.ship->telegraph.size(), 5u);  // thesis Table 6.7
  const auto p = s.pilot();
  ASSERT_EQ(p->telegraph().size(), 4u);
  const double rpm[4] = {23, 27.5, 37.5, 47.5};  // dead slow, slow, half, harbour full
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(units::to_rpm(p->telegraph()[i]), rpm[i], 1e-9);
  EXPECT_EQ(p->telegraph_names()[0], "dead slow");
  EXPECT_EQ(p->telegraph_names()[3], "harbour full");
  // Rudder candidates: hard port, -34, ..., 34, hard starboard (2 deg steps, 35 deg limit).
  const auto& rc = p->rudder_candidates();
  ASSERT_EQ(rc.size(), 37u);
  EXPECT_NEAR(units::to_deg(rc.front()), -35.0, 1e-9);
  EXPECT_NEAR(units::to_deg(rc[1]), -34.0, 1e-9);
  EXPECT_NEAR(units::to_deg(rc[18]), 0.0, 1e-9);
  EXPECT_NEAR(units::to_deg(rc.back()), 35.0, 1e-9);
}

TEST(PmtcSearch, JointSearchPicksAnotherTelegraphThanTheDecoupledOne) {
  // Straight track (WP1-WP2 of the Panama track, 2.9 km), deep water, Table 7.8 setting 2, the
  // ship at 8 kn 15 m to starboard of it, heading 4 deg towards it: (7.1) over (rudder x
  // telegraph) jointly finds a pair of lower cost than choosing the rudder with the propeller
  // held (the approach rate) and then the propeller with that rudder. Slowing down (dead slow)
  // with more rudder turns the ship onto the track in the 90 s; the decoupled search, having
  // fixed a smaller rudder at the approach rate, picks half ahead.
  const PmtcCase s("config/scenarios/panama_deep_pmtc2.xml");
  const auto p = s.pilot();
  const Measurement m = s.measure(15.0, units::deg(-4.0));
  started(*p, m);
  const auto joint = p->search(m, true, true);
  const auto dec = p->search_decoupled(m);
  std::printf("joint: %.0f deg, %s, C %.1f m2; decoupled: %.0f deg, %s, C %.1f m2\n",
              units::to_deg(joint.delta), p->telegraph_names()[joint.telegraph].c_str(), joint.cost,
              units::to_deg(dec.delta), p->telegraph_names()[dec.telegraph].c_str(), dec.cost);
  EXPECT_NE(joint.telegraph, dec.telegraph);
  EXPECT_LT(joint.cost, dec.cost);
  // Both costs are (7.1) of their pair (recomputed by a single prediction).
  EXPECT_NEAR(p->predict(m, joint.delta, joint.rps).cost, joint.cost, 1e-9 * (1 + joint.cost));
  EXPECT_NEAR(p->predict(m, dec.delta, dec.rps).cost, dec.cost, 1e-9 * (1 + dec.cost));
  // The joint choice is the minimum over all pairs.
  for (double d : p->rudder_candidates())
    for (double n : p->telegraph()) ASSERT_GE(p->predict(m, d, n).cost, joint.cost - 1e-9);
}

TEST(PmtcSearch, PrunedSearchChoosesAsTheExhaustiveOne) {
  // In the canal (banks, squat) from several states; all three Table 7.8 settings.
  const PmtcCase s("config/scenarios/panama_canal_pmtc1.xml");
  int cases = 0, fewer = 0;
  for (int k = 1; k <= 3; ++k) {
    const auto pr = s.pilot({coeff("PMTC_Setting", std::to_string(k))});
    const auto ex =
        s.pilot({coeff("PMTC_Setting", std::to_string(k)), coeff("PMTC_Search", "exhaustive")});
    for (double off : {-40.0, -8.0, 0.0, 25.0})
      for (double dpsi : {-3.0, 2.0}) {
        const Measurement m = s.measure(off, units::deg(dpsi), units::deg(off > 0 ? -10 : 6));
        started(*pr, m);
        started(*ex, m);
        const bool prop = off == 0.0;  // one joint decision per setting
        const auto a = pr->search(m, true, prop), b = ex->search(m, true, prop);
        EXPECT_EQ(a.delta, b.delta) << "setting " << k << " offset " << off << " dpsi " << dpsi;
        EXPECT_EQ(a.telegraph, b.telegraph);
        EXPECT_EQ(a.cost, b.cost);
        ++cases;
        fewer += a.evaluated < b.evaluated;
      }
  }
  EXPECT_EQ(fewer, cases);  // and it did prune
}

TEST(PmtcSearch, ParallelCandidatesGiveTheSerialResult) {
  const PmtcCase s("config/scenarios/panama_canal_pmtc2.xml");
  const auto serial = s.pilot({}, 1);
  const auto parallel = s.pilot({}, 3);
  for (double off : {-30.0, 12.0}) {
    const Measurement m = s.measure(off, units::deg(1.0));
    started(*serial, m);
    started(*parallel, m);
    const auto a = serial->search(m, true, true), b = parallel->search(m, true, true);
    EXPECT_EQ(a.delta, b.delta);
    EXPECT_EQ(a.telegraph, b.telegraph);
    EXPECT_EQ(a.cost, b.cost);
    EXPECT_EQ(a.evaluated, b.evaluated);
  }
}

TEST(PmtcPredictor, CoarseHorizontalStepAgainstTheFullModelAtAFineStep) {
  // The default prediction (surge/sway/yaw, heave/roll/pitch held, RK4 steps <= 20 s) against
  // the full 6-DOF model with 0.1 s steps, in the canal (banks and squat at the predicted
  // positions), 90 s horizon, over rudder orders and telegraph positions.
  const PmtcCase s("config/scenarios/panama_canal_pmtc1.xml");
  const auto fast = s.pilot();
  const auto fine =
      s.pilot({coeff("PMTC_PredictionModel", "full"), coeff("PMTC_PredictionStep", "0.1", "s")});
  double worst = 0, worst_mid = 0, spread = 0;
  for (double off : {-30.0, 0.0, 20.0}) {
    const Measurement m = s.measure(off);
    started(*fast, m);
    started(*fine, m);
    for (double d : {-35.0, -10.0, 0.0, 14.0, 35.0})
      for (int n : {0, 3}) {
        const double rps = fast->telegraph()[static_cast<std::size_t>(n)];
        const auto a = fast->predict(m, units::deg(d), rps);
        const auto b = fine->predict(m, units::deg(d), rps);
        worst =
            std::max({worst, std::abs(a.eta_fore - b.eta_fore), std::abs(a.eta_aft - b.eta_aft)});
        worst_mid = std::max(worst_mid, std::abs(a.eta_mid - b.eta_mid));
        spread = std::max(spread, std::abs(b.eta_mid - off));
      }
  }
  std::printf(
      "prediction error (20 s, horizontal vs 0.1 s, 6-DOF): eta_M %.2f m, eta_F/A %.2f m; "
      "eta_M moves up to %.0f m over the horizon\n",
      worst_mid, worst, spread);
  EXPECT_LT(worst_mid, 0.5);  // measured 0.16 m
  EXPECT_LT(worst, 0.8);      // measured 0.30 m
  EXPECT_GT(spread, 15.0);    // the candidates do spread (23 m): the error is small against that
}

TEST(PmtcPredictor, PredictionsDoNotDisturbTheRun) {
  // A run whose pilot predicted with 3 threads equals the serial run bit for bit (the main
  // state, model and environment are never written by the predictions).
  Scenario sc = load_scenario(src("config/scenarios/panama_canal_pmtc1.xml"));
  sc.duration = 130.0;
  const RunOutput a = run_scenario(sc);
  sc.pilot_jobs = 3;
  const RunOutput b = run_scenario(sc);
  ASSERT_EQ(a.result.trajectory.rows.size(), b.result.trajectory.rows.size());
  for (std::size_t i = 0; i < a.result.trajectory.rows.size(); ++i)
    for (std::size_t j = 0; j < a.result.trajectory.rows[i].size(); ++j)
      if (!std::isnan(a.result.trajectory.rows[i][j])) {
        ASSERT_EQ(a.result.trajectory.rows[i][j], b.result.trajectory.rows[i][j]) << i << "," << j;
      }
  EXPECT_NEAR(a.config.dt * a.config.control_every, 0.2, 1e-12);  // RunFreq 5 Hz
}

/// Rudder orders only candidates, changed only at multiples of dt_delta; propeller orders only
/// the four telegraph rates, changed only at multiples of dt_n (rows every output period).
void expect_discrete_periodic(const study::StudyRun& r, const Trajectory& tr, double dt) {
  const auto t = tr.series("time"), order = tr.series("rudder_order"), n = tr.series("n1");
  const double rpm[4] = {23, 27.5, 37.5, 47.5};
  int rudder_changes = 0, prop_changes = 0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double q = order[i] / 2.0;
    if (std::abs(std::abs(order[i]) - 35.0) > 1e-9) {
      ASSERT_NEAR(q, std::round(q), 1e-9) << t[i];
    }
    // Row i shows the orders of the control tick at t[i] - dt (the tick before the state).
    auto crossed = [&](double period) {
      return std::floor((t[i] - dt + 1e-6) / period) > std::floor((t[i - 1] - dt + 1e-6) / period);
    };
    if (order[i] != order[i - 1]) {
      ++rudder_changes;
      ASSERT_TRUE(crossed(2.0)) << r.name << ": rudder order changed between " << t[i - 1]
                                << " and " << t[i];
    }
    if (t[i] > 1.0) {
      bool tele = false;
      for (double v : rpm) tele = tele || std::abs(n[i] - v) < 1e-9;
      ASSERT_TRUE(tele) << r.name << ": n " << n[i] << " rpm at " << t[i];
      if (n[i] != n[i - 1]) {
        ++prop_changes;
        ASSERT_TRUE(crossed(60.0)) << r.name << ": propeller changed at " << t[i];
      }
    }
  }
  EXPECT_GT(rudder_changes, 100);  // the sawtooth
  EXPECT_GT(prop_changes, 0);
}

TEST(PmtcCanalSlow, EverySettingCompletesTheTransitAndTheBestKeepsHalfABreadth) {
  std::vector<study::StudyRun> runs;
  for (int k = 1; k <= 3; ++k) {
    const std::string f = src("config/scenarios/panama_canal_pmtc" + std::to_string(k) + ".xml");
    Scenario sc = load_scenario(f);
    const RunOutput o = run_scenario(sc);
    runs.push_back(study::reduce_run(sc, o));  // the study's reduction of the run
    const auto& r = runs.back();
    EXPECT_EQ(o.result.end_reason, "end of track") << f;
    EXPECT_EQ(r.bank_contacts, 0) << f;
    EXPECT_EQ(r.groundings, 0) << f;
    EXPECT_TRUE(r.completed()) << f;
    expect_discrete_periodic(r, o.result.trajectory, o.config.dt);
    std::printf("PMTC %d canal: mean XTE %.2f m, max %.2f m (%.2f B), mean |rudder| %.2f deg\n", k,
                r.mean_xte, r.max_xte, r.max_xte / r.beam, r.mean_rudder);
  }
  const int best = study::best_pmtc(runs, runs[0].environment);
  ASSERT_GE(best, 0);
  EXPECT_LT(runs[static_cast<std::size_t>(best)].max_xte, 0.5 * runs[0].beam);
}

}  // namespace
}  // namespace ftsim
