// A plan over the Panama Canal bathymetry (thesis 7.6; bathymetry/panama_canal_section.xml) for
// the Q-Flex LNG carrier (T = 12.0 m, B = 50 m) with the navigability rule depth >= T (1 + 10 %):
// the shipped track tracks/panama_canal_planned.xml is that plan, and it stays inside the
// navigable area of the exact canal section (not only of its raster) with the half beam to spare.
#include <gtest/gtest.h>

#include <cmath>

#include "ftsim/autopilot/io/track.hpp"
#include "ftsim/environment/confined_environment.hpp"
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/planning/planner.hpp"

using namespace ftsim;
using namespace ftsim::planning;

TEST(PlanningPanama, TfmsPlanStaysInsideTheNavigableCanal) {
  const std::string root = FTSIM_SOURCE_DIR;
  BathymetryMapOptions bo;
  bo.draft = 12.0;
  bo.ukc_min = 0.10;
  const GridMap map = load_bathymetry_map(root + "/bathymetry/panama_canal_section.xml", bo);
  PlanOptions o;
  o.method = Method::tfms;
  o.saturation = 0.8;
  const PlanResult r = plan(map, {20261, 6038.6}, {177, -7515}, o);
  const auto track = autopilot::read_track(root + "/tracks/panama_canal_planned.xml");
  ASSERT_EQ(track.points.size(), r.waypoints.size());
  for (std::size_t k = 0; k < r.waypoints.size(); ++k) {
    EXPECT_NEAR(track.points[k].x, r.waypoints[k].x, 1e-3) << k;
    EXPECT_NEAR(track.points[k].y, r.waypoints[k].y, 1e-3) << k;
  }
  // The exact canal (not the raster): every point of the track, and the points half a beam to
  // either side of it, have water deeper than T (1 + UKC_min) = 13.2 m.
  const auto env_xml = io::parse_xml("<environment><bathymetry type=\"canal\" file=\"" + root +
                                         "/bathymetry/panama_canal_section.xml\"/></environment>",
                                     "test");
  Particulars ship;
  ship.draft = 12.0;
  const auto env = make_environment(env_xml, root, ship);
  const auto& depth = *dynamic_cast<const ConfinedEnvironment&>(*env).depth;
  const double need = 12.0 * 1.10, half_beam = 25.0;
  int samples = 0;
  double shallowest = 1e9;
  for (std::size_t k = 1; k < track.points.size(); ++k) {
    const auto &a = track.points[k - 1], &b = track.points[k];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const double nx = -(b.y - a.y) / len, ny = (b.x - a.x) / len;  // unit normal
    for (double s = 0; s < len; s += 5.0, ++samples)
      for (double off : {-half_beam, 0.0, half_beam}) {
        const double x = a.x + (b.x - a.x) * s / len + off * nx;
        const double y = a.y + (b.y - a.y) * s / len + off * ny;
        const BedQuery q = depth.bed(x, y);
        ASSERT_TRUE(q.inside) << "(" << x << ", " << y << ")";
        shallowest = std::min(shallowest, q.depth);
        EXPECT_GE(q.depth, need) << "(" << x << ", " << y << ")";
      }
  }
  EXPECT_GT(samples, 5000);
  EXPECT_NEAR(shallowest, 14.4, 1e-6);  // on the flat bed all the way
  EXPECT_GT(r.min_clearance, half_beam);
  EXPECT_NEAR(r.length, 26700, 500);  // Gatun to the Pacific side, along the canal
}
