// The C interface (docs/embedding.md): one controller step at its control tick (adaptive PID,
// fuzzy, VOLG_BAAN on the L7 folding line; PMTC1 on the Panama canal) and one ship step (one
// tick of the L7 model, of the Q-Flex in the Panama canal). The controller is replayed on the
// measurements of a recorded host run, so only the controller's step is timed.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "ftsim/c/ftsim.h"

namespace {

std::string path(const std::string& rel) { return std::string(FTSIM_SOURCE_DIR) + "/" + rel; }

struct Recorded {
  std::vector<ftsim_measurement> m;
  double period = 0;
};

/// The measurements at the control ticks of a host run (ship + controller through the interface).
Recorded record(const std::string& scenario, const std::string& autopilot, const std::string& ship,
                int ticks) {
  Recorded r;
  char msg[256];
  ftsim_ship* s = nullptr;
  ftsim_ship_open_scenario(path(scenario).c_str(), &s, msg, sizeof msg);
  ftsim_ship_info info;
  ftsim_ship_get_info(s, &info);
  ftsim_controller_options o;
  ftsim_controller_options_init(&o);
  o.control_period = info.control_period;
  const std::string sc = path(scenario);
  o.environment_scenario = sc.c_str();
  ftsim_controller* c = nullptr;
  ftsim_controller_open(path(autopilot).c_str(), path(ship).c_str(), &o, &c, msg, sizeof msg);
  ftsim_measurement m;
  ftsim_ship_get_state(s, &m);
  ftsim_orders orders;
  for (int k = 0; k < ticks; ++k) {
    r.m.push_back(m);
    if (ftsim_controller_step(c, m.t, &m, &orders) != FTSIM_OK) break;
    if (ftsim_ship_step(s, &orders, info.control_period, &m) != FTSIM_OK) break;
  }
  r.period = info.control_period;
  ftsim_controller_close(&c);
  ftsim_ship_close(&s);
  return r;
}

void controller_step(benchmark::State& state, const char* scenario, const char* autopilot,
                     const char* ship, int ticks) {
  const Recorded r = record(scenario, autopilot, ship, ticks);
  char msg[256];
  ftsim_controller_options o;
  ftsim_controller_options_init(&o);
  o.control_period = r.period;
  const std::string sc = path(scenario);
  o.environment_scenario = sc.c_str();
  ftsim_controller* c = nullptr;
  ftsim_controller_open(path(autopilot).c_str(), path(ship).c_str(), &o, &c, msg, sizeof msg);
  ftsim_orders orders;
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == r.m.size()) {
      state.PauseTiming();
      ftsim_controller_reset(c);
      k = 0;
      state.ResumeTiming();
    }
    ftsim_controller_step(c, r.m[k].t, &r.m[k], &orders);
    benchmark::DoNotOptimize(orders.rudder[0]);
    ++k;
  }
  ftsim_controller_close(&c);
}

void ship_step(benchmark::State& state, const char* scenario) {
  char msg[256];
  ftsim_ship* s = nullptr;
  ftsim_ship_open_scenario(path(scenario).c_str(), &s, msg, sizeof msg);
  ftsim_ship_info info;
  ftsim_ship_get_info(s, &info);
  ftsim_measurement start, m;
  ftsim_ship_get_state(s, &start);
  ftsim_orders o{};
  o.n_rudders = start.n_rudders;
  o.n_propellers = start.n_propellers;
  for (int i = 0; i < start.n_rudders; ++i) {
    o.rudder[i] = 0.05;  // a slow turn
    o.rudder_status[i] = 2;
  }
  for (int i = 0; i < start.n_propellers; ++i) o.rps[i] = start.rps[i];
  long n = 0;
  for (auto _ : state) {
    if (++n % 2000 == 0) {
      state.PauseTiming();
      ftsim_ship_set_state(s, &start);
      state.ResumeTiming();
    }
    ftsim_ship_step(s, &o, info.tick, &m);
    benchmark::DoNotOptimize(m.eta[0]);
  }
  ftsim_ship_close(&s);
}

}  // namespace

BENCHMARK_CAPTURE(controller_step, adaptive_pid,
                  "config/scenarios/l7_track_folding_adaptive_pid.xml",
                  "config/autopilots/l7_track_folding_adaptive_pid.xml",
                  "config/ships/kvlcc2_mmg_l7", 4000);
BENCHMARK_CAPTURE(controller_step, fuzzy, "config/scenarios/l7_track_folding_fuzzy.xml",
                  "config/autopilots/l7_track_folding_fuzzy.xml", "config/ships/kvlcc2_mmg_l7",
                  4000);
BENCHMARK_CAPTURE(controller_step, volg_baan, "config/scenarios/l7_volg_baan_folding.xml",
                  "config/autopilots/l7_volg_baan_folding.xml", "config/ships/kvlcc2_mmg_l7", 4000);
BENCHMARK_CAPTURE(controller_step, volg_baan_panama_pmtc1,
                  "config/scenarios/panama_canal_pmtc1.xml",
                  "config/autopilots/qflex_pmtc1_panama.xml", "config/ships/qflex_lng", 600);
BENCHMARK_CAPTURE(ship_step, l7_deep, "config/scenarios/l7_track_folding_adaptive_pid.xml");
BENCHMARK_CAPTURE(ship_step, qflex_panama_canal, "config/scenarios/panama_canal_pmtc1.xml");
