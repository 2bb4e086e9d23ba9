// The canal section's fast paths (issue 9) against independent oracles: bank lines, toes and
// slopes in closed form vs the generic step-and-bisection search of DepthField::banks on point
// queries; the lateral profile walk vs point queries; the grid-indexed projection vs a scan of all
// centreline segments, on a winding centreline and a general profile with vertical steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "ftsim/environment/depth_field.hpp"

using namespace ftsim;

namespace {
CanalSection winding_canal(bool general) {
  CanalSectionSpec s;
  for (int k = 0; k <= 24; ++k) {  // a meandering centreline, 24 segments of ~400-700 m
    s.x.push_back(500.0 * k);
    s.y.push_back(300.0 * std::sin(0.7 * k) + 40.0 * (k % 3));
  }
  if (general) {  // asymmetric, with a vertical step on the port side and a berm to starboard
    s.profile_e = {-160, -120, -120, -90, -60, 50, 70, 95, 140};
    s.profile_bed = {0, 4, 9, 12, 15, 15, 11, 10, 0};
  } else {
    s.bottom_width = 218;
    s.depth = 14.4;
    s.slope_port = 2.0 / 3.0;
    s.slope_starboard = 1.5;
  }
  return CanalSection(s, {});
}

// Nearest segment by scanning all of them (the definition project() must reproduce).
double lateral_by_scan(const CanalSectionSpec& s, double x, double y) {
  double best = std::numeric_limits<double>::infinity(), lat = 0;
  for (std::size_t k = 0; k + 1 < s.x.size(); ++k) {
    const double dx = s.x[k + 1] - s.x[k], dy = s.y[k + 1] - s.y[k], l = std::hypot(dx, dy);
    const double t = std::clamp(((x - s.x[k]) * dx + (y - s.y[k]) * dy) / (l * l), 0.0, 1.0);
    const double d = std::hypot(x - s.x[k] - t * dx, y - s.y[k] - t * dy);
    if (d < best) best = d, lat = ((x - s.x[k]) * -dy + (y - s.y[k]) * dx) / l;
  }
  return lat;
}
}  // namespace

TEST(EnvCanalFast, ClosedFormBanksAgreeWithTheStepSearch) {
  for (bool general : {false, true}) {
    const CanalSection c = winding_canal(general);
    const DepthField& generic = c;
    int compared = 0;
    for (int i = 0; i < 400; ++i) {
      const double x = 600.0 + 27.3 * i, y = 300.0 * std::sin(0.7 * x / 500.0) + 17.0 * std::sin(i);
      for (double e : {-70.0, -20.0, 0.0, 35.0, 60.0}) {
        const double sx = x, sy = y + e;  // points across the waterway
        const CanalSection::Station st = c.project(sx, sy);
        for (double thr : {2.0, 6.0, 11.0}) {
          const LateralBanks f = c.banks(sx, sy, 0.0, thr, 12.5, 500.0);
          const LateralBanks g = generic.DepthField::banks(sx, sy, st.heading, thr, 12.5, 500.0);
          // The generic search probes along the normal of the local axis with point queries,
          // each projected on its own nearest segment: compare where every probe up to the
          // bank lines falls on the station's segment (away from the bends).
          auto near = [](double a, double b) {
            return (std::isinf(a) && std::isinf(b)) || std::abs(a - b) < 1e-6;
          };
          const double nx = -std::sin(st.heading), ny = std::cos(st.heading);
          const double ax = std::cos(st.heading), ay = std::sin(st.heading);
          bool straight = true;
          for (double along : {-150.0, 0.0, 150.0})
            for (double o = -170.0; o <= 170.0; o += 10.0)
              straight = straight &&
                         c.project(sx + along * ax + o * nx, sy + along * ay + o * ny).heading ==
                             st.heading;
          if (!straight) continue;
          ++compared;
          EXPECT_NEAR(st.lateral, lateral_by_scan(c.spec(), sx, sy), 1e-9);
          EXPECT_TRUE(near(f.line_port, g.line_port)) << f.line_port << " " << g.line_port;
          EXPECT_TRUE(near(f.line_starboard, g.line_starboard))
              << f.line_starboard << " " << g.line_starboard;
          // (the generic search puts the toe where the bed has risen 1 %; the canal's toe is
          // where it starts to rise: check that property directly)
          const double centre = c.bed_at_offset(st.lateral);
          for (int dir : {+1, -1}) {
            const double toe = dir > 0 ? f.toe_starboard : f.toe_port;
            if (std::isinf(toe)) continue;
            EXPECT_GE(c.bed_at_offset(st.lateral + dir * (toe - 1e-6)), centre * (1 - 1e-9));
            EXPECT_LT(c.bed_at_offset(st.lateral + dir * (toe + 1e-3)), centre);
            const double line = dir > 0 ? f.line_starboard : f.line_port;
            const double slope = dir > 0 ? f.slope_starboard : f.slope_port;
            if (std::isfinite(line) && line > toe) {
              const double rise = c.bed_at_offset(st.lateral + dir * toe) -
                                  c.bed_at_offset(st.lateral + dir * line);
              EXPECT_NEAR(slope, rise > 1e-9 ? (line - toe) / rise : 0.0, 1e-9);
            }
          }
        }
      }
    }
    EXPECT_GT(compared, 300);
  }
}

