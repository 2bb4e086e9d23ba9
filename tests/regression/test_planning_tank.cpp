// Thesis 4.2.3.5 and 6.6.4.2: the ATFMS track planned in the towing tank between four obstacles
// (config/maps/towing_tank.png) is the shipped track, and the LNG carrier follows it under
// TRACKCONTROL (config/scenarios/tank_atfms_obstacles.xml, full-scale equivalent x 75) without
// touching an obstacle or a wall: no grounding / bank_contact event is recorded, and the ship's
// outline stays on water cells of the map at every output row.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ftsim/autopilot/io/track.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/planning/planner.hpp"
#include "ftsim/scenario/run_plan.hpp"

using namespace ftsim;
using namespace ftsim::planning;

namespace {
const std::string kRoot = FTSIM_SOURCE_DIR;

/// The shipped plan: thesis 4.2.3.5 parameters (saturation 0.8, turning angle 30 deg, range
/// 4 m model = 300 m full scale, heading along the tank), start (22, 22) and end (290, 22) pixels
/// (pixel centres), the map at 0.2 m x 75 = 15 m per pixel.
PlanResult shipped_plan(const GridMap& map) {
  PlanOptions o;
  o.method = Method::atfms;
  o.saturation = 0.8;
  o.guidance = {0.0, 30 * std::numbers::pi / 180, 300.0};
  return plan(map, {22.5 * 15, 22.5 * 15}, {290.5 * 15, 22.5 * 15}, o);
}
}  // namespace

TEST(PlanningTank, ShippedTrackIsTheAtfmsPlanOfTheTankMap) {
  const GridMap map = load_image_map(kRoot + "/config/maps/towing_tank.png", 15.0);
  ASSERT_EQ(map.rows, 450u);  // 45 x 450 pixels (thesis 4.2.3.5)
  ASSERT_EQ(map.cols, 45u);
  const PlanResult r = shipped_plan(map);
  const auto track = autopilot::read_track(kRoot + "/tracks/towing_tank_atfms_full_scale.xml");
  ASSERT_EQ(track.points.size(), r.waypoints.size());
  for (std::size_t k = 0; k < r.waypoints.size(); ++k) {
    EXPECT_NEAR(track.points[k].x, r.waypoints[k].x, 1e-3) << k;
    EXPECT_NEAR(track.points[k].y, r.waypoints[k].y, 1e-3) << k;
  }
  // The autopilot's track length (vaarlengte) is this track's.
  const auto ap =
      io::load_xml(kRoot + "/config/autopilots/qflex_track_tank_atfms_adaptive_pid.xml");
  EXPECT_NEAR(ap.real("vaarlengte"), track.length(), 1.0);
  // The track keeps more than the half beam (25 m) plus the thesis's track error (45 % B).
  EXPECT_GT(r.min_clearance, 25.0 + 0.45 * 50.0);
}

// A whole 1140 s run (3-5 s; the grid bathymetry's bank search is the cost): suite ...Slow.
TEST(PlanningTankSlow, LngFollowsTheAtfmsTrackWithoutTouchingObstaclesOrWalls) {
  const RunOutput out =
      run_scenario(load_scenario(kRoot + "/config/scenarios/tank_atfms_obstacles.xml"));
  EXPECT_EQ(out.result.end_reason, "end of track");
  for (const auto& e : out.result.events)
    EXPECT_TRUE(e.kind != "grounding" && e.kind != "bank_contact" && e.kind != "outside_domain")
        << e.kind << " at t = " << e.t << " s: " << e.detail;
  // The ship's outline (a rectangle L x B around midship) on water cells at every row.
  const GridMap map = load_image_map(kRoot + "/config/maps/towing_tank.png", 15.0);
  const auto& tr = out.result.trajectory;
  const auto x = tr.series("x"), y = tr.series("y"), psi = tr.series("heading");
  const double L = out.ship->particulars.lpp, B = out.ship->particulars.beam;
  ASSERT_GT(x.size(), 500u);
  int bad = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double a_psi = psi[k] * std::numbers::pi / 180;  // the column is in degrees
    const double c = std::cos(a_psi), s = std::sin(a_psi);
    for (double a = -0.5; a <= 0.5; a += 0.05)
      for (double b : {-0.5, 0.0, 0.5}) {
        const Point p{x[k] + a * L * c - b * B * s, y[k] + a * L * s + b * B * c};
        if (!map.is_free(p) && bad++ < 5)
          ADD_FAILURE() << "outline off the water at t = " << tr.rows[k][0] << " s: (" << p.x
                        << ", " << p.y << "), psi " << psi[k] << ", a " << a << ", b " << b;
      }
  }
  EXPECT_EQ(bad, 0);
  EXPECT_GT(out.kpis["MTE_m"].get<double>(), 0.0);
}
