// Bank interaction: symmetry, sign, monotonic growth, a ship on a symmetric canal's centreline.
#include <gtest/gtest.h>

#include <cmath>

#include "env_test_ship.hpp"
#include "ftsim/environment/confined_environment.hpp"
#include "ftsim/model/bank_model.hpp"

using namespace ftsim;

namespace {

std::unique_ptr<ConfinedEnvironment> canal(double depth, double width = 300.0, double slope = 3.0) {
  auto env = std::make_unique<ConfinedEnvironment>();
  CanalSectionSpec s;
  s.x = {0, 30000};
  s.y = {0, 0};
  s.bottom_width = width;
  s.depth = depth;
  s.slope_port = s.slope_starboard = slope;
  env->depth = std::make_unique<CanalSection>(s, SourceLocation{});
  env->rho = 1025;
  return env;
}

BankCoefficients fitted() {
  BankCoefficients c;
  c.a_y0 = 0.0285524;
  c.a_y1 = -0.00323597;
  c.a_yT = 0.0126678;
  c.a_n0 = 0.0424887;
  c.a_n1 = -0.0972324;
  c.a_nT = 0.00104253;
  return c;
}

Particulars kvlcc2() {
  Particulars p;
  p.lpp = 320;
  p.beam = 58;
  p.draft = 20.8;
  p.volume = 312600;
  return p;
}

BankForce force_at(const ConfinedEnvironment& env, double offset, double speed, double vt2) {
  Vec6 eta = Vec6::Zero(), nu = Vec6::Zero();
  eta << 5000, offset, 0, 0, 0, 0;
  nu[0] = speed;
  const Particulars p = kvlcc2();
  const EnvironmentSample e = env.sample(0, eta, nu, p);
  return bank_force(fitted(), e, p.lpp, p.beam, p.draft, speed, vt2);
}

/// The KVLCC2 at 4 m/s with the rudder amidships, 55 m off the centre of a 200 m canal with
/// vertical quay walls (depth 26 m): the bank draws it into the wall (into `sink`, if any).
RunResult run_towards_a_quay_wall(RowSink* sink) {
  const auto ship = envtest::kvlcc2_with(envtest::kBankComponent, "bank_contact");
  auto env = std::make_unique<ConfinedEnvironment>();
  CanalSectionSpec s;
  s.x = {0, 30000};
  s.y = {0, 0};
  s.bottom_width = 200;  // quay walls at +-100 m
  s.depth = 26;
  s.slope_port = s.slope_starboard = 0;
  env->depth = std::make_unique<CanalSection>(s, SourceLocation{});
  const SteadyApproach a = steady_approach(*ship, *env, 4.0, std::nullopt, 0.0, 2000.0, 55.0);
  SimConfig cfg;
  cfg.dt = default_dt(ship->particulars);
  cfg.t_max = 1500;
  Commands c;
  c.rudder = {0.0};
  c.rps = {a.rps};
  FixedPilot pilot(c);
  const Simulation sim(*ship, *env, cfg);
  if (!sink) return sim.run(a.init, pilot);
  return sim.run(a.init, pilot, *sink);
}

}  // namespace

TEST(EnvBank, CentrelineOfASymmetricCanalGivesExactlyZero) {
  const auto env = canal(26.0);
  const BankForce f = force_at(*env, 0.0, 4.0, 20.0);
  EXPECT_EQ(f.chi, 0.0);
  EXPECT_EQ(f.y, 0.0);
  EXPECT_EQ(f.n, 0.0);
}

TEST(EnvBank, OffsetTowardsABankGivesSuctionAndBowAwayGrowingAsTheBankNears) {
  const auto env = canal(26.0);
  double last_y = 0, last_n = 0, last_chi = 0;
  for (double off : {10.0, 30.0, 50.0, 70.0}) {  // towards the starboard bank
    const BankForce f = force_at(*env, off, 4.0, 20.0);
    EXPECT_GT(f.chi, last_chi) << off;
    EXPECT_GT(f.y, last_y) << "suction to starboard grows, offset " << off;
    EXPECT_LT(f.n, last_n) << "bow pushed away (to port) grows, offset " << off;
    last_y = f.y;
    last_n = f.n;
    last_chi = f.chi;
  }
  // Mirror: towards the port bank, the same magnitudes with opposite signs.
  const BankForce s = force_at(*env, 50.0, 4.0, 20.0), p = force_at(*env, -50.0, 4.0, 20.0);
  EXPECT_NEAR(p.y, -s.y, 1e-9 * std::abs(s.y));
  EXPECT_NEAR(p.n, -s.n, 1e-9 * std::abs(s.n));
}

TEST(EnvBank, ProximityAndBowAwayMomentGrowAsDepthDecreases) {
  // From 100 % down to 10 % UKC, same canal, same offset and loading: the blockage-weighted
  // proximity chi and the bow-away moment grow monotonically. The fitted sway force does not:
  // its UKC term (a_y1 < 0) makes the attraction peak and then fall towards low UKC, turning to
  // repulsion at 10 % UKC with the propeller stopped, as measured in tests C and H
  // (docs/bank_model.md).
  double last_chi = 0, last_n = 0;
  for (double h : {41.6, 33.3, 29.1, 26.0, 24.0, 22.9}) {
    const auto env = canal(h);
    const BankForce f = force_at(*env, 50.0, 4.0, 20.0);
    EXPECT_GT(f.chi, last_chi) << h;
    EXPECT_LT(f.n, last_n) << h;
    EXPECT_GT(f.y, 0.0) << "still attraction with the propeller working, h = " << h;
    last_chi = f.chi;
    last_n = f.n;
  }
  const auto shallow = canal(22.9);  // 10 % UKC, propeller stopped: repulsion
  EXPECT_LT(force_at(*shallow, 50.0, 4.0, 0.0).y, 0.0);
  const auto deep = canal(41.6);  // 100 % UKC, propeller stopped: attraction
  EXPECT_GT(force_at(*deep, 50.0, 4.0, 0.0).y, 0.0);
}

