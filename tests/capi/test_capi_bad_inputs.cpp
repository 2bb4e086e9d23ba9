// Bad inputs through the C interface (issue 22, docs/bad_inputs.md): NULL pointers, wrong files,
// NaN states and orders, time going backwards, steps that are no whole number of ticks, wrong
// counts, a closed handle: each gives its status code and a message naming the problem, never
// a crash; the handle stays usable afterwards.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <thread>

#include "ftsim/c/ftsim.h"

namespace {

const char* kAutopilot = "config/autopilots/l7_course_pid.xml";
const char* kShip = "config/ships/kvlcc2_mmg_l7";
const char* kScenario = "config/scenarios/l7_course_pid.xml";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

ftsim_controller* open_controller() {
  ftsim_controller* c = nullptr;
  char msg[256];
  EXPECT_EQ(ftsim_controller_open(kAutopilot, kShip, nullptr, &c, msg, sizeof msg), FTSIM_OK)
      << msg;
  return c;
}

ftsim_ship* open_ship() {
  ftsim_ship* s = nullptr;
  char msg[256];
  EXPECT_EQ(ftsim_ship_open_scenario(kScenario, &s, msg, sizeof msg), FTSIM_OK) << msg;
  return s;
}

ftsim_measurement straight(double t) {
  ftsim_measurement m;
  ftsim_measurement_init(&m);
  m.t = t;
  m.nu[0] = 1.179;
  m.n_rudders = 1;
  m.n_propellers = 1;
  m.rps[0] = 10.0;
  return m;
}

}  // namespace

TEST(CApiBadInputs, VersionAndStatusNames) {
  int major = -1, minor = -1;
  ftsim_abi_version(&major, &minor);
  EXPECT_EQ(major, FTSIM_ABI_VERSION_MAJOR);
  EXPECT_EQ(minor, FTSIM_ABI_VERSION_MINOR);
  ftsim_abi_version(nullptr, nullptr);  // accepted
  EXPECT_STREQ(ftsim_status_name(FTSIM_ERR_TIME), "bad time");
  EXPECT_STRNE(ftsim_version(), "");
}

TEST(CApiBadInputs, NullPointersGiveNullStatusAndAMessage) {
  char msg[256] = "unchanged";
  ftsim_controller* c = nullptr;
  EXPECT_EQ(ftsim_controller_open(nullptr, kShip, nullptr, &c, msg, sizeof msg), FTSIM_ERR_NULL);
  EXPECT_TRUE(contains(msg, "autopilot_file")) << msg;
  EXPECT_EQ(c, nullptr);
  EXPECT_EQ(ftsim_controller_open(kAutopilot, nullptr, nullptr, &c, msg, sizeof msg),
            FTSIM_ERR_NULL);
  EXPECT_EQ(ftsim_controller_open(kAutopilot, kShip, nullptr, nullptr, msg, sizeof msg),
            FTSIM_ERR_NULL);
  EXPECT_EQ(ftsim_controller_open(nullptr, nullptr, nullptr, &c, nullptr, 0), FTSIM_ERR_NULL);
  ftsim_ship* s = nullptr;
  EXPECT_EQ(ftsim_ship_open_scenario(nullptr, &s, msg, sizeof msg), FTSIM_ERR_NULL);

  // NULL handles
  ftsim_measurement m = straight(0);
  ftsim_orders o;
  EXPECT_EQ(ftsim_controller_step(nullptr, 0, &m, &o), FTSIM_ERR_NULL);
  EXPECT_EQ(ftsim_ship_step(nullptr, &o, 0.1, &m), FTSIM_ERR_NULL);
  EXPECT_STRNE(ftsim_controller_message(nullptr), "");
  EXPECT_STRNE(ftsim_ship_message(nullptr), "");
  ftsim_controller_close(nullptr);
  ftsim_ship_close(nullptr);

  // NULL structs on a good handle
  c = open_controller();
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(ftsim_controller_step(c, 0, nullptr, &o), FTSIM_ERR_NULL);
  EXPECT_TRUE(contains(ftsim_controller_message(c), "measurement")) << ftsim_controller_message(c);
  EXPECT_EQ(ftsim_controller_step(c, 0, &m, nullptr), FTSIM_ERR_NULL);
  EXPECT_EQ(ftsim_controller_status_get(c, nullptr), FTSIM_ERR_NULL);
  EXPECT_EQ(ftsim_controller_set_track(c, nullptr), FTSIM_ERR_NULL);
  EXPECT_EQ(ftsim_controller_step(c, 0, &m, &o), FTSIM_OK) << ftsim_controller_message(c);
  EXPECT_STREQ(ftsim_controller_message(c), "");
  ftsim_controller_close(&c);
  EXPECT_EQ(c, nullptr);
  // The closed handle's variable is NULL: a later call is refused, not a use after free.
  EXPECT_EQ(ftsim_controller_step(c, 1, &m, &o), FTSIM_ERR_NULL);
  ftsim_controller_close(&c);  // twice: nothing

  s = open_ship();
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(ftsim_ship_step(s, nullptr, 0.1, &m), FTSIM_ERR_NULL);
  EXPECT_EQ(ftsim_ship_get_state(s, nullptr), FTSIM_ERR_NULL);
  EXPECT_EQ(ftsim_ship_set_state(s, nullptr), FTSIM_ERR_NULL);
  EXPECT_EQ(ftsim_ship_environment(s, nullptr), FTSIM_ERR_NULL);
  EXPECT_EQ(ftsim_ship_get_info(s, nullptr), FTSIM_ERR_NULL);
  ftsim_ship_close(&s);
  EXPECT_EQ(s, nullptr);
  EXPECT_EQ(ftsim_ship_get_state(s, &m), FTSIM_ERR_NULL);
}

