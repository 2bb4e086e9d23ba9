// Speed of the tabular 6-DOF model (config/ships/kvlcc2) and of whole runs.
// Reports right-hand-side evaluations per second and simulated ticks per second; compare
// figures as ratios from one run (e.g. tabular vs MMG, RK4 vs CVODE), never as absolutes.
#include <benchmark/benchmark.h>

#include "ftsim/core/units.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "ftsim/sim/dynamics.hpp"
#include "ftsim/sim/simulation.hpp"
#include "ftsim/sim/steady_state.hpp"

using namespace ftsim;

namespace {

const ShipModel& ship(const std::string& name) {
  static std::map<std::string, std::shared_ptr<const ShipModel>> cache;
  auto& s = cache[name];
  if (!s) s = load_ship(std::string(FTSIM_SOURCE_DIR) + "/config/ships/" + name);
  return *s;
}

void rhs(benchmark::State& st, const std::string& name) {
  const ShipModel& m = ship(name);
  UniformEnvironment env;
  ShipDynamics dyn(m, env);
  RigidState s;
  s.nu << units::kn(15.5), -0.3, 0, 0, 0, 0.002;
  Actuators act;
  act.rudder.assign(m.rudders.size(), units::deg(10));
  act.rps.assign(m.propellers.size(), 1.7);
  StateVector x = pack(s), xd;
  for (auto _ : st) {
    dyn.derivative(0.0, x, act, xd);
    benchmark::DoNotOptimize(xd);
  }
  st.counters["rhs_per_s"] =
      benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}

class ZigzagPilot : public Pilot {
 public:
  void start(const Measurement& m, Commands&) override { psi0_ = m.eta[kYaw]; }
  void update(const Measurement& m, double, Commands& c) override {
    const double d = m.eta[kYaw] - psi0_, b = units::deg(20);
    if ((s_ > 0 && d >= b) || (s_ < 0 && d <= -b)) {
      s_ = -s_;
      ++n_;
    }
    for (auto& r : c.rudder) r = s_ * units::deg(20);
  }
  bool finished() const override { return n_ >= 5; }

 private:
  double psi0_ = 0, s_ = 1;
  int n_ = 0;
};

void zigzag(benchmark::State& st, const std::string& name, const std::string& integrator) {
  const ShipModel& m = ship(name);
  UniformEnvironment env;
  const SteadyApproach ap = steady_approach(m, env, units::kn(15.5));
  SimConfig cfg;
  cfg.dt = default_dt(m.particulars);
  cfg.output_every = 10;
  cfg.t_max = 3000;
  cfg.integrator = integrator;
  cfg.integrator_options.rtol = 1e-6;
  cfg.integrator_options.atol = 1e-8;
  Simulation sim(m, env, cfg);
  long ticks = 0;
  for (auto _ : st) {
    ZigzagPilot p;
    const RunResult r = sim.run(ap.init, p);
    ticks += r.ticks;
    benchmark::DoNotOptimize(r.final_state);
  }
  st.counters["ticks_per_s"] =
      benchmark::Counter(static_cast<double>(ticks), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK_CAPTURE(rhs, tabular_kvlcc2, std::string("kvlcc2"));
BENCHMARK_CAPTURE(rhs, mmg_kvlcc2, std::string("kvlcc2_mmg"));
BENCHMARK_CAPTURE(zigzag, tabular_kvlcc2_rk4, std::string("kvlcc2"), std::string("rk4"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(zigzag, mmg_kvlcc2_rk4, std::string("kvlcc2_mmg"), std::string("rk4"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(zigzag, tabular_kvlcc2_cvode, std::string("kvlcc2"), std::string("cvode"))
    ->Unit(benchmark::kMillisecond);
