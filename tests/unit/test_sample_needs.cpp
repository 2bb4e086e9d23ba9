// What is sampled (issue 9, docs/environment.md): the forces read of the banks only `present` and
// the lateral profile, so the RK4 stages sample no bank lines, the profile is sampled only for a
// ship with a component that reads it, and the trajectory is the same to the bit. Checked on the
// Panama canal section with the Q-Flex LNG carrier (bank and squat components): the reduced
// sample equals the full one in everything the forces read, and the derivative without a
// breakdown (no lines) equals the one with it. Also: the segment prefilter of the track distance
// gives exactly the hypot of the nearest segment.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "ftsim/autopilot/guidance/los.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/scenario/scenario.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "ftsim/sim/dynamics.hpp"

using namespace ftsim;

namespace {
std::string src(const std::string& rel) { return std::string(FTSIM_SOURCE_DIR) + "/" + rel; }
}  // namespace

TEST(SampleNeeds, ReducedCanalSampleEqualsTheFullOneInWhatTheForcesRead) {
  const auto ship = load_ship(src("config/ships/qflex_lng"));
  ASSERT_TRUE(ship->reads_bank_profile());  // the bank component and squat's blockage
  const Scenario sc = load_scenario(src("config/scenarios/panama_canal.xml"));
  const auto env = make_environment(sc.environment, ship->particulars);
  int with_bank = 0;
  // Along WP1-WP2 and across the canal (centreline to beyond the bank line), both directions.
  for (int i = 0; i < 60; ++i)
    for (double off : {-120.0, -80.0, -30.0, 0.0, 25.0, 70.0, 95.0, 140.0})
      for (double psi_deg : {232.05, 52.05, 240.0}) {
        const double s = 200.0 + 40.0 * i, a = units::deg(232.05);
        Vec6 eta = Vec6::Zero(), nu = Vec6::Zero();
        eta << 20507 + s * std::cos(a) - off * std::sin(a),
            6354 + s * std::sin(a) + off * std::cos(a), 0, 0, 0, units::deg(psi_deg);
        nu[0] = 4.0;
        const EnvironmentSample full = env->sample(0.0, eta, nu, ship->particulars);
        EnvironmentSample part;
        SampleNeeds n;
        n.bank_lines = false;
        env->sample_into(0.0, eta, nu, ship->particulars, n, part);
        EXPECT_EQ(part.bank.present, full.bank.present);
        EXPECT_EQ(part.depth, full.depth);
        EXPECT_EQ(part.depth_bow, full.depth_bow);
        EXPECT_EQ(part.depth_stern, full.depth_stern);
        EXPECT_EQ(part.outside_domain, full.outside_domain);
        EXPECT_EQ(part.bank.heading_rel, full.bank.heading_rel);
        EXPECT_EQ(part.bank.profile_start, full.bank.profile_start);
        EXPECT_EQ(part.bank.profile_step, full.bank.profile_step);
        if (full.bank.profile_step > 0) {
          EXPECT_EQ(part.bank.depth_port, full.bank.depth_port);
          EXPECT_EQ(part.bank.depth_starboard, full.bank.depth_starboard);
        }
        EXPECT_TRUE(std::isinf(part.bank.dist_port) && std::isinf(part.bank.dist_starboard));
        with_bank += full.bank.present ? 1 : 0;
        // No profile asked for: none given, the rest unchanged.
        n.bank_profile = false;
        env->sample_into(0.0, eta, nu, ship->particulars, n, part);
        EXPECT_EQ(part.bank.profile_step, 0.0);
        EXPECT_EQ(part.bank.present, full.bank.present);
        EXPECT_EQ(part.depth, full.depth);
      }
  EXPECT_GT(with_bank, 1000);
}

