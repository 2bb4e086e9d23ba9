// The planners of thesis 4.2.3 on synthetic maps: FMS keeps further from obstacles than FMM,
// the TFMS clearance grows with the saturation (eq. 4.10, sat 0 = FMM, sat 1 = FMS), ATFMS takes
// the side its initial heading prefers (Fig. 4.11), the path extraction and waypoint reduction,
// and the named planning errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "ftsim/planning/planner.hpp"

using namespace ftsim::planning;

namespace {

/// An open rectangular map (h = 1 m) with disc obstacles (x, y, r in m).
GridMap disc_map(std::size_t rows, std::size_t cols,
                 const std::vector<std::array<double, 3>>& discs, double h = 1.0) {
  GridMap m;
  m.rows = rows;
  m.cols = cols;
  m.cell = h;
  m.free.assign(rows * cols, 1);
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < cols; ++j)
      for (const auto& d : discs)
        if (std::hypot(m.x_of(static_cast<double>(i)) - d[0],
                       m.y_of(static_cast<double>(j)) - d[1]) <= d[2])
          m.free[m.index(i, j)] = 0;
  return m;
}

/// x (north) of the path where it crosses y = y_c (linear between points).
double x_at(const std::vector<Point>& path, double y_c) {
  for (std::size_t k = 1; k < path.size(); ++k)
    if ((path[k - 1].y - y_c) * (path[k].y - y_c) <= 0 && path[k].y != path[k - 1].y) {
      const double f = (y_c - path[k - 1].y) / (path[k].y - path[k - 1].y);
      return path[k - 1].x + f * (path[k].x - path[k - 1].x);
    }
  return std::nan("");
}

PlanOptions with(Method m, double sat = 0.8) {
  PlanOptions o;
  o.method = m;
  o.saturation = sat;
  return o;
}

}  // namespace