TEST(CApiBadInputs, WrongFilesGiveInputErrorsNamingThem) {
  char msg[512];
  ftsim_controller* c = nullptr;
  EXPECT_EQ(
      ftsim_controller_open("config/autopilots/no_such.xml", kShip, nullptr, &c, msg, sizeof msg),
      FTSIM_ERR_INPUT);
  EXPECT_TRUE(contains(msg, "no_such.xml")) << msg;
  EXPECT_EQ(
      ftsim_controller_open(kAutopilot, "config/ships/no_such_ship", nullptr, &c, msg, sizeof msg),
      FTSIM_ERR_INPUT);
  EXPECT_TRUE(contains(msg, "no_such_ship")) << msg;
  // A scenario file given as the autopilot file
  EXPECT_EQ(ftsim_controller_open(kScenario, kShip, nullptr, &c, msg, sizeof msg), FTSIM_ERR_INPUT);
  EXPECT_TRUE(contains(msg, "autopilot")) << msg;
  // A message buffer too small is truncated, never overrun
  char tiny[8];
  EXPECT_EQ(ftsim_controller_open("nope.xml", kShip, nullptr, &c, tiny, sizeof tiny),
            FTSIM_ERR_INPUT);
  EXPECT_EQ(std::string(tiny).size(), 7u);
  ftsim_ship* s = nullptr;
  EXPECT_EQ(ftsim_ship_open_scenario(kAutopilot, &s, msg, sizeof msg), FTSIM_ERR_INPUT);
  EXPECT_TRUE(contains(msg, "scenario")) << msg;
  EXPECT_EQ(s, nullptr);
  // Options: a missing track file, a bad option
  ftsim_controller_options o;
  ftsim_controller_options_init(&o);
  o.track_file = "tracks/no_such_track.xml";
  EXPECT_EQ(ftsim_controller_open("config/autopilots/l7_track_folding_adaptive_pid.xml", kShip, &o,
                                  &c, msg, sizeof msg),
            FTSIM_ERR_INPUT);
  EXPECT_TRUE(contains(msg, "no_such_track")) << msg;
  ftsim_controller_options_init(&o);
  o.jobs = 0;
  EXPECT_EQ(ftsim_controller_open(kAutopilot, kShip, &o, &c, msg, sizeof msg), FTSIM_ERR_INPUT);
  o.jobs = 1;
  o.control_period = -1;
  EXPECT_EQ(ftsim_controller_open(kAutopilot, kShip, &o, &c, msg, sizeof msg), FTSIM_ERR_INPUT);
  EXPECT_EQ(c, nullptr);
}