TEST(EnvCanalFast, ProfileWalkEqualsPointQueries) {
  const CanalSection c = winding_canal(true);
  std::vector<double> off;
  for (int k = 0; k < 96; ++k) off.push_back(25.0 + (k + 0.5) * 4.95);
  for (double e : {-130.0, -120.0, -60.0, 0.0, 49.99, 95.0, 150.0}) {
    std::vector<double> port(off.size()), stbd(off.size());
    c.profile_at(e, off.data(), off.size(), port.data(), stbd.data());
    for (std::size_t k = 0; k < off.size(); ++k) {
      EXPECT_EQ(stbd[k], c.bed_at_offset(e + off[k])) << e << " " << off[k];
      EXPECT_EQ(port[k], c.bed_at_offset(e - off[k])) << e << " " << off[k];
    }
  }
  // the trapezoid in closed form: bank line where the bed rises to the threshold
  const CanalSection t = winding_canal(false);
  const LateralBanks b = t.banks_at(10.0, 12.0, 500.0);
  // (the toe is where the bed has risen 1e-9 of the depth: 1.5 * 1.44e-8 m up the slope)
  EXPECT_NEAR(b.toe_starboard, 109.0 - 10.0 + 1.5 * 1e-9 * 14.4, 1e-12);
  EXPECT_NEAR(b.line_starboard, 109.0 - 10.0 + 1.5 * (14.4 - 12.0), 1e-9);
  EXPECT_NEAR(b.toe_port, 109.0 + 10.0 + (2.0 / 3.0) * 1e-9 * 14.4, 1e-12);
  EXPECT_NEAR(b.line_port, 109.0 + 10.0 + (2.0 / 3.0) * (14.4 - 12.0), 1e-9);
  EXPECT_NEAR(b.slope_starboard, 1.5, 1e-9);
  EXPECT_TRUE(std::isinf(t.banks_at(10.0, 12.0, 50.0).line_port));  // beyond the range
}

// The grid index finds exactly the segment a scan of all finds, everywhere around the waterway
// (on and off the grid): the lateral offset agrees with the scan's wherever the nearest segment
// is unambiguous (not equidistant from two segments, where either answer is the nearest).
TEST(EnvCanalFast, IndexedProjectionEqualsTheFullScan) {
  const CanalSection c = winding_canal(false);
  const auto& s = c.spec();
  int n = 0;
  for (double x = -3000; x <= 15000; x += 97.1)
    for (double y = -3000; y <= 3500; y += 83.7) {
      // distances to the two nearest segments: skip near-ties
      std::vector<double> d;
      for (std::size_t k = 0; k + 1 < s.x.size(); ++k) {
        const double dx = s.x[k + 1] - s.x[k], dy = s.y[k + 1] - s.y[k], l = std::hypot(dx, dy);
        const double t = std::clamp(((x - s.x[k]) * dx + (y - s.y[k]) * dy) / (l * l), 0.0, 1.0);
        d.push_back(std::hypot(x - s.x[k] - t * dx, y - s.y[k] - t * dy));
      }
      std::sort(d.begin(), d.end());
      if (d[1] - d[0] < 1e-6) continue;
      EXPECT_NEAR(c.project(x, y).lateral, lateral_by_scan(s, x, y), 1e-9) << x << " " << y;
      ++n;
    }
  EXPECT_GT(n, 10000);
}
