#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "ftsim/math/table.hpp"

using namespace ftsim;
using namespace ftsim::math;

TEST(Table1D, InterpolatesLinearly) {
  Table1D t({{0.0, 1.0, 3.0}, EdgePolicy::Clamp, 0, "x"}, {0.0, 2.0, 6.0});
  EXPECT_DOUBLE_EQ(t(0.5), 1.0);
  EXPECT_DOUBLE_EQ(t(2.0), 4.0);
  EXPECT_DOUBLE_EQ(t(-1.0), 0.0);  // clamp
  EXPECT_DOUBLE_EQ(t(5.0), 6.0);
}

TEST(Table1D, ExtrapolatesAndErrors) {
  Table1D e({{0.0, 1.0}, EdgePolicy::Extrapolate, 0, "x"}, {0.0, 1.0});
  EXPECT_DOUBLE_EQ(e(2.0), 2.0);
  EXPECT_DOUBLE_EQ(e(-1.0), -1.0);
  Table1D r({{0.0, 1.0}, EdgePolicy::Error, 0, "x"}, {0.0, 1.0});
  EXPECT_THROW(r(1.5), SimulationError);
}

TEST(Table1D, PeriodicWrapsOverFourQuadrants) {
  const double pi = std::numbers::pi;
  // sin sampled at -pi..pi/2 step pi/2: the wrap segment joins pi/2 -> pi (= -pi).
  Table1D t({{-pi, -pi / 2, 0, pi / 2}, EdgePolicy::Periodic, 2 * pi, "beta"}, {0, -1, 0, 1});
  EXPECT_NEAR(t(3 * pi / 4), 0.5, 1e-12);
  EXPECT_NEAR(t(3 * pi / 4 - 2 * pi), 0.5, 1e-12);
  EXPECT_NEAR(t(pi / 4 + 4 * pi), 0.5, 1e-12);
}

TEST(Table1D, RejectsMalformedWithNamedError) {
  auto msg = [](auto&& f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  SourceLocation w{"hull.xml", 12, "table 'X_beta'"};
  EXPECT_NE(msg([&] {
              Table1D({{0, 2, 1}, EdgePolicy::Clamp, 0, "beta"}, {1, 2, 3}, w);
            }).find("not strictly increasing"),
            std::string::npos);
  EXPECT_NE(msg([&] {
              Table1D({{0, 1, 2}, EdgePolicy::Clamp, 0, "beta"}, {1, 2}, w);
            }).find("2 values for 3 breakpoints"),
            std::string::npos);
  EXPECT_NE(msg([&] {
              Table1D({{0, 1}, EdgePolicy::Clamp, 0, "beta"}, {1, NAN}, w);
            }).find("not finite"),
            std::string::npos);
  EXPECT_NE(msg([&] {
              Table1D({{0, 7}, EdgePolicy::Periodic, 6.28, "beta"}, {1, 2}, w);
            }).find("more than one period"),
            std::string::npos);
  EXPECT_NE(msg([&] { Table1D({{0, 1}, EdgePolicy::Clamp, 0, "beta"}, {1, 2}, w); }), "x");
  EXPECT_NE(msg([&] {
              Table1D({{0, 1}, EdgePolicy::Clamp, 0, "beta"}, {1, 2, 3}, w);
            }).find("hull.xml:12"),
            std::string::npos);
}

TEST(Table2D, BilinearAndRagged) {
  Table2D t({{0, 1}, EdgePolicy::Clamp, 0, "x"}, {{0, 1}, EdgePolicy::Clamp, 0, "y"},
            {{0, 1}, {2, 3}});
  EXPECT_DOUBLE_EQ(t(0.5, 0.5), 1.5);
  EXPECT_DOUBLE_EQ(t(1.0, 0.0), 2.0);
  EXPECT_THROW(Table2D({{0, 1}, EdgePolicy::Clamp, 0, "x"}, {{0, 1}, EdgePolicy::Clamp, 0, "y"},
                       {{0, 1}, {2}}),
               InputError);
}

TEST(AxisIndex, LocatesExactlyAsTheBinarySearchOnAnyAxis) {
  // Uniform, non-uniform (the bucket table), clustered and periodic axes: the precomputed index
  // gives the binary search's bracket bit for bit, at and between the breakpoints and beyond.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    Axis a;
    const int n = 3 + trial % 40;
    double x = -1.0 - 10.0 * u(rng);
    for (int k = 0; k < n; ++k) {
      // every fourth axis uniform, others with gaps over four decades (dense near a point)
      x += trial % 4 == 0 ? 0.25 : std::pow(10.0, -3.0 + 4.0 * u(rng));
      a.breakpoints.push_back(x);
    }
    if (trial % 3 == 0) {
      a.edge = EdgePolicy::Periodic;
      a.period = (a.breakpoints.back() - a.breakpoints.front()) * (1.0 + u(rng));
    } else {
      a.edge = trial % 3 == 1 ? EdgePolicy::Clamp : EdgePolicy::Extrapolate;
    }
    const AxisIndex ix = AxisIndex::of(a);
    EXPECT_EQ(ix.uniform, trial % 4 == 0) << trial;
    const double lo = a.breakpoints.front(), hi = a.breakpoints.back(), span = hi - lo;
    std::vector<double> xs(a.breakpoints);
    for (double b : a.breakpoints)
      xs.push_back(std::nextafter(b, -1e300)), xs.push_back(std::nextafter(b, 1e300));
    for (int k = 0; k < 500; ++k) xs.push_back(lo - 0.2 * span + 1.4 * span * u(rng));
    for (double v : xs) {
      const Bracket fast = locate(a, ix, v), ref = locate(a, v);
      ASSERT_EQ(fast.i, ref.i) << trial << " " << v;
      ASSERT_EQ(fast.frac, ref.frac) << trial << " " << v;
    }
  }
}