TEST(SampleNeeds, DerivativeWithoutBankLinesEqualsTheFullOne) {
  const auto ship = load_ship(src("config/ships/qflex_lng"));
  const Scenario sc = load_scenario(src("config/scenarios/panama_canal.xml"));
  const auto env = make_environment(sc.environment, ship->particulars);
  ShipDynamics dyn(*ship, *env);
  Actuators act;
  act.rudder.assign(ship->rudders.size(), units::deg(10));
  act.rps.assign(ship->propellers.size(), 1.0);
  int compared = 0;
  for (int i = 0; i < 40; ++i)
    for (double off : {-90.0, -40.0, 0.0, 30.0, 85.0}) {
      const double s = 300.0 + 50.0 * i, a = units::deg(232.05);
      RigidState st;
      st.eta << 20507 + s * std::cos(a) - off * std::sin(a),
          6354 + s * std::sin(a) + off * std::cos(a), 0.3, 0.01, -0.002, a + 0.05 * std::sin(i);
      st.nu << 4.1, -0.1, 0.01, 0.001, 0, 0.002;
      const StateVector x = pack(st);
      StateVector stage, tick;
      DynamicsBreakdown bd;
      dyn.derivative(1.0, x, act, tick, &bd);  // as at the end of a tick: bank lines sampled
      dyn.derivative(1.0, x, act, stage);      // as in an RK4 stage: none
      for (int k = 0; k < 12; ++k) EXPECT_EQ(stage[k], tick[k]) << k;
      compared += bd.env.bank.present && std::isfinite(bd.env.bank.dist_port) ? 1 : 0;
    }
  EXPECT_GT(compared, 100);
}

// BankSampling::extrapolate (docs/environment.md): a stage within one tick after the last two
// tick ends takes the canal geometry on their line, close to the exact one for a ship moving
// steadily across the canal; without that history (the first tick, or further on) it samples
// exactly, to the bit.
TEST(SampleNeeds, ExtrapolatedStageGeometryIsCloseToTheExactOneAndExactWithoutHistory) {
  const auto ship = load_ship(src("config/ships/qflex_lng"));
  const Scenario sc = load_scenario(src("config/scenarios/panama_canal.xml"));
  const auto env = make_environment(sc.environment, ship->particulars);
  Actuators act;
  act.rudder.assign(ship->rudders.size(), units::deg(10));
  act.rps.assign(ship->propellers.size(), 1.0);
  const double a = units::deg(232.05), dt = 0.1;
  auto state = [&](double t) {  // along WP1-WP2, drifting across at 0.5 m/s
    const double s = 900.0 + 4.0 * t, off = 40.0 + 0.5 * t;
    RigidState st;
    st.eta << 20507 + s * std::cos(a) - off * std::sin(a),
        6354 + s * std::sin(a) + off * std::cos(a), 0.3, 0.0, 0.0, a;
    st.nu << 4.0, 0.5, 0, 0, 0, 0;
    return pack(st);
  };
  ShipDynamics exact(*ship, *env), ext(*ship, *env);
  ext.set_bank_sampling(BankSampling::extrapolate);
  StateVector xd_exact, xd_ext;
  DynamicsBreakdown bd;
  // No history yet: sampled exactly.
  exact.derivative(0.5 * dt, state(0.5 * dt), act, xd_exact);
  ext.derivative(0.5 * dt, state(0.5 * dt), act, xd_ext);
  for (int k = 0; k < 12; ++k) EXPECT_EQ(xd_ext[k], xd_exact[k]) << k;
  ext.derivative(0.0, state(0.0), act, xd_ext, &bd);  // two tick ends
  ASSERT_TRUE(bd.env.bank.present);
  ext.derivative(dt, state(dt), act, xd_ext, &bd);
  for (double f : {0.5, 1.0}) {
    const double t = dt + f * dt;
    exact.derivative(t, state(t), act, xd_exact);
    ext.derivative(t, state(t), act, xd_ext);
    for (int k = 6; k < 12; ++k)
      EXPECT_NEAR(xd_ext[k], xd_exact[k], 1e-4 * std::abs(xd_exact[k]) + 1e-12) << f << " " << k;
  }
  // More than one tick after the last tick end: exact again.
  exact.derivative(3.5 * dt, state(3.5 * dt), act, xd_exact);
  ext.derivative(3.5 * dt, state(3.5 * dt), act, xd_ext);
  for (int k = 0; k < 12; ++k) EXPECT_EQ(xd_ext[k], xd_exact[k]) << k;
}

