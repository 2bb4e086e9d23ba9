// Bathymetry: ESRI ASCII grids (georeferencing, bilinear, malformed input), scattered points,
// canal sections, time series and water level.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "ftsim/environment/confined_environment.hpp"
#include "ftsim/environment/depth_field.hpp"
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/environment/series.hpp"

using namespace ftsim;

namespace {

// 3 rows x 4 cols, lower-left corner at east 1000, north 2000, cell 10 m. First row = north.
const char* kGrid =
    "ncols 4\nnrows 3\nxllcorner 1000\nyllcorner 2000\ncellsize 10\nNODATA_value -9999\n"
    "31 32 33 34\n"
    "21 22 23 -9999\n"
    "11 12 13 14\n";

std::string error_of(const std::string& text) {
  try {
    parse_esri_ascii(text, "bad.asc");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

Particulars ship(double lpp, double beam, double draft) {
  Particulars p;
  p.lpp = lpp;
  p.beam = beam;
  p.draft = draft;
  p.volume = 0.8 * lpp * beam * draft;
  return p;
}

}  // namespace

TEST(EnvGrid, EsriGridIsNorthUpWithEastingAsFtsimY) {
  const auto g = parse_esri_ascii(kGrid, "g.asc");
  // South-west cell centre: north 2005, east 1005 -> last data row, first column.
  EXPECT_DOUBLE_EQ(g->bed(2005, 1005).depth, 11.0);
  // North-west cell centre: first data row.
  EXPECT_DOUBLE_EQ(g->bed(2025, 1005).depth, 31.0);
  // East is ftsim y: the south-east cell.
  EXPECT_DOUBLE_EQ(g->bed(2005, 1035).depth, 14.0);
  // NODATA = land at the datum.
  EXPECT_DOUBLE_EQ(g->bed(2015, 1035).depth, 0.0);
}

TEST(EnvGrid, BilinearBetweenNodesAndOutsideDomain) {
  const auto g = parse_esri_ascii(kGrid, "g.asc");
  EXPECT_NEAR(g->bed(2010, 1010).depth, (11 + 12 + 21 + 22) / 4.0, 1e-12);
  double gx, gy;
  const BedQuery q = g->value_gradient(2010, 1010, gx, gy);
  EXPECT_TRUE(q.inside);
  EXPECT_NEAR(gx, 1.0, 1e-12);                 // +10 per 10 m northwards
  EXPECT_NEAR(gy, 0.1, 1e-12);                 // +1 per 10 m eastwards
  EXPECT_TRUE(g->bed(2000.5, 1000.5).inside);  // within half a cell of the nodes
  EXPECT_FALSE(g->bed(1999, 1010).inside);
  EXPECT_FALSE(g->bed(2010, 1041).inside);
}

TEST(EnvGrid, OriginOffsetAndElevationOption) {
  GridReadOptions o;
  o.origin_north = 2000;
  o.origin_east = 1000;
  o.elevation = true;
  const auto g = parse_esri_ascii(kGrid, "g.asc", o);
  EXPECT_DOUBLE_EQ(g->bed(5, 5).depth, -11.0);
}

TEST(EnvGrid, MalformedGridsAreRejectedWithNamedErrors) {
  EXPECT_NE(error_of("ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\n1 2\n3 4\n").find("cellsize"),
            std::string::npos);
  EXPECT_NE(error_of("ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\nfoo 3\n1 2\n3 4\n")
                .find("foo"),
            std::string::npos);
  EXPECT_NE(error_of("ncols 2\nnrows 3\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2\n3 4\n")
                .find("data rows"),
            std::string::npos);
  EXPECT_NE(error_of("ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 nan\n3 4\n")
                .find("not finite"),
            std::string::npos);
  EXPECT_NE(error_of("ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 0\n1 2\n3 4\n")
                .find("cellsize must be positive"),
            std::string::npos);
  EXPECT_NE(error_of("ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize -5\n1 2\n3 4\n")
                .find("cellsize must be positive"),
            std::string::npos);
  EXPECT_NE(error_of("ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2\n3 4 5\n")
                .find("ncols"),
            std::string::npos);
  // The error names the file and the line.
  EXPECT_NE(error_of("ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2\n3 x\n")
                .find("bad.asc"),
            std::string::npos);
  // A header asking for more nodes than a grid can hold (found by fuzz_grid: the count
  // overflowed the size conversion): named, before any allocation.
  EXPECT_NE(error_of("ncols 45\nnrows 1" + std::string(130, '1') +
                     "\nxllcorner 0\nyllcorner 0\ncellsize 15\n1 2\n3 4\n")
                .find("beyond what ftsim reads"),
            std::string::npos);
  EXPECT_NE(error_of("ncols 20000\nnrows 20000\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2\n")
                .find("at most 1e+08 nodes"),
            std::string::npos);
}

TEST(EnvGrid, ScatteredPointsOnALatticeReproduceThePlane) {
  std::vector<double> x, y, d;
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 5; ++j) {
      x.push_back(100.0 * i);
      y.push_back(50.0 * j);
      d.push_back(10.0 + 0.01 * x.back() - 0.02 * y.back());
    }
  const auto g = grid_points(x, y, d, 50.0, 120.0, {});
  EXPECT_NEAR(g->bed(300, 100).depth, 10.0 + 3.0 - 2.0, 1e-12);  // node with a point
  // Between points: IDW of a plane on a symmetric stencil is the plane value.
  EXPECT_NEAR(g->bed(350, 125).depth, 10.0 + 3.5 - 2.5, 0.3);
  EXPECT_THROW(grid_points({0, 1}, {0, 1}, {1, 1}, 1, 1, {}), InputError);
  // Points spread over more cells than a grid can hold, or a search radius of a million cells.
  try {
    grid_points({0, 1e9, 0}, {0, 0, 1e9}, {1, 1, 1}, 1.0, 10.0, {});
    ADD_FAILURE() << "no error for a 1e9 x 1e9 grid";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("beyond what ftsim grids"), std::string::npos) << e.what();
  }
  try {  // fuzz_grid's slow input: 3 points over 3,333 km x 450 m at 10 m cells (1.5e7 nodes)
    grid_points({0.4, 41, 3333333}, {464, 44, 14.4}, {16, 1, 14}, 10.0, 30.0, {});
    ADD_FAILURE() << "no error for 1.5e7 nodes";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("beyond what ftsim grids"), std::string::npos) << e.what();
  }
  EXPECT_THROW(grid_points(x, y, d, 50.0, 1e12, {}), InputError);
}

