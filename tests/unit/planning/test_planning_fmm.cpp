// The fast marching solver (thesis 4.2.3.1, eqs. 4.1-4.9): closed forms on an empty map and an
// independent oracle (scikit-fmm, Debian python3-scikit-fmm, via tests/support/skfmm_oracle.py).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ftsim/planning/fast_marching.hpp"

using namespace ftsim::planning;

namespace {

/// Max relative error of T against the Euclidean distance from (u0, v0) (cells), over the cells
/// at least `r_min` cells from the source.
double euclid_error(std::size_t n, double h, double u0, double v0, const FmmOptions& o,
                    double r_min = 8) {
  const std::vector<double> speed(n * n, 1.0);
  const auto t = fast_marching(n, n, h, speed, point_sources(n, n, h, speed, u0, v0), o);
  double worst = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const double r = std::hypot(static_cast<double>(i) - u0, static_cast<double>(j) - v0);
      if (r < r_min) continue;
      worst = std::max(worst, std::abs(t[i * n + j] - r * h) / (r * h));
    }
  return worst;
}

}  // namespace

// Done-when: on an empty map the second-order arrival times match the Euclidean distance
// within 2 % beyond 8 cells of the point source (started over 3 cells, point_sources); the
// first-order ones are visibly worse (the 4-neighbour first-order scheme
// overestimates along the diagonals).
TEST(PlanningFmm, EmptyMapMatchesEuclideanDistance) {
  const double e2 = euclid_error(201, 0.5, 100.0, 100.0, {2, 4});
  const double e2s = euclid_error(201, 0.5, 100.3, 99.6, {2, 4});  // sub-cell source
  const double e2_8 = euclid_error(201, 0.5, 100.0, 100.0, {2, 8});
  const double e1 = euclid_error(201, 0.5, 100.0, 100.0, {1, 4});
  const double e1_8 = euclid_error(201, 0.5, 100.0, 100.0, {1, 8});
  std::printf(
      "max rel. error vs Euclid: 2nd/4 %.4f (sub-cell %.4f), 2nd/8 %.4f, 1st/4 %.4f, "
      "1st/8 %.4f\n",
      e2, e2s, e2_8, e1, e1_8);
  EXPECT_LT(e2, 0.02);
  EXPECT_LT(e2s, 0.02);
  // The 8-neighbour multi-stencil keeps the smaller of two second-order estimates, and so the
  // underestimate left by the point source (3.1 % here; the 4-neighbour scheme is the default).
  EXPECT_LT(e2_8, 0.035);
  EXPECT_GT(e1, e2);
  EXPECT_LT(e1_8, e1);  // the diagonal stencil helps the first-order scheme
}

// Arrival time scales as 1 / speed and as the cell size; an enclosed pocket is never reached.
TEST(PlanningFmm, ScalingAndUnreachableCells) {
  const std::size_t n = 41;
  std::vector<double> v1(n * n, 1.0), v3(n * n, 3.0);
  const auto t1 = fast_marching(n, n, 1.0, v1, point_sources(n, n, 1.0, v1, 5, 5));
  const auto t3 = fast_marching(n, n, 2.0, v3, point_sources(n, n, 2.0, v3, 5, 5));
  for (std::size_t k = 0; k < n * n; ++k) EXPECT_NEAR(t3[k], t1[k] * 2.0 / 3.0, 1e-9 * t1[k]);
  // A closed square ring of obstacles around (30, 30).
  for (std::size_t i = 25; i <= 35; ++i)
    for (std::size_t j = 25; j <= 35; ++j)
      if (i == 25 || i == 35 || j == 25 || j == 35) v1[i * n + j] = 0;
  const auto t = fast_marching(n, n, 1.0, v1, point_sources(n, n, 1.0, v1, 5, 5));
  EXPECT_TRUE(std::isinf(t[30 * n + 30]));
  EXPECT_TRUE(std::isinf(t[25 * n + 30]));
  EXPECT_TRUE(std::isfinite(t[40 * n + 40]));
  // Going round the ring is longer than the straight line.
  EXPECT_GT(t[40 * n + 40], std::hypot(35.0, 35.0) * 1.001);
  EXPECT_THROW(fast_marching(n, n, 1.0, v1, {}, {3, 4}), std::invalid_argument);
  EXPECT_THROW(fast_marching(n, n, 1.0, v1, {}, {2, 6}), std::invalid_argument);
  EXPECT_THROW(fast_marching(n, n + 1, 1.0, v1, {}), std::invalid_argument);
}

