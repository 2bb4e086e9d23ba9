// Cost of one mesh lookup (point location + interpolation of the bed) on the Western Scheldt
// D-Flow FM net: a run's pattern (successive nearby points, cache hits) and random points.
#include <benchmark/benchmark.h>

#include <random>

#include "ftsim/environment/mesh_data.hpp"
#include "ftsim/environment/mesh_fields.hpp"

namespace {
std::shared_ptr<const ftsim::MeshData> mesh() {
  static auto d =
      ftsim::load_mesh(std::string(FTSIM_SOURCE_DIR) +
                           "/../shared/data/waterways/western_scheldt/westerscheldt_net.nc",
                       {});
  return d;
}

void BM_MeshLookupAlongATrack(benchmark::State& st) {
  const ftsim::MeshBathymetry b(mesh());
  const auto& m = *mesh()->mesh;
  const double x0 = m.x()[100], y0 = m.y()[100];
  double s = 0;
  for (auto _ : st) {
    s += 0.5;  // 0.5 m per query: a ship's successive RHS evaluations
    if (s > 2000) s = 0;
    benchmark::DoNotOptimize(b.bed(x0 + 0.3 * s, y0 + s));
  }
}
BENCHMARK(BM_MeshLookupAlongATrack);

void BM_MeshLookupRandom(benchmark::State& st) {
  const ftsim::MeshBathymetry b(mesh());
  const auto& m = *mesh()->mesh;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> ux(m.min_x(), m.max_x()), uy(m.min_y(), m.max_y());
  std::vector<std::pair<double, double>> pts(4096);
  for (auto& p : pts) p = {ux(rng), uy(rng)};
  std::size_t i = 0;
  for (auto _ : st) {
    const auto& p = pts[i++ & 4095];
    benchmark::DoNotOptimize(b.bed(p.first, p.second));
  }
}
BENCHMARK(BM_MeshLookupRandom);
}  // namespace