TEST(CApiBadInputs, NaNStatesAndWrongCountsAreRefusedAndTheHandleGoesOn) {
  ftsim_controller* c = open_controller();
  ASSERT_NE(c, nullptr);
  ftsim_orders o;
  ftsim_measurement m = straight(0);
  m.eta[0] = kNaN;
  EXPECT_EQ(ftsim_controller_step(c, 0, &m, &o), FTSIM_ERR_STATE);
  EXPECT_TRUE(contains(ftsim_controller_message(c), "eta x")) << ftsim_controller_message(c);
  m = straight(0);
  m.rudder[0] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(ftsim_controller_step(c, 0, &m, &o), FTSIM_ERR_STATE);
  m = straight(0);
  m.n_rudders = 3;
  EXPECT_EQ(ftsim_controller_step(c, 0, &m, &o), FTSIM_ERR_STATE);
  EXPECT_TRUE(contains(ftsim_controller_message(c), "3 rudders")) << ftsim_controller_message(c);
  m = straight(0);
  m.rudder_limit[0] = 7;
  EXPECT_EQ(ftsim_controller_step(c, 0, &m, &o), FTSIM_ERR_STATE);
  EXPECT_EQ(ftsim_controller_step(c, kNaN, &m, &o), FTSIM_ERR_STATE);
  m = straight(0);
  EXPECT_EQ(ftsim_controller_step(c, 0, &m, &o), FTSIM_OK) << ftsim_controller_message(c);
  EXPECT_EQ(o.n_rudders, 1);
  ftsim_controller_close(&c);

  ftsim_ship* s = open_ship();
  ASSERT_NE(s, nullptr);
  ftsim_measurement st;
  ASSERT_EQ(ftsim_ship_get_state(s, &st), FTSIM_OK);
  ftsim_measurement bad = st;
  bad.nu[5] = kNaN;
  EXPECT_EQ(ftsim_ship_set_state(s, &bad), FTSIM_ERR_STATE);
  EXPECT_TRUE(contains(ftsim_ship_message(s), "nu r")) << ftsim_ship_message(s);
  ftsim_orders order;
  std::memset(&order, 0, sizeof order);
  order.n_rudders = 1;
  order.n_propellers = 1;
  order.rudder_status[0] = 2;
  order.rps[0] = st.rps[0];
  order.rudder[0] = kNaN;
  ftsim_ship_info info;
  ASSERT_EQ(ftsim_ship_get_info(s, &info), FTSIM_OK);
  EXPECT_EQ(ftsim_ship_step(s, &order, info.tick, &st), FTSIM_ERR_STATE);
  order.rudder[0] = 0.1;
  order.rudder_status[0] = 5;
  EXPECT_EQ(ftsim_ship_step(s, &order, info.tick, &st), FTSIM_ERR_STATE);
  order.rudder_status[0] = 2;
  order.n_propellers = 2;
  EXPECT_EQ(ftsim_ship_step(s, &order, info.tick, &st), FTSIM_ERR_STATE);
  order.n_propellers = 1;
  // The refused calls changed nothing: the ship is still at t = 0 and steps on.
  ASSERT_EQ(ftsim_ship_get_state(s, &st), FTSIM_OK);
  EXPECT_EQ(st.t, 0.0);
  EXPECT_EQ(ftsim_ship_step(s, &order, info.tick, &st), FTSIM_OK) << ftsim_ship_message(s);
  EXPECT_EQ(st.t, info.tick);
  ftsim_ship_close(&s);
}

TEST(CApiBadInputs, TimeBackwardsAndStepsThatAreNoWholeNumberOfTicks) {
  ftsim_controller* c = open_controller();
  ASSERT_NE(c, nullptr);
  ftsim_orders o;
  ftsim_measurement m = straight(1.0);
  ASSERT_EQ(ftsim_controller_step(c, 1.0, &m, &o), FTSIM_OK);
  m.t = 0.5;
  EXPECT_EQ(ftsim_controller_step(c, 0.5, &m, &o), FTSIM_ERR_TIME);
  EXPECT_TRUE(contains(ftsim_controller_message(c), "backwards")) << ftsim_controller_message(c);
  m.t = 1.0;
  EXPECT_EQ(ftsim_controller_step(c, 1.0, &m, &o), FTSIM_OK);  // the same time: held orders
  // reset: the next step is a first step again, at any time
  EXPECT_EQ(ftsim_controller_reset(c), FTSIM_OK);
  m.t = 0.0;
  EXPECT_EQ(ftsim_controller_step(c, 0.0, &m, &o), FTSIM_OK) << ftsim_controller_message(c);
  ftsim_controller_close(&c);

  ftsim_ship* s = open_ship();
  ASSERT_NE(s, nullptr);
  ftsim_ship_info info;
  ASSERT_EQ(ftsim_ship_get_info(s, &info), FTSIM_OK);
  ftsim_measurement st;
  ASSERT_EQ(ftsim_ship_get_state(s, &st), FTSIM_OK);
  ftsim_orders order;
  std::memset(&order, 0, sizeof order);
  order.n_rudders = 1;
  order.n_propellers = 1;
  order.rudder_status[0] = 2;
  order.rps[0] = st.rps[0];
  EXPECT_EQ(ftsim_ship_step(s, &order, -info.tick, &st), FTSIM_ERR_TIME);
  EXPECT_EQ(ftsim_ship_step(s, &order, 0.0, &st), FTSIM_ERR_TIME);
  EXPECT_EQ(ftsim_ship_step(s, &order, 1.5 * info.tick, &st), FTSIM_ERR_TIME);
  EXPECT_TRUE(contains(ftsim_ship_message(s), "whole multiple")) << ftsim_ship_message(s);
  EXPECT_EQ(ftsim_ship_step(s, &order, kNaN, &st), FTSIM_ERR_TIME);
  EXPECT_EQ(ftsim_ship_step(s, &order, 3 * info.tick, &st), FTSIM_OK) << ftsim_ship_message(s);
  EXPECT_DOUBLE_EQ(st.t, 3 * info.tick);
  ftsim_ship_close(&s);
}