TEST(EnvBank, KvlccOnTheCentrelineOfASymmetricCanalKeepsStraight) {
  const auto ship = envtest::kvlcc2_with(envtest::kBankComponent, "bank_centre");
  const auto env = canal(26.0);
  const SteadyApproach a = steady_approach(*ship, *env, 4.0, std::nullopt, 0.0, 2000.0, 0.0);
  SimConfig cfg;
  cfg.dt = default_dt(ship->particulars);
  cfg.t_max = 400;
  cfg.output_every = 50;
  Commands c;
  c.rudder = {0.0};
  c.rps = {a.rps};
  FixedPilot pilot(c);
  const RunResult r = Simulation(*ship, *env, cfg).run(a.init, pilot);
  EXPECT_TRUE(r.events.empty());
  EXPECT_LT(std::abs(r.final_state.eta[1]), 1e-6);
  EXPECT_LT(std::abs(r.final_state.eta[kYaw]), 1e-9);
  EXPECT_GT(r.final_state.eta[0], 2000.0 + 0.9 * 4.0 * 400);
}

TEST(EnvBank, KvlccOffTheCentreIsDrawnTowardsTheNearBank) {
  const auto ship = envtest::kvlcc2_with(envtest::kBankComponent, "bank_off");
  const auto env = canal(26.0);
  const SteadyApproach a = steady_approach(*ship, *env, 4.0, std::nullopt, 0.0, 2000.0, 40.0);
  SimConfig cfg;
  cfg.dt = default_dt(ship->particulars);
  cfg.t_max = 120;
  Commands c;
  c.rudder = {0.0};
  c.rps = {a.rps};
  FixedPilot pilot(c);
  const RunResult r = Simulation(*ship, *env, cfg).run(a.init, pilot);
  // Bow turned away (to port, psi < 0) by the bank moment; the first sway is towards the bank.
  EXPECT_LT(r.final_state.eta[kYaw], -1e-4);
  const auto v = r.trajectory.series("v");
  ASSERT_GT(v.size(), 10u);
  EXPECT_GT(v[10], 0.0);
}

TEST(EnvBank, KvlccCloseToAQuayWallEndsTheRunWithABankContactEvent) {
  const RunResult r = run_towards_a_quay_wall(nullptr);
  ASSERT_EQ(r.end_reason, "bank contact");
  const Event& e = r.events.back();
  EXPECT_EQ(e.kind, "bank_contact");
  EXPECT_GT(e.t, 10.0) << "not at once: the ship starts with 16 m clearance";
  std::printf("bank contact at t = %.1f s, y = %.2f m, psi = %.2f deg (%s)\n", e.t, e.y,
              units::to_deg(r.final_state.eta[kYaw]), e.detail.c_str());
  // At contact some hull station's side is at the wall: |y| + B/2 + L/2 |sin psi| >= 100 m.
  const double psi = r.final_state.eta[kYaw];
  EXPECT_GE(std::abs(e.y) + 29.0 + 160.0 * std::abs(std::sin(psi)), 100.0 - 0.5);
  EXPECT_LT(std::abs(e.y) + 29.0, 100.0 + 1.0);  // midship itself never went through the wall
}

TEST(EnvBank, TheBankContactReachesTheSinkAsItHappens) {
  // Events go through the run's sink like rows (record/record.hpp): the contact arrives after
  // the rows before it and before end(), equal to the result's event.
  struct Recorder : RowSink {
    std::vector<Event> events;
    double last_row_t = -1, row_t_at_event = -1;
    bool ended = false, event_before_end = false;
    void begin(const std::vector<Column>&) override {}
    void row(std::span<const double> v) override { last_row_t = v[0]; }
    void event(const Event& e) override {
      events.push_back(e);
      row_t_at_event = last_row_t;
      event_before_end = !ended;
    }
    void end() override { ended = true; }
  };
  Recorder rec;
  const RunResult r = run_towards_a_quay_wall(&rec);
  ASSERT_EQ(r.end_reason, "bank contact");
  ASSERT_EQ(rec.events.size(), r.events.size());
  const Event& e = rec.events.back();
  EXPECT_EQ(e.kind, "bank_contact");
  EXPECT_EQ(e.t, r.events.back().t);
  EXPECT_EQ(e.y, r.events.back().y);
  EXPECT_TRUE(rec.event_before_end);
  EXPECT_TRUE(rec.ended);
  EXPECT_LT(rec.row_t_at_event, e.t) << "the row of the contact's own tick comes after it";
  EXPECT_GT(rec.row_t_at_event, e.t - 2.0) << "the rows up to the contact came first";
  EXPECT_EQ(rec.last_row_t, e.t) << "the run ends with the row at the contact";
}