namespace {

/// Run scikit-fmm on phi/speed; FAILS the calling test (never skips) if the oracle is missing.
std::vector<double> skfmm_travel_time(std::size_t rows, std::size_t cols, double dx, int order,
                                      const std::vector<double>& phi,
                                      const std::vector<double>& speed) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("ftsim_skfmm_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path in = dir / "in.txt", out = dir / "out.txt";
  {
    std::ofstream f(in);
    f.precision(17);
    f << rows << " " << cols << " " << dx << " " << order << "\n";
    for (double v : phi) f << v << "\n";
    for (double v : speed) f << v << "\n";
  }
  const std::string cmd = "/usr/bin/python3 tests/support/skfmm_oracle.py " + in.string() + " " +
                          out.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  std::vector<double> t;
  if (rc != 0) {
    ADD_FAILURE() << "oracle failed (is python3-scikit-fmm installed? tools/setup.sh): " << cmd;
    fs::remove_all(dir);
    return t;
  }
  std::ifstream f(out);
  std::string s;
  while (f >> s) t.push_back(s == "nan" ? std::nan("") : std::stod(s));
  fs::remove_all(dir);
  return t;
}

}  // namespace

// Done-when: the solver matches scikit-fmm (an independent implementation) within 1 % on a map
// with a non-uniform speed and an obstacle, from the same circular source front.
TEST(PlanningFmm, MatchesScikitFmmWithSpeedMapAndObstacle) {
  // Source: the straight front phi = 0 half-way between rows 20 and 21 (both solvers then start
  // from the same exact band values |phi| / V = h / 2V); a smooth non-uniform speed; a wall with
  // a gap and a block to go round, so the front bends and diffracts.
  const std::size_t rows = 141, cols = 161;
  const double h = 0.5;
  std::vector<double> phi(rows * cols), speed(rows * cols);
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < cols; ++j) {
      const double u = static_cast<double>(i), v = static_cast<double>(j);
      const std::size_t k = i * cols + j;
      phi[k] = (u - 20.5) * h;
      speed[k] = 1.0 + 0.5 * std::sin(u / 9.0) * std::cos(v / 13.0);
      if (i >= 50 && i <= 58 && (j <= 60 || j >= 75)) speed[k] = 0;  // wall with a gap
      if (i >= 85 && i <= 100 && j >= 40 && j <= 70) speed[k] = 0;   // block
    }
  // scikit-fmm marches each side of the zero contour on its own from the band values
  // |phi| / V; on the side compared here that is row 21 at h / 2V, with nothing behind it (so
  // row 22 starts first order). The same for this solver: row 21 frozen, rows <= 20 closed.
  std::vector<double> speed_ahead = speed;
  std::vector<FmmSource> src;
  for (std::size_t j = 0; j < cols; ++j) {
    for (std::size_t i = 0; i <= 20; ++i) speed_ahead[i * cols + j] = 0;
    src.push_back({21 * cols + j, phi[21 * cols + j] / speed[21 * cols + j]});
  }
  for (int order : {1, 2}) {
    SCOPED_TRACE("order " + std::to_string(order));
    const auto ref = skfmm_travel_time(rows, cols, h, order, phi, speed);
    ASSERT_EQ(ref.size(), rows * cols);
    const auto t = fast_marching(rows, cols, h, speed_ahead, src, {order, 4});
    double worst = 0;
    int n = 0;
    std::size_t wk = 0;
    for (std::size_t k = 0; k < rows * cols; ++k) {
      if (!(phi[k] > 4 * h) || speed[k] <= 0) continue;
      ASSERT_TRUE(std::isfinite(ref[k])) << k;
      ASSERT_TRUE(std::isfinite(t[k])) << k;
      if (std::abs(t[k] - ref[k]) / ref[k] > worst) wk = k;
      worst = std::max(worst, std::abs(t[k] - ref[k]) / ref[k]);
      ++n;
    }
    std::printf("largest at cell (%zu, %zu): %g vs %g\n", wk / cols, wk % cols, t[wk], ref[wk]);
    std::printf("order %d: max rel. difference to scikit-fmm %.5f over %d cells\n", order, worst,
                n);
    EXPECT_LT(worst, 0.01);
    EXPECT_GT(n, 15000);
  }
}