TEST(EnvCanal, TrapezoidDepthsPerSide) {
  CanalSectionSpec s;
  s.x = {0, 1000};
  s.y = {0, 0};  // axis towards north: starboard = east (+y)
  s.bottom_width = 200;
  s.depth = 15;
  s.slope_port = 2;
  s.slope_starboard = 4;
  CanalSection c(s, {});
  EXPECT_DOUBLE_EQ(c.bed(500, 0).depth, 15);
  EXPECT_DOUBLE_EQ(c.bed(500, 100).depth, 15);
  EXPECT_DOUBLE_EQ(c.bed(500, 120).depth, 15 - 20.0 / 4);   // starboard slope 1:4
  EXPECT_DOUBLE_EQ(c.bed(500, -120).depth, 15 - 20.0 / 2);  // port slope 1:2
  EXPECT_LT(c.bed(500, 200).depth, 0);                      // land beyond the waterline
  EXPECT_TRUE(c.bed(500, 0).inside);
  EXPECT_FALSE(c.bed(-10, 0).inside);
  EXPECT_FALSE(c.bed(1010, 0).inside);
  EXPECT_NEAR(*c.axis_heading(500, 0), 0.0, 1e-12);
}

TEST(EnvCanal, BadSectionsRejected) {
  auto make = [](double w, double h, double sp, double ss) {
    CanalSectionSpec s;
    s.x = {0, 100};
    s.y = {0, 0};
    s.bottom_width = w;
    s.depth = h;
    s.slope_port = sp;
    s.slope_starboard = ss;
    return CanalSection(s, {"canal.xml", 3, "section"});
  };
  auto msg = [&](double w, double h, double sp, double ss) {
    try {
      make(w, h, sp, ss);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(msg(-10, 15, 1, 1).find("bottom_width"), std::string::npos);
  EXPECT_NE(msg(100, -1, 1, 1).find("depth"), std::string::npos);
  EXPECT_NE(msg(100, 15, -1, 1).find("slope_port"), std::string::npos);
  EXPECT_NE(msg(100, 15, 1, -2).find("slope_starboard"), std::string::npos);
  EXPECT_NE(msg(100, 15, 1, -2).find("canal.xml"), std::string::npos);
  EXPECT_NO_THROW(make(100, 15, 0, 0));  // vertical walls are fine
  CanalSectionSpec one;
  one.x = {0};
  one.y = {0};
  one.bottom_width = 1;
  one.depth = 1;
  EXPECT_THROW(CanalSection(one, {}), InputError);
}

TEST(EnvCanal, BankLinesToesAndSidesInTheSample) {
  ConfinedEnvironment env;
  CanalSectionSpec s;
  s.x = {0, 5000};
  s.y = {0, 0};
  s.bottom_width = 300;
  s.depth = 26;
  s.slope_port = s.slope_starboard = 3;
  env.depth = std::make_unique<CanalSection>(s, SourceLocation{});
  const Particulars p = ship(320, 58, 20.8);
  Vec6 eta = Vec6::Zero(), nu = Vec6::Zero();
  eta << 1000, 40, 0, 0, 0, 0;  // 40 m to starboard of the axis, heading along it
  EnvironmentSample e = env.sample(0, eta, nu, p);
  ASSERT_TRUE(e.bank.present);
  const double line = 150 + 3 * (26 - 20.8);  // keel-level line from the axis
  EXPECT_NEAR(e.bank.dist_starboard, line - 40, 1e-6);
  EXPECT_NEAR(e.bank.dist_port, line + 40, 1e-6);
  EXPECT_NEAR(e.bank.toe_starboard, 110, 1e-6);
  EXPECT_NEAR(e.bank.slope_starboard, 3, 1e-6);
  // Sailing against the axis: the same bank is now to port.
  eta[kYaw] = std::numbers::pi;
  e = env.sample(0, eta, nu, p);
  EXPECT_NEAR(e.bank.dist_port, line - 40, 1e-6);
  EXPECT_NEAR(e.bank.toe_port, 110, 1e-6);
  EXPECT_NEAR(std::abs(e.bank.heading_rel), std::numbers::pi, 1e-12);
  EXPECT_GT(e.bank.depth_port[40], -1);  // profile present
  // A yawed ship: the bow corner is nearer the starboard bank than midship.
  eta[kYaw] = 0.1;
  e = env.sample(0, eta, nu, p);
  EXPECT_NEAR(e.bank.dist_starboard, line - 40 - 160 * std::sin(0.1), 1e-6);
  // Water level raises the depths and moves the keel-level line outwards.
  env.water_level = 1.0;
  eta[kYaw] = 0;
  e = env.sample(0, eta, nu, p);
  EXPECT_NEAR(e.depth, 27.0, 1e-12);
  EXPECT_NEAR(e.bank.dist_starboard, line + 3 - 40, 1e-6);
}

TEST(EnvSeries, InterpolatesAndRejectsBadTimes) {
  TimeSeries s({0, 10, 30}, {{0}, {1}, {-1}});
  EXPECT_DOUBLE_EQ(s.value(5), 0.5);
  EXPECT_DOUBLE_EQ(s.value(20), 0.0);
  EXPECT_DOUBLE_EQ(s.value(-5), 0.0);
  EXPECT_DOUBLE_EQ(s.value(50), -1.0);
  EXPECT_DOUBLE_EQ(s.rate(15), -0.1);
  try {
    TimeSeries({0, 10, 10}, {{0}, {1}, {2}}, {"tide.xml", 7, "table 'water_level'"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not increasing"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("tide.xml"), std::string::npos);
  }
  EXPECT_THROW(TimeSeries({0, 1}, {{0}, {NAN}}), InputError);
}

TEST(EnvLoader, ScenarioSectionsBuildTheEnvironment) {
  const std::string dir = std::string(FTSIM_BINARY_DIR);
  {
    std::ofstream f(dir + "/env_test_grid.asc");
    f << "ncols 3\nnrows 3\nxllcorner 0\nyllcorner 0\ncellsize 100\n20 20 20\n20 20 20\n20 20 20\n";
  }
  const Particulars p = ship(100, 20, 8);
  auto env = make_environment(io::parse_xml(R"(<environment>
      <bathymetry type="grid" file="env_test_grid.asc"/>
      <water_level> <col name="time" unit="s"/> <col name="level" unit="m"/>
        <row>0; 0</row> <row>100; 2</row> </water_level>
      <current type="uniform"> <coeff name="speed" unit="m/s" value="1"/>
        <coeff name="direction_to" unit="deg" value="90"/> </current>
    </environment>)"),
                              dir, p);
  Vec6 eta = Vec6::Zero(), nu = Vec6::Zero();
  eta << 100, 100, 0, 0, 0, 0;
  const EnvironmentSample e = env->sample(50, eta, nu, p);
  EXPECT_NEAR(e.depth, 21.0, 1e-12);
  EXPECT_NEAR(e.current[1], 1.0, 1e-12);  // towards east
  EXPECT_NEAR(e.current[0], 0.0, 1e-12);
  // The old flat fields still work.
  auto flat =
      make_environment(io::parse_xml(R"(<environment><coeff name="depth" unit="m" value="12"/>
      <coeff name="current_speed" unit="m/s" value="0.5"/>
      <coeff name="current_direction_to" unit="deg" value="180"/></environment>)"),
                       dir, p);
  const EnvironmentSample f = flat->sample(0, eta, nu, p);
  EXPECT_DOUBLE_EQ(f.depth, 12.0);
  EXPECT_NEAR(f.current[0], -0.5, 1e-12);
  EXPECT_FALSE(f.bank.present);
  // Unknown types and conflicting fields are errors that name them.
  EXPECT_THROW(
      make_environment(io::parse_xml(R"(<environment><bathymetry type="mesh"/></environment>)"),
                       dir, p),
      InputError);
  EXPECT_THROW(make_environment(io::parse_xml(R"(<environment><coeff name="depth" value="12"/>
      <bathymetry type="grid" file="env_test_grid.asc"/></environment>)"),
                                dir, p),
               InputError);
  // The Panama Canal section loads and has the thesis's geometry.
  auto pan = make_environment(io::parse_xml(R"(<environment>
      <bathymetry type="canal" file="bathymetry/panama_canal_section.xml"/></environment>)"),
                              FTSIM_SOURCE_DIR, ship(300, 50, 12));
  Vec6 wp = Vec6::Zero();
  wp << 20507, 6354, 0, 0, 0, 0;  // WP1, on the centreline
  const auto* canal = dynamic_cast<const ConfinedEnvironment*>(pan.get());
  ASSERT_NE(canal, nullptr);
  const auto* cs = dynamic_cast<const CanalSection*>(canal->depth.get());
  ASSERT_NE(cs, nullptr);
  EXPECT_EQ(cs->spec().x.size(), 41u);
  EXPECT_DOUBLE_EQ(cs->bed_at_offset(0), 14.4);
  EXPECT_DOUBLE_EQ(cs->bed_at_offset(109), 14.4);
  EXPECT_NEAR(cs->bed_at_offset(109 + 2.0 / 3.0 * 7.2), 7.2, 1e-4);
}

TEST(EnvGrid, LateralBankSearchOnAGridMatchesTheCanalSection) {
  // A grid sampled from a trapezoidal canal along north: the grid search must find the same
  // keel-level lines and toes (within the bilinear error of one cell) as the analytic section.
  CanalSectionSpec s;
  s.x = {-1000, 3000};
  s.y = {0, 0};
  s.bottom_width = 200;
  s.depth = 20;
  s.slope_port = 3;
  s.slope_starboard = 5;
  const CanalSection canal(s, {});
  const double cell = 5.0;
  const std::size_t nr = 201, nc = 121;  // north 0..1000, east -300..300
  std::vector<double> d(nr * nc);
  for (std::size_t i = 0; i < nr; ++i)
    for (std::size_t j = 0; j < nc; ++j)
      d[i * nc + j] = std::max(-5.0, canal.bed_at_offset(-300.0 + cell * static_cast<double>(j)));
  ConfinedEnvironment grid_env, canal_env;
  grid_env.depth = std::make_unique<DepthGrid>(0.0, -300.0, cell, nr, nc, d, SourceLocation{});
  canal_env.depth = std::make_unique<CanalSection>(s, SourceLocation{});
  const Particulars p = ship(150, 25, 9);
  Vec6 eta = Vec6::Zero(), nu = Vec6::Zero();
  eta << 500, 23, 0, 0, 0, 0;
  const BankSample g = grid_env.sample(0, eta, nu, p).bank;
  const BankSample c = canal_env.sample(0, eta, nu, p).bank;
  ASSERT_TRUE(g.present);
  EXPECT_NEAR(g.dist_starboard, c.dist_starboard, 0.05);
  EXPECT_NEAR(g.dist_port, c.dist_port, 0.05);
  EXPECT_NEAR(g.dist_starboard, 100 + 5 * 11 - 23, 0.05);
  EXPECT_NEAR(g.toe_starboard, c.toe_starboard, 1.0);  // grid toe: bed risen 1 % of the depth
  EXPECT_NEAR(g.slope_starboard, 5.0, 0.3);
  for (int k = 0; k < BankSample::kProfilePoints; ++k) {
    EXPECT_NEAR(g.depth_starboard[static_cast<std::size_t>(k)],
                c.depth_starboard[static_cast<std::size_t>(k)], 1e-6);
    EXPECT_NEAR(g.depth_port[static_cast<std::size_t>(k)],
                c.depth_port[static_cast<std::size_t>(k)], 1e-6);
  }
}

TEST(EnvCanal, PanamaCentrelineIsSymmetricEverywhereAndEndsAreOutside) {
  auto env = make_environment(io::parse_xml(R"(<environment>
      <bathymetry type="canal" file="bathymetry/panama_canal_section.xml"/></environment>)"),
                              FTSIM_SOURCE_DIR, ship(230, 50, 12));
  const auto* ce = dynamic_cast<const ConfinedEnvironment*>(env.get());
  const auto* cs = dynamic_cast<const CanalSection*>(ce->depth.get());
  const auto& x = cs->spec().x;
  const auto& y = cs->spec().y;
  const Particulars p = ship(230, 50, 12);
  const double line = 109 + 2.0 / 3.0 * (14.4 - 12.0);  // keel-level line from the axis
  for (std::size_t k = 0; k + 1 < x.size(); ++k)
    for (double f : {0.1, 0.5, 0.9}) {
      Vec6 eta = Vec6::Zero(), nu = Vec6::Zero();
      eta << x[k] + f * (x[k + 1] - x[k]), y[k] + f * (y[k + 1] - y[k]), 0, 0, 0,
          std::atan2(y[k + 1] - y[k], x[k + 1] - x[k]);
      const EnvironmentSample e = env->sample(0, eta, nu, p);
      EXPECT_DOUBLE_EQ(e.depth, 14.4) << "WP" << k + 1;
      // Midship toes are symmetric; the keel-level distances are the minimum over bow, midship
      // and stern, so near a bend the bow or stern station is closer to one bank.
      EXPECT_NEAR(e.bank.toe_port, 109.0, 1e-6) << "WP" << k + 1;
      EXPECT_NEAR(e.bank.toe_starboard, 109.0, 1e-6) << "WP" << k + 1;
      EXPECT_LE(e.bank.dist_port, line + 1e-6);
      EXPECT_LE(e.bank.dist_starboard, line + 1e-6);
      EXPECT_GT(e.bank.dist_port, 0.5 * p.beam);  // a straight 230 m ship fits every bend
      EXPECT_GT(e.bank.dist_starboard, 0.5 * p.beam);
      EXPECT_NEAR(e.bank.heading_rel, 0.0, 1e-12);
      const bool bow_past_end =
          k + 2 == x.size() && (1 - f) * std::hypot(x[k + 1] - x[k], y[k + 1] - y[k]) < 115;
      EXPECT_EQ(e.outside_domain, bow_past_end) << "WP" << k + 1 << " f " << f;
    }
  Vec6 beyond = Vec6::Zero();
  beyond << -400, -7560, 0, 0, 0, std::numbers::pi;  // past WP41
  EXPECT_TRUE(env->sample(0, beyond, Vec6::Zero(), p).outside_domain);
}
