// Whole runs and single right-hand sides (issue 9). Counters: x_real_time = sailed time / wall
// time of the run (one thread); rhs_per_s. Compare as ratios from one session (tools/bench.sh
// prints these after the CLI table); absolute figures depend on the machine and its load.
#include <benchmark/benchmark.h>

#include <map>
#include <optional>

#include "ftsim/core/units.hpp"
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/scenario/run_plan.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "ftsim/sim/dynamics.hpp"
#include "ftsim/study/batch.hpp"

using namespace ftsim;

namespace {

std::string src(const std::string& rel) { return std::string(FTSIM_SOURCE_DIR) + "/" + rel; }

std::shared_ptr<const ShipModel> ship(const std::string& name) {
  static std::map<std::string, std::shared_ptr<const ShipModel>> cache;
  auto& s = cache[name];
  if (!s) s = load_ship(src("config/ships/" + name));
  return s;
}

// A scenario run as `ftsim run` does it (rows streamed, KPIs from their channels), no files; with
// the scenario file's bank sampling (Panama: extrapolated) or the one given.
void scenario_run(benchmark::State& st, const std::string& file,
                  std::optional<BankSampling> banks) {
  Scenario s = load_scenario(src("config/scenarios/" + file));
  if (banks) s.bank_sampling = *banks;
  const auto m = load_ship(s.ship);
  double sailed = 0;
  RunOutput out;
  for (auto _ : st) {
    out = run_scenario(s, m, RunRecording{nullptr, false});
    sailed += out.result.sailed_time;
  }
  st.counters["x_real_time"] = benchmark::Counter(sailed, benchmark::Counter::kIsRate);
  for (const char* k : {"MTE_m", "mTEI_m", "first_overshoot_deg"})
    if (out.kpis.contains(k) && out.kpis[k].is_number()) st.counters[k] = out.kpis[k].get<double>();
}

// The same cases on 1 and 2 threads (the results are identical; see tests/unit/test_batch.cpp).
void batch(benchmark::State& st) {
  const int jobs = static_cast<int>(st.range(0));
  std::vector<double> speeds;
  for (double kn : {10.0, 12.0, 14.0, 15.5}) speeds.push_back(units::kn(kn));
  const auto cases = make_batch({src("config/scenarios/default.xml")}, speeds, {});
  double sailed = 0;
  for (auto _ : st) {
    const auto r = run_batch(cases, jobs, "");
    for (const auto& c : r) sailed += c.sailed_time;
  }
  st.counters["x_real_time"] = benchmark::Counter(sailed, benchmark::Counter::kIsRate);
}

// One right-hand side of a model, in deep water or in the Panama canal section with its banks
// (with the breakdown the run asks for once per tick, or without as in the integrator's stages).
void rhs_impl(benchmark::State& st, const std::string& name, bool canal, bool breakdown) {
  const auto m = ship(name);
  EnvironmentSpec spec;
  if (canal) spec = load_scenario(src("config/scenarios/panama_canal.xml")).environment;
  const auto env = make_environment(spec, m->particulars);
  ShipDynamics dyn(*m, *env);
  RigidState s;
  s.eta << 19000, 4500, 0, 0, 0, units::deg(232);  // in the canal near WP2 (Panama scenario)
  s.nu << units::kn(8), -0.1, 0, 0, 0, 0.001;
  Actuators act;
  act.rudder.assign(m->rudders.size(), units::deg(10));
  act.rps.assign(m->propellers.size(), 1.0);
  StateVector x = pack(s), xd;
  DynamicsBreakdown bd;
  for (auto _ : st) {
    dyn.derivative(0.0, x, act, xd, breakdown ? &bd : nullptr);
    benchmark::DoNotOptimize(xd);
  }
  st.counters["rhs_per_s"] =
      benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
void rhs(benchmark::State& st, const std::string& name, bool canal) {
  rhs_impl(st, name, canal, false);
}
void rhs_breakdown(benchmark::State& st, const std::string& name, bool canal) {
  rhs_impl(st, name, canal, true);
}

}  // namespace

// Panama: as shipped (bank geometry extrapolated over the stages), the exact per-stage reference
// and the geometry held per tick (docs/environment.md).
BENCHMARK_CAPTURE(scenario_run, panama_transit, std::string("panama_canal.xml"), std::nullopt)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(scenario_run, panama_transit_banks_per_stage, std::string("panama_canal.xml"),
                  BankSampling::stage)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(scenario_run, panama_transit_banks_per_tick, std::string("panama_canal.xml"),
                  BankSampling::tick)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(scenario_run, default_zigzag, std::string("default.xml"), std::nullopt)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(batch)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
// Every shipped model (config/ships): tabular and MMG, full scale and the L7 models.
BENCHMARK_CAPTURE(rhs, kvlcc2_tabular_deep, std::string("kvlcc2"), false);
BENCHMARK_CAPTURE(rhs, kvlcc2_l7_tabular_deep, std::string("kvlcc2_l7"), false);
BENCHMARK_CAPTURE(rhs, kvlcc2_mmg_deep, std::string("kvlcc2_mmg"), false);
BENCHMARK_CAPTURE(rhs, kvlcc2_mmg_l7_deep, std::string("kvlcc2_mmg_l7"), false);
BENCHMARK_CAPTURE(rhs, kvlcc2_mmg_hT1_2, std::string("kvlcc2_mmg_depths/hT1.2"), false);
BENCHMARK_CAPTURE(rhs, qflex_lng_deep, std::string("qflex_lng"), false);
BENCHMARK_CAPTURE(rhs, qflex_lng_base_deep, std::string("qflex_lng_base"), false);
BENCHMARK_CAPTURE(rhs, qflex_lng_mmg_deep, std::string("qflex_lng_mmg/deep"), false);
// The canal: the stages of a tick (no breakdown) and the end-of-tick evaluation with its
// breakdown (bank lines for the contact events, the sample copied for the output).
BENCHMARK_CAPTURE(rhs, qflex_lng_panama_canal, std::string("qflex_lng"), true);
BENCHMARK_CAPTURE(rhs_breakdown, qflex_lng_panama_canal, std::string("qflex_lng"), true);