TEST(CApiBadInputs, EditsThatCannotApplyKeepTheController) {
  ftsim_controller* c = open_controller();
  ASSERT_NE(c, nullptr);
  // COURSECONTROL without speed control: a desired speed has nothing to act on.
  EXPECT_EQ(ftsim_controller_set_desired_speed(c, 1.0), FTSIM_ERR_INPUT);
  EXPECT_TRUE(contains(ftsim_controller_message(c), "SpeedControl")) << ftsim_controller_message(c);
  EXPECT_EQ(ftsim_controller_set_desired_speed(c, kNaN), FTSIM_ERR_STATE);
  EXPECT_EQ(ftsim_controller_set_track(c, "tracks/no_such_track.xml"), FTSIM_ERR_INPUT);
  ftsim_orders o;
  ftsim_measurement m = straight(0);
  EXPECT_EQ(ftsim_controller_step(c, 0, &m, &o), FTSIM_OK) << ftsim_controller_message(c);
  ftsim_controller_status s;
  ASSERT_EQ(ftsim_controller_status_get(c, &s), FTSIM_OK);
  EXPECT_EQ(s.n_rudders, 1);
  EXPECT_TRUE(std::isfinite(s.heading_error));
  char buf[4];
  EXPECT_EQ(ftsim_controller_event_text(c, 0, buf, sizeof buf), FTSIM_ERR_STATE);  // no events
  EXPECT_EQ(ftsim_controller_warning_text(c, -1, buf, sizeof buf), FTSIM_ERR_STATE);
  ftsim_controller_close(&c);
}

TEST(CApiBadInputs, HandlesAreIndependentAcrossThreads) {
  // Two controllers on two threads, and one on this thread: the same inputs give the same
  // orders (no shared state between handles).
  auto run = [](double* rudder) {
    ftsim_controller* c = open_controller();
    if (!c) return;
    ftsim_orders o;
    for (int k = 0; k < 200; ++k) {
      ftsim_measurement m = straight(0.05 * k);
      m.eta[5] = 0.1;  // off course: the controller steers
      ftsim_controller_step(c, m.t, &m, &o);
    }
    *rudder = o.rudder[0];
    ftsim_controller_close(&c);
  };
  double a = kNaN, b = kNaN, ref = kNaN;
  std::thread ta(run, &a), tb(run, &b);
  run(&ref);
  ta.join();
  tb.join();
  EXPECT_TRUE(std::isfinite(ref));
  EXPECT_NE(ref, 0.0);
  EXPECT_EQ(a, ref);
  EXPECT_EQ(b, ref);
}