// On an empty map the gradient-descent path is the straight segment and its length the
// Euclidean distance; Douglas-Peucker reduces it to the two end points.
TEST(PlanningMethods, EmptyMapGivesTheStraightLine) {
  const GridMap m = disc_map(80, 120, {});
  const Point s{10.3, 12.7}, g{65.2, 101.9};
  const PlanResult r = plan(m, s, g, with(Method::fmm));
  const double L = std::hypot(g.x - s.x, g.y - s.y);
  EXPECT_NEAR(r.path_length, L, 0.005 * L);
  double worst = 0;
  for (const Point& p : r.path) {
    const double cross = std::abs((p.x - s.x) * (g.y - s.y) - (p.y - s.y) * (g.x - s.x)) / L;
    worst = std::max(worst, cross);
  }
  EXPECT_LT(worst, 0.5);  // metres: within half a cell (cell 1 m)
  ASSERT_EQ(r.waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(r.waypoints.front().x, s.x);
  EXPECT_DOUBLE_EQ(r.waypoints.back().y, g.y);
  EXPECT_TRUE(std::isinf(r.min_clearance));  // no obstacle at all
}

// Done-when: FMS keeps a larger minimum clearance than FMM on the same map (Fig. 4.8).
TEST(PlanningMethods, FmsClearsObstaclesFurtherThanFmm) {
  // 100 m x 200 m, three discs between start and goal (thesis Fig. 4.6-4.9 style).
  const GridMap m = disc_map(100, 200, {{{50, 70, 12}}, {{25, 120, 10}}, {{75, 140, 10}}});
  const Point s{50, 10}, g{50, 190};
  const PlanResult fmm = plan(m, s, g, with(Method::fmm));
  const PlanResult fms = plan(m, s, g, with(Method::fms));
  std::printf("clearance FMM %.2f m, FMS %.2f m; length FMM %.1f m, FMS %.1f m\n",
              fmm.path_min_clearance, fms.path_min_clearance, fmm.path_length, fms.path_length);
  EXPECT_LT(fmm.path_min_clearance, 1.5);  // FMM grazes an obstacle
  EXPECT_GT(fms.path_min_clearance, fmm.path_min_clearance + 5.0);
  EXPECT_GT(fms.min_clearance, fmm.min_clearance + 5.0);  // the waypoint tracks too
  EXPECT_GT(fms.path_length, fmm.path_length);            // bought with a longer route
}

// Done-when: the TFMS clearance grows monotonically with the saturation, and sat 0 is FMM and
// sat 1 is FMS exactly (eq. 4.10). A channel (walls along both sides) with one disc set off its
// axis, so that every saturation takes the wider gap and only the distance kept from the disc
// and the walls changes.
TEST(PlanningMethods, TfmsClearanceGrowsMonotonicallyWithSaturation) {
  GridMap m = disc_map(60, 200, {{{24, 100, 10}}});
  for (std::size_t j = 0; j < m.cols; ++j) m.free[m.index(0, j)] = m.free[m.index(59, j)] = 0;
  const Point s{30, 5}, g{30, 195};
  const PlanResult fmm = plan(m, s, g, with(Method::fmm));
  const PlanResult fms = plan(m, s, g, with(Method::fms));
  double last = -1;
  for (double sat : {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0}) {
    const PlanResult r = plan(m, s, g, with(Method::tfms, sat));
    std::printf("TFMS sat %.1f: clearance %.2f m, length %.1f m\n", sat, r.path_min_clearance,
                r.path_length);
    EXPECT_GT(x_at(r.path, 100), 34.0) << "sat " << sat;  // always the wider (north) gap
    // Non-decreasing; once the path runs along the middle of the gap (half its width, 12.5 m,
    // from sat 0.5 on) the clearance stays there to within 2 cm (1/50 of a cell).
    EXPECT_GE(r.path_min_clearance, last - 0.02) << "sat " << sat;
    if (sat <= 0.5) {
      EXPECT_GT(r.path_min_clearance, last + 0.3) << "sat " << sat;
    }
    last = r.path_min_clearance;
    if (sat == 0.0) {
      EXPECT_EQ(r.arrival, fmm.arrival);
    }
    if (sat == 1.0) {
      EXPECT_EQ(r.arrival, fms.arrival);
    }
  }
  EXPECT_GT(last, fmm.path_min_clearance + 10.0);
  EXPECT_NEAR(last, 12.5, 0.5);
}

// Done-when (thesis Fig. 4.11): the straight route runs east past a disc set 2 m south of it,
// so TFMS passes north (shorter). With the initial heading 180 deg (south, opposite to the
// TFMS path's first turn), ATFMS leaves the start inside the guidance cone and passes south; with
// heading 0 it passes north like TFMS.
TEST(PlanningMethods, AtfmsPassesOnTheSideTheInitialHeadingPrefers) {
  const GridMap m = disc_map(100, 200, {{{48, 90, 10}}});
  const Point s{50, 20}, g{50, 180};
  const PlanResult tfms = plan(m, s, g, with(Method::tfms, 0.8));
  EXPECT_GT(x_at(tfms.path, 90), 48 + 10);  // north of the disc
  PlanOptions o = with(Method::atfms, 0.8);
  o.guidance = {std::numbers::pi, 30 * std::numbers::pi / 180, 25.0};
  const PlanResult south = plan(m, s, g, o);
  EXPECT_LT(x_at(south.path, 90), 48 - 10);  // south of the disc
  // The path leaves the start inside the cone: at the range distance its bearing from the
  // start is within the turning angle of the heading.
  for (const Point& p : south.path) {
    const double r = std::hypot(p.x - s.x, p.y - s.y);
    if (r < 3.0 || r > 25.0) continue;
    const double bearing = std::atan2(p.y - s.y, p.x - s.x);
    EXPECT_LT(std::abs(std::remainder(bearing - std::numbers::pi, 2 * std::numbers::pi)),
              30 * std::numbers::pi / 180 + 0.05)
        << "at r = " << r;
  }
  o.guidance.heading = 0;
  const PlanResult north = plan(m, s, g, o);
  EXPECT_GT(x_at(north.path, 90), 48 + 10);
  EXPECT_GT(south.path_length, tfms.path_length);  // the detour the heading costs
}

// Douglas-Peucker: the dense path stays within the tolerance of the reduced track; the
// tolerance trades waypoints for fidelity; bend radii follow R = a / tan(delta / 2).
TEST(PlanningMethods, WaypointReductionKeepsThePathWithinTheTolerance) {
  const GridMap m = disc_map(100, 200, {{{50, 70, 12}}, {{25, 120, 10}}, {{75, 140, 10}}});
  const Point s{50, 10}, g{50, 190};
  std::size_t last_n = 0;
  for (double tol : {2.0, 1.0, 0.25}) {
    PlanOptions o = with(Method::tfms, 0.6);
    o.tolerance = tol;
    o.bend_radii = true;
    const PlanResult r = plan(m, s, g, o);
    EXPECT_GT(r.waypoints.size(), last_n);
    last_n = r.waypoints.size();
    for (const Point& p : r.path) {
      double d = 1e9;
      for (std::size_t k = 1; k < r.waypoints.size(); ++k) {
        const auto &a = r.waypoints[k - 1], &b = r.waypoints[k];
        const double ex = b.x - a.x, ey = b.y - a.y, l2 = ex * ex + ey * ey;
        const double t = std::clamp(((p.x - a.x) * ex + (p.y - a.y) * ey) / l2, 0.0, 1.0);
        d = std::min(d, std::hypot(p.x - a.x - t * ex, p.y - a.y - t * ey));
      }
      EXPECT_LE(d, tol + 1e-9);
    }
    EXPECT_EQ(r.waypoints.front().radius, 0.0);
    EXPECT_EQ(r.waypoints.back().radius, 0.0);
  }
  std::vector<Waypoint> w{{0, 0, 0}, {100, 0, 0}, {100, 50, 0}};
  fill_bend_radii(w);
  EXPECT_NEAR(w[1].radius, 25.0, 1e-9);  // 90 deg bend, a = 25 m: R = 25 / tan 45
}

// The named errors: start or goal off the map, on an obstacle, an enclosed goal, a goal inside
// the closed part of the guidance range; bad options are InputErrors.
TEST(PlanningMethods, NamedErrors) {
  using K = PlanningError::Kind;
  GridMap m = disc_map(60, 60, {{{15, 15, 5}}});
  for (std::size_t i = 35; i <= 50; ++i)  // a closed square ring around (42.5, 42.5)
    for (std::size_t j = 35; j <= 50; ++j)
      if (i == 35 || i == 50 || j == 35 || j == 50) m.free[m.index(i, j)] = 0;
  auto kind = [&](Point s, Point g, PlanOptions o = with(Method::tfms)) {
    try {
      plan(m, s, g, o);
    } catch (const PlanningError& e) {
      EXPECT_NE(std::string(e.what()).find(PlanningError::name(e.kind())), std::string::npos);
      return static_cast<int>(e.kind());
    }
    return -1;
  };
  EXPECT_EQ(kind({-1, 5}, {30, 30}), static_cast<int>(K::start_off_map));
  EXPECT_EQ(kind({5, 5}, {30, 61}), static_cast<int>(K::goal_off_map));
  EXPECT_EQ(kind({15, 15}, {30, 30}), static_cast<int>(K::start_on_obstacle));
  EXPECT_EQ(kind({5, 5}, {15, 16}), static_cast<int>(K::goal_on_obstacle));
  EXPECT_EQ(kind({5, 5}, {42.5, 42.5}), static_cast<int>(K::unreachable_goal));
  PlanOptions o = with(Method::atfms);
  o.guidance = {0.0, 30 * std::numbers::pi / 180, 20.0};
  EXPECT_EQ(kind({30, 30}, {30, 45}, o), static_cast<int>(K::unreachable_goal));  // 90 deg off
  EXPECT_EQ(kind({30, 30}, {5, 30}, o), -1);  // behind the start, but beyond the range: fine
  // A one-cell wall ring two cells round the start: the start's 3-cell source disc must not
  // leak through it.
  GridMap ring = disc_map(40, 40, {});
  for (std::size_t i = 18; i <= 22; ++i)
    for (std::size_t j = 18; j <= 22; ++j)
      if (i == 18 || i == 22 || j == 18 || j == 22) ring.free[ring.index(i, j)] = 0;
  EXPECT_THROW(plan(ring, {20.5, 20.5}, {35, 35}, with(Method::fmm)), PlanningError);
  EXPECT_THROW(plan(m, {5, 5}, {30, 30}, with(Method::tfms, 1.5)), ftsim::InputError);
  o.guidance.range = 0;
  EXPECT_THROW(plan(m, {5, 5}, {30, 30}, o), ftsim::InputError);
  EXPECT_THROW(parse_method("atfm"), ftsim::InputError);
  EXPECT_EQ(parse_method("ATFMS"), Method::atfms);
}

// The two ways to the FMS safety potential agree: the fast-marching distance from the obstacle
// cells and OpenCV's exact Euclidean distance transform. The march starts from the staircase
// edge of round obstacles, where the second-order scheme underestimates: 7 % at worst beyond
// 6 cells, 1.5 % on average (one reason the exact transform is the default).
TEST(PlanningMethods, SafetyPotentialByFastMarchingMatchesTheDistanceTransform) {
  const GridMap m = disc_map(100, 200, {{{50, 70, 12}}, {{25, 120, 10}}, {{75, 140, 10}}});
  const auto a = obstacle_distance(m, {}, SafetyDistance::fmm);
  const auto b = obstacle_distance(m, {}, SafetyDistance::edt);
  double worst = 0, mean = 0;
  std::size_t wk = 0, n = 0;
  for (std::size_t k = 0; k < m.size(); ++k) {
    if (!m.free[k]) {
      EXPECT_EQ(a[k], 0.0);  // (the map edge is an obstacle one cell out for both)
      EXPECT_EQ(b[k], 0.0);
    } else if (b[k] > 6.0) {
      if (std::abs(a[k] - b[k]) / b[k] > worst) wk = k;
      mean += std::abs(a[k] - b[k]) / b[k];
      ++n;
      worst = std::max(worst, std::abs(a[k] - b[k]) / b[k]);
    }
  }
  std::printf("safety potential: max rel. difference FMM vs EDT %.4f at (%zu, %zu): %g vs %g\n",
              worst, wk / m.cols, wk % m.cols, a[wk], b[wk]);
  mean /= static_cast<double>(n);
  std::printf("mean rel. difference %.4f\n", mean);
  EXPECT_LT(worst, 0.08);
  EXPECT_LT(mean, 0.02);
}

// Bathymetry sources other than a grid: scattered points (gridded by the environment module) and
// a scenario whose <environment> holds the bathymetry and a water-level series, taken at --time.
TEST(PlanningMethods, BathymetryFromPointsAndFromAScenarioWithWaterLevel) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("ftsim_planbathy_" + std::to_string(getpid()));
  fs::create_directories(dir);
  {
    std::ofstream f(dir / "pts.xyz");
    f << "# x y depth: a 200 m x 100 m basin, 12 m deep, a 9 m bar at x = 100 m\n";
    for (int x = 0; x <= 200; x += 10)
      for (int y = 0; y <= 100; y += 10) f << x << " " << y << " " << (x == 100 ? 9 : 12) << "\n";
    std::ofstream g(dir / "grid.asc");
    g << "ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 10\n10 4 10\n10 10 10\n";
    std::ofstream s(dir / "scenario.xml");
    s << "<scenario name=\"t\"><environment><bathymetry type=\"grid\" file=\"grid.asc\"/>"
         "<water_level><col name=\"time\" unit=\"h\"/><col name=\"level\" unit=\"m\"/>"
         "<row>0; 0</row><row>6; 3</row></water_level></environment></scenario>";
  }
  BathymetryMapOptions o;
  o.draft = 10;
  o.cell = 10.0;
  const GridMap pts = load_bathymetry_map((dir / "pts.xyz").string(), o);
  EXPECT_EQ(pts.rows, 21u);  // nodes at 0..200 m: cells centred on them
  EXPECT_EQ(pts.cols, 11u);
  EXPECT_FALSE(pts.is_free({100, 50}));  // the bar: 9 m < 10 m
  EXPECT_TRUE(pts.is_free({50, 50}));
  o.cell.reset();
  // Grid 2 x 3 cells of 10 m, first row northernmost: the 4 m cell is at (x 15, y 15). Level at
  // t = 0: 0 m, closed for T 5 m; at t = 6 h: +3 m, 7 m >= 5 m x 1.1.
  o.draft = 5;
  o.ukc_min = 0.1;
  o.time = 0;
  const GridMap low = load_bathymetry_map((dir / "scenario.xml").string(), o);
  ASSERT_EQ(low.rows, 2u);
  ASSERT_EQ(low.cols, 3u);
  EXPECT_FALSE(low.is_free({15, 15}));
  EXPECT_TRUE(low.is_free({5, 15}));
  o.time = 6 * 3600.0;
  const GridMap high = load_bathymetry_map((dir / "scenario.xml").string(), o);
  EXPECT_TRUE(high.is_free({15, 15}));
  o.water_level = 0.0;  // an explicit level overrides the series
  EXPECT_FALSE(load_bathymetry_map((dir / "scenario.xml").string(), o).is_free({15, 15}));
  fs::remove_all(dir);
}
