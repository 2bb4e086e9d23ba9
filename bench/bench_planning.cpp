// Path planning on a 1000 x 1000 map (thesis 4.2.3): one fast marching pass, and whole FMS, TFMS
// and ATFMS plans (two marches, gradient descent, Douglas-Peucker, clearance) corner to corner
// between 60 disc obstacles. Issue 11 asks for FMS/TFMS/ATFMS "well under a second".
//   build/bench_planning [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "ftsim/planning/planner.hpp"

namespace {

using namespace ftsim::planning;

const GridMap& map1000() {
  static const GridMap m = [] {
    GridMap g;
    g.rows = g.cols = 1000;
    g.cell = 1.0;
    g.free.assign(g.size(), 1);
    // 60 discs on a deterministic scatter (golden-angle spiral), radius 15..40 m.
    for (int k = 0; k < 60; ++k) {
      const double r = 460.0 * std::sqrt((k + 0.5) / 60.0);
      const double a = k * std::numbers::pi * (3.0 - std::sqrt(5.0));
      const double cx = 500 + r * std::cos(a), cy = 500 + r * std::sin(a), rad = 15 + (k % 6) * 5;
      for (long i = static_cast<long>(cx - rad); i <= static_cast<long>(cx + rad); ++i)
        for (long j = static_cast<long>(cy - rad); j <= static_cast<long>(cy + rad); ++j)
          if (i >= 0 && j >= 0 && i < 1000 && j < 1000 &&
              std::hypot(static_cast<double>(i) + 0.5 - cx, static_cast<double>(j) + 0.5 - cy) <=
                  rad)
            g.free[static_cast<std::size_t>(i) * 1000 + static_cast<std::size_t>(j)] = 0;
    }
    g.free[g.index(10, 10)] = g.free[g.index(990, 990)] = 1;
    return g;
  }();
  return m;
}

void BM_FastMarching1000(benchmark::State& state) {
  const GridMap& m = map1000();
  std::vector<double> speed(m.size());
  for (std::size_t k = 0; k < m.size(); ++k) speed[k] = m.free[k] ? 1.0 : 0.0;
  const FmmOptions o{static_cast<int>(state.range(0)), static_cast<int>(state.range(1))};
  for (auto _ : state) {
    auto t = fast_marching(m.rows, m.cols, m.cell, speed,
                           point_sources(m.rows, m.cols, m.cell, speed, 10, 10), o);
    benchmark::DoNotOptimize(t.data());
  }
  state.counters["cells/s"] = benchmark::Counter(static_cast<double>(state.iterations() * m.size()),
                                                 benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FastMarching1000)
    ->Args({1, 4})
    ->Args({2, 4})
    ->Args({2, 8})
    ->Unit(benchmark::kMillisecond);

void BM_Plan1000(benchmark::State& state) {
  const GridMap& m = map1000();
  PlanOptions o;
  o.method = static_cast<Method>(state.range(0));
  o.saturation = 0.6;
  o.guidance = {std::numbers::pi / 4, std::numbers::pi / 6, 50.0};
  std::size_t n = 0;
  for (auto _ : state) {
    const PlanResult r = plan(m, {10.5, 10.5}, {990.5, 990.5}, o);
    n = r.waypoints.size();
    benchmark::DoNotOptimize(r.length);
  }
  state.SetLabel(method_name(o.method) + ", " + std::to_string(n) + " waypoints");
}
BENCHMARK(BM_Plan1000)
    ->Arg(static_cast<int>(Method::fmm))
    ->Arg(static_cast<int>(Method::fms))
    ->Arg(static_cast<int>(Method::tfms))
    ->Arg(static_cast<int>(Method::atfms))
    ->Unit(benchmark::kMillisecond);

}  // namespace

namespace {
using namespace ftsim::planning;

// The parts of a plan: the obstacle distance (first march of FMS/TFMS/ATFMS) and the clearance
// of a path (Euclidean distance transform, OpenCV).
void BM_ObstacleDistance1000(benchmark::State& state) {
  const GridMap& m = map1000();
  for (auto _ : state) {
    auto d = obstacle_distance(m, {});
    benchmark::DoNotOptimize(d.data());
  }
}
BENCHMARK(BM_ObstacleDistance1000)->Unit(benchmark::kMillisecond);

void BM_Clearance1000(benchmark::State& state) {
  const GridMap& m = map1000();
  const std::vector<Point> line{{10.5, 10.5}, {990.5, 10.5}};
  for (auto _ : state) benchmark::DoNotOptimize(min_clearance(m, line));
}
BENCHMARK(BM_Clearance1000)->Unit(benchmark::kMillisecond);
}  // namespace