TEST(SampleNeeds, TrackDistanceEqualsTheHypotOfTheNearestSegment) {
  // The definition: the hypot of every segment's offset, the first smallest (sign: side of it).
  auto reference = [](const std::vector<autopilot::Waypoint>& pts, double x, double y) {
    double best = std::numeric_limits<double>::infinity(), signed_best = 0;
    for (std::size_t i = 1; i < pts.size(); ++i) {
      const double ax = pts[i - 1].x, ay = pts[i - 1].y, dx = pts[i].x - ax, dy = pts[i].y - ay;
      const double s = std::clamp(((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
      const double d = std::hypot(x - (ax + s * dx), y - (ay + s * dy));
      if (d < best) best = d, signed_best = dx * (y - ay) - dy * (x - ax) < 0 ? -d : d;
    }
    return signed_best;
  };
  std::vector<autopilot::Waypoint> pts;
  for (int k = 0; k <= 30; ++k) {
    autopilot::Waypoint w;
    w.x = 400.0 * k;
    w.y = 250.0 * std::sin(0.6 * k) + (k % 4 == 0 ? 80.0 : 0.0);
    pts.push_back(w);
  }
  int n = 0;
  for (double x = -500; x <= 12500; x += 37.3)
    for (double y = -600; y <= 600; y += 29.9) {
      EXPECT_EQ(autopilot::distance_to_track(pts, x, y), reference(pts, x, y)) << x << " " << y;
      ++n;
    }
  // on the waypoints and their bisectors, where two segments are equally near
  for (std::size_t k = 0; k < pts.size(); ++k)
    EXPECT_EQ(autopilot::distance_to_track(pts, pts[k].x, pts[k].y + 10.0),
              reference(pts, pts[k].x, pts[k].y + 10.0));
  EXPECT_GT(n, 10000);
  // A folded track (random waypoints in a 2 km square: crossing segments, overlapping bounding
  // boxes, the nearest segment's box not the nearest box) and points inside and far outside it.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> in_box(0.0, 2000.0), around(-6000.0, 8000.0);
  std::vector<autopilot::Waypoint> folded(60);
  for (auto& w : folded) w.x = in_box(rng), w.y = in_box(rng);
  for (int k = 0; k < 20000; ++k) {
    const double x = k % 2 ? in_box(rng) : around(rng), y = k % 2 ? in_box(rng) : around(rng);
    ASSERT_EQ(autopilot::distance_to_track(folded, x, y), reference(folded, x, y)) << x << " " << y;
  }
}

TEST(ForceScratch, RememberedAtan2IsStdAtan2BitForBit) {
  // Twin propellers share their inflow angles through the memo; +0 and -0 (atan2(+-0, -1) =
  // +-pi) and NaN must not be confused with each other.
  ForceScratch s;
  s.resize(2);
  const double args[][2] = {{0.0, -1.0},         {-0.0, -1.0}, {0.3, 2.0},
                            {0.3, 2.0},          {-0.0, -1.0}, {1e-300, -0.0},
                            {std::nan(""), 1.0}, {0.3, 2.0},   {2.0, 0.3}};
  for (int round = 0; round < 3; ++round)
    for (const auto& a : args) {
      const double want = std::atan2(a[0], a[1]), got = s.atan2(a[0], a[1]);
      if (std::isnan(want))
        EXPECT_TRUE(std::isnan(got));
      else
        EXPECT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(want))
            << a[0] << " " << a[1];
    }
}