TEST(CApiEdits, DesiredSpeedMovesThePropellerOrder) {
  // The Panama adaptive PID with speed control (thesis 10.2.4): at the same measured speed, a
  // lower desired speed gives a lower propeller order than a higher one.
  auto rps_after = [](double desired) {
    ftsim_controller* c = nullptr;
    char msg[256];
    EXPECT_EQ(ftsim_controller_open("config/autopilots/qflex_track_panama_adaptive_pid_speed.xml",
                                    "config/ships/qflex_lng", nullptr, &c, msg, sizeof msg),
              FTSIM_OK)
        << msg;
    if (!c) return kNaN;
    EXPECT_EQ(ftsim_controller_set_desired_speed(c, desired), FTSIM_OK)
        << ftsim_controller_message(c);
    ftsim_controller_status s;
    ftsim_controller_status_get(c, &s);
    ftsim_orders o;
    ftsim_measurement m;
    for (int k = 0; k <= 600; ++k) {
      ftsim_measurement_init(&m);
      m.t = 0.1 * k;
      m.nu[0] = 4.0;
      m.n_rudders = s.n_rudders;
      m.n_propellers = s.n_propellers;
      for (int i = 0; i < s.n_propellers; ++i) m.rps[i] = 1.0;
      EXPECT_EQ(ftsim_controller_step(c, m.t, &m, &o), FTSIM_OK) << ftsim_controller_message(c);
    }
    ftsim_controller_close(&c);
    return o.rps[0];
  };
  const double slow = rps_after(2.0), fast = rps_after(6.0);
  EXPECT_LT(slow, 1.0);
  EXPECT_GT(fast, 1.0);
}

TEST(CApiBadInputs, StepsAfterTheEndAreRefusedWithTheReason) {
  // A ship set aground (keel 5 m below its equilibrium in the 14.4 m Panama canal): its run has
  // ended, a step says so and gives the state; a new state starts it again.
  ftsim_ship* s = nullptr;
  char msg[256];
  ASSERT_EQ(ftsim_ship_open_scenario("config/scenarios/panama_canal.xml", &s, msg, sizeof msg),
            FTSIM_OK)
      << msg;
  ftsim_measurement st, good;
  ASSERT_EQ(ftsim_ship_get_state(s, &good), FTSIM_OK);
  ftsim_ship_info info;
  ASSERT_EQ(ftsim_ship_get_info(s, &info), FTSIM_OK);
  ftsim_measurement aground = good;
  aground.eta[2] += 5.0;
  ASSERT_EQ(ftsim_ship_set_state(s, &aground), FTSIM_OK) << ftsim_ship_message(s);
  ftsim_orders o;
  std::memset(&o, 0, sizeof o);
  o.n_rudders = good.n_rudders;
  o.n_propellers = good.n_propellers;
  for (int i = 0; i < good.n_rudders; ++i) o.rudder_status[i] = 2;
  for (int i = 0; i < good.n_propellers; ++i) o.rps[i] = good.rps[i];
  EXPECT_EQ(ftsim_ship_step(s, &o, info.tick, &st), FTSIM_ERR_STOPPED);
  EXPECT_TRUE(contains(ftsim_ship_message(s), "grounding")) << ftsim_ship_message(s);
  EXPECT_EQ(st.eta[2], aground.eta[2]);
  int n = 0;
  ASSERT_EQ(ftsim_ship_events(s, &n), FTSIM_OK);
  EXPECT_GE(n, 1);
  char text[128];
  EXPECT_EQ(ftsim_ship_event_text(s, 0, text, sizeof text), FTSIM_OK);
  EXPECT_TRUE(contains(text, "grounding")) << text;
  ASSERT_EQ(ftsim_ship_set_state(s, &good), FTSIM_OK);
  EXPECT_EQ(ftsim_ship_step(s, &o, info.tick, &st), FTSIM_OK) << ftsim_ship_message(s);
  ftsim_ship_close(&s);

  // A controller at the end of its course (vaarlengte 120 s): STOPPED, the last orders, why.
  ftsim_controller* c = open_controller();
  ASSERT_NE(c, nullptr);
  ftsim_orders orders;
  ftsim_status cs = FTSIM_OK;
  for (int k = 0; k <= 2000 && cs == FTSIM_OK; ++k) {
    const ftsim_measurement m = straight(0.1 * k);
    cs = ftsim_controller_step(c, m.t, &m, &orders);
  }
  EXPECT_EQ(cs, FTSIM_ERR_STOPPED);
  EXPECT_TRUE(contains(ftsim_controller_message(c), "vaarlengte")) << ftsim_controller_message(c);
  EXPECT_EQ(orders.n_rudders, 1);
  ftsim_controller_status status;
  ASSERT_EQ(ftsim_controller_status_get(c, &status), FTSIM_OK);
  EXPECT_EQ(status.finished, 1);
  ftsim_controller_close(&c);
}
