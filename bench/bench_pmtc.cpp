// The PMTC (VOLG_BAAN, Table 7.8 setting 1: 5 Hz, dt 90 s, d_delta 2 deg) and the FuzzyTC
// (40 Hz) on the Panama Canal transit (Q-Flex LNG carrier, 8 kn approach, banks and squat), and
// the prediction error of the PMTC's prediction step against the full model at 0.1 s.
//   build/bench_pmtc [--benchmark_filter=Transit]
// Counters: sailed_s (simulated time), cpu_s and wall_s of the run, x_real_time_cpu and
// x_real_time_wall (sailed / cpu, sailed / wall); for the error benchmark eta_mid_err_m and
// eta_end_err_m (max |eta| difference over candidates and start states) and us_per_prediction.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <string>

#include "ftsim/autopilot/pmtc/volg_baan.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/scenario/run_plan.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "ftsim/sim/steady_state.hpp"

namespace {

std::string src(const std::string& rel) { return std::string(FTSIM_SOURCE_DIR) + "/" + rel; }

double cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void transit(benchmark::State& state, const std::string& scenario) {
  ftsim::Scenario sc = ftsim::load_scenario(src(scenario));
  sc.pilot_jobs = static_cast<int>(state.range(0));
  double sailed = 0, cpu = 0, wall = 0;
  std::string end;
  for (auto _ : state) {
    const double c0 = cpu_now();
    const auto w0 = std::chrono::steady_clock::now();
    const auto out = ftsim::run_scenario(sc);
    cpu += cpu_now() - c0;
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    sailed += out.result.sailed_time;
    end = out.result.end_reason;
  }
  if (end != "end of track") state.SkipWithError(("transit ended by " + end).c_str());
  state.counters["sailed_s"] = sailed / static_cast<double>(state.iterations());
  state.counters["cpu_s"] = cpu / static_cast<double>(state.iterations());
  state.counters["wall_s"] = wall / static_cast<double>(state.iterations());
  state.counters["x_real_time_cpu"] = sailed / cpu;
  state.counters["x_real_time_wall"] = sailed / wall;
}

void BM_PmtcCanalTransit(benchmark::State& state) {
  transit(state, "config/scenarios/panama_canal_pmtc1.xml");
}
void BM_FuzzyTcCanalTransit(benchmark::State& state) {
  transit(state, "config/scenarios/panama_canal_fuzzytc.xml");
}
BENCHMARK(BM_PmtcCanalTransit)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK(BM_FuzzyTcCanalTransit)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

/// Prediction step (s, argument) of the default horizontal model against the full 6-DOF model
/// at 0.1 s, in the canal, 90 s horizon, 3 start states x 5 rudder orders x 2 telegraph rates.
void BM_PmtcPredictionError(benchmark::State& state) {
  using namespace ftsim;
  const Scenario sc = load_scenario(src("config/scenarios/panama_canal_pmtc1.xml"));
  const auto ship = load_ship(sc.ship);
  const auto env = make_environment(sc.environment, ship->particulars);
  const auto app = steady_approach(*ship, *env, sc.speed, sc.rps, sc.heading, sc.x0, sc.y0);
  const std::string dir = std::filesystem::path(sc.autopilot_file).parent_path().string();
  auto make = [&](bool full, double step) {
    io::XmlSection ap = io::load_xml(sc.autopilot_file);  // the file, edited as text below
    auto add = [&](const std::string& n, const std::string& v, const std::string& type) {
      io::XmlCoeff c;
      c.name = n;
      c.value = v;
      c.type = type;
      ap.coeffs.push_back(c);
    };
    add("PMTC_PredictionModel", full ? "full" : "horizontal", "string");
    add("PMTC_PredictionStep", std::to_string(step), "real");
    PilotContext ctx;
    ctx.model = ship.get();
    ctx.environment = env.get();
    ctx.approach_rps = app.rps;
    auto cfg = autopilot::read_autopilot_config(ap, dir);
    auto track = autopilot::load_config_track(cfg);
    return std::make_unique<autopilot::VolgBaanPilot>(std::move(cfg), ctx, std::move(track));
  };
  const double step = static_cast<double>(state.range(0));
  auto fast = make(false, step);
  auto fine = make(true, 0.1);
  std::vector<Measurement> ms;
  for (double off : {-30.0, 0.0, 20.0}) {
    RigidState st = app.init.state;
    st.eta[0] += -std::sin(st.eta[5]) * off;
    st.eta[1] += std::cos(st.eta[5]) * off;
    Measurement m;
    m.eta = st.eta;
    m.nu = st.nu;
    m.act = app.init.actuators;
    m.model = ship.get();
    ShipDynamics dyn(*ship, *env);
    DynamicsBreakdown bd;
    StateVector xd;
    dyn.derivative(0.0, pack(st), m.act, xd, &bd);
    m.nu_r = bd.nu_r;
    m.env = bd.env;
    ms.push_back(m);
  }
  Commands cmd;
  cmd.rudder = ms[0].act.rudder;
  cmd.rps = ms[0].act.rps;
  fast->start(ms[0], cmd);
  fine->start(ms[0], cmd);
  double err_mid = 0, err_end = 0;
  for (const auto& m : ms)
    for (double d : {-35.0, -10.0, 0.0, 14.0, 35.0})
      for (int n : {0, 3}) {
        const double rps = fast->telegraph()[static_cast<std::size_t>(n)];
        const auto a = fast->predict(m, units::deg(d), rps);
        const auto b = fine->predict(m, units::deg(d), rps);
        err_mid = std::max(err_mid, std::abs(a.eta_mid - b.eta_mid));
        err_end =
            std::max({err_end, std::abs(a.eta_fore - b.eta_fore), std::abs(a.eta_aft - b.eta_aft)});
      }
  for (auto _ : state)  // the time of one 90 s prediction at this step
    benchmark::DoNotOptimize(fast->predict(ms[0], units::deg(10.0), fast->telegraph()[1]));
  state.counters["eta_mid_err_m"] = err_mid;
  state.counters["eta_end_err_m"] = err_end;
}
BENCHMARK(BM_PmtcPredictionError)->Arg(5)->Arg(10)->Arg(15)->Arg(20)->Unit(benchmark::kMicrosecond);

}  // namespace
