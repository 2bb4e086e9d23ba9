// MMG KVLCC2: right-hand-side evaluations per second and ticks per second of a 35 deg turn.
//   build/bench_mmg [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "ftsim/core/units.hpp"
#include "ftsim/environment/environment.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "ftsim/sim/dynamics.hpp"
#include "ftsim/sim/pilot.hpp"
#include "ftsim/sim/simulation.hpp"
#include "ftsim/sim/steady_state.hpp"

namespace {

const ftsim::ShipModel& kvlcc2() {
  static const auto ship =
      ftsim::load_ship(std::string(FTSIM_SOURCE_DIR) + "/config/ships/kvlcc2_mmg");
  return *ship;
}

void BM_MmgRhs(benchmark::State& state) {
  const auto& ship = kvlcc2();
  ftsim::UniformEnvironment env;
  ftsim::ShipDynamics dyn(ship, env);
  ftsim::RigidState s;
  s.nu << 6.0, -0.5, 0.0, 0.0, 0.0, 0.003;  // a state in a starboard turn
  ftsim::Actuators act;
  act.rudder = {ftsim::units::deg(35.0)};
  act.rps = {1.75};
  const ftsim::StateVector x = ftsim::pack(s);
  ftsim::StateVector xd;
  for (auto _ : state) {
    dyn.derivative(0.0, x, act, xd);
    benchmark::DoNotOptimize(xd);
  }
  state.counters["rhs/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MmgRhs);

void BM_MmgTurn35(benchmark::State& state, const std::string& integrator) {
  const auto& ship = kvlcc2();
  ftsim::UniformEnvironment env;
  const auto a = ftsim::steady_approach(ship, env, ftsim::units::kn(15.5));
  ftsim::SimConfig cfg;
  cfg.dt = ftsim::default_dt(ship.particulars);
  cfg.output_every = 10;
  cfg.t_max = 720.0;  // a full circle and a bit
  cfg.integrator = integrator;
  ftsim::Commands c;
  c.rudder = {ftsim::units::deg(35.0)};
  c.rps = {a.rps};
  const ftsim::Simulation sim(ship, env, cfg);
  long ticks = 0, rhs = 0;
  for (auto _ : state) {
    ftsim::FixedPilot pilot(c);
    const auto r = sim.run(a.init, pilot);
    ticks += r.ticks;
    rhs += r.rhs_evaluations;
    benchmark::DoNotOptimize(r.final_state);
  }
  state.counters["ticks/s"] =
      benchmark::Counter(static_cast<double>(ticks), benchmark::Counter::kIsRate);
  state.counters["rhs/tick"] = static_cast<double>(rhs) / static_cast<double>(ticks);
  state.counters["realtime_x"] = benchmark::Counter(
      static_cast<double>(ticks) * cfg.dt, benchmark::Counter::kIsRate);  // simulated s per s
}
BENCHMARK_CAPTURE(BM_MmgTurn35, rk4, std::string("rk4"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MmgTurn35, cvode, std::string("cvode"))->Unit(benchmark::kMillisecond);

}  // namespace
