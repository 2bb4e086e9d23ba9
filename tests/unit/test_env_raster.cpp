// Survey rasters through GDAL (environment/raster_grid.hpp, `<bathymetry type="raster">`). The
// rasters are made here by GDAL's own gdal_translate (gdal-bin) from ESRI ASCII grids written by
// the test. Oracles: a bed linear in the raster's coordinates (RD New, EPSG:28992), which the
// resampling onto the local frame must reproduce at any point of the footprint to within PROJ's
// round trip through the datum shift (the point placed by PROJ's datum-aware operation); and, for
// crs="local", ftsim's own ESRI reader of the same grid.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "ftsim/environment/confined_environment.hpp"
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/environment/raster_grid.hpp"
#include "ftsim/io/xml_dialect.hpp"

using namespace ftsim;
namespace fs = std::filesystem;

namespace {

// RD New metres near Vlissingen (the Western Scheldt mesh's area).
constexpr double kX0 = 30000, kY0 = 385000, kCell = 25;
constexpr int kCols = 60, kRows = 40;

double linear_bed(double X, double Y) { return 12.0 + 0.002 * (X - kX0) - 0.003 * (Y - kY0); }

fs::path dir() {
  static const fs::path d = [] {
    // One folder per process: ctest runs the tests of this file in parallel processes.
    const fs::path p =
        fs::temp_directory_path() / ("ftsim_raster_test_" + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
  }();
  return d;
}

/// An ESRI ASCII grid of the linear bed (first row the northernmost), NODATA -9999 in the pixels
/// where `hole` is true.
fs::path write_asc(const std::string& name, bool with_hole) {
  const fs::path p = dir() / (name + ".asc");
  std::ofstream f(p);
  f << "ncols " << kCols << "\nnrows " << kRows << "\nxllcorner " << kX0 << "\nyllcorner " << kY0
    << "\ncellsize " << kCell << "\nNODATA_value -9999\n";
  f.precision(17);
  for (int r = 0; r < kRows; ++r) {
    for (int c = 0; c < kCols; ++c) {
      const double X = kX0 + (c + 0.5) * kCell, Y = kY0 + (kRows - r - 0.5) * kCell;
      const bool hole = with_hole && c >= 20 && c < 26 && r >= 10 && r < 16;
      f << (c ? " " : "") << (hole ? -9999.0 : linear_bed(X, Y));
    }
    f << "\n";
  }
  return p;
}

/// gdal_translate the grid into a GeoTIFF (Float64: the ASCII grid read as doubles too, not as
/// the driver's default Float32), with `srs` ("" = none).
fs::path to_geotiff(const fs::path& asc, const std::string& srs) {
  const fs::path tif = fs::path(asc).replace_extension(".tif");
  const std::string cmd = "gdal_translate -q -oo DATATYPE=Float64 -ot Float64 -of GTiff " +
                          (srs.empty() ? "" : "-a_srs " + srs + " ") + asc.string() + " " +
                          tif.string() + " 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return tif;
}

}  // namespace

TEST(EnvRaster, LinearBedInRdNewIsReproducedAtAnyPointThroughTheDatumShift) {
  const fs::path tif = to_geotiff(write_asc("rd_linear", false), "EPSG:28992");
  const auto g = load_raster(tif.string(), {});
  EXPECT_EQ(g->crs(), "EPSG:28992");  // identified from the GeoTIFF's own CRS
  EXPECT_EQ(g->driver(), "GTiff");
  // The datum-aware operation, not a ballpark one (issue 23 item 1).
  EXPECT_NE(g->crs_operation().find("Amersfoort to WGS 84"), std::string::npos)
      << g->crs_operation();
  // The resampled cell is the raster's pixel in metres (RD New's scale is 1 - 1e-4 here).
  EXPECT_NEAR(g->cell(), kCell, 0.01 * kCell);
  std::mt19937 rng(7);
  // Two pixels in from the edge: the local nodes around each point then lie between pixel
  // centres, where the raster's bilinear field is the linear bed (edge values are held beyond).
  std::uniform_real_distribution<double> uc(2, kCols - 2), ur(2, kRows - 2);
  std::vector<double> X, Y, north, east;
  for (int k = 0; k < 200; ++k) {
    X.push_back(kX0 + uc(rng) * kCell);
    Y.push_back(kY0 + ur(rng) * kCell);
  }
  g->frame().to_local("EPSG:28992", X, Y, north, east, {});
  // The nodes went the other way (local -> RD New): PROJ's round trip through the datum shift
  // is not exact to the last bit; the bed may differ by the gradient times that distance.
  std::vector<double> X2, Y2;
  g->frame().from_local("EPSG:28992", north, east, X2, Y2, {});
  double trip = 0, worst = 0;
  for (std::size_t k = 0; k < X.size(); ++k) {
    trip = std::max(trip, std::hypot(X2[k] - X[k], Y2[k] - Y[k]));
    const BedQuery q = g->bed(north[k], east[k]);
    ASSERT_TRUE(q.inside) << k;
    worst = std::max(worst, std::abs(q.depth - linear_bed(X[k], Y[k])));
  }
  std::printf("PROJ round trip %.3g m, largest bed error %.3g m over %zu points\n", trip, worst,
              X.size());
  EXPECT_LT(trip, 1e-3) << "PROJ round trip (m)";
  EXPECT_LT(worst, std::hypot(0.002, 0.003) * trip + 1e-9)
      << "largest error over 200 points (m); round trip " << trip << " m";
  // Outside the footprint (but inside the grid's bounding box, a corner of the rotated
  // footprint) or beyond the box: land or outside, never a made-up depth.
  const BedQuery far = g->bed(north[0] + 1e5, east[0]);
  EXPECT_FALSE(far.inside);
}

TEST(EnvRaster, NodataPixelsAreLandAndTheRestStaysExact) {
  const fs::path tif = to_geotiff(write_asc("rd_hole", true), "EPSG:28992");
  const auto g = load_raster(tif.string(), {});
  std::vector<double> north, east;
  // The hole's centre (pixels 20..25 x rows 10..15 from the north) and a point far from it.
  const double Xh = kX0 + 23 * kCell, Yh = kY0 + (kRows - 13) * kCell;
  const double Xd = kX0 + 50.3 * kCell, Yd = kY0 + 5.7 * kCell;
  g->frame().to_local("EPSG:28992", {Xh, Xd}, {Yh, Yd}, north, east, {});
  EXPECT_NEAR(g->bed(north[0], east[0]).depth, 0.0, 1e-9);  // land: a ship there grounds
  EXPECT_NEAR(g->bed(north[1], east[1]).depth, linear_bed(Xd, Yd), 1e-5);  // round trip: above
}

TEST(EnvRaster, LocalRasterEqualsTheEsriGridItCameFrom) {
  const fs::path asc = write_asc("local", true);
  const fs::path tif = to_geotiff(asc, "");
  RasterReadOptions ro;
  ro.crs = "local";
  ro.origin_north = kY0;
  ro.origin_east = kX0;
  const auto g = load_raster(tif.string(), ro);
  GridReadOptions go;
  go.origin_north = kY0;
  go.origin_east = kX0;
  const auto e = load_esri_ascii(asc.string(), go);
  EXPECT_EQ(g->rows(), e->rows());
  EXPECT_EQ(g->cols(), e->cols());
  EXPECT_DOUBLE_EQ(g->cell(), e->cell());
  EXPECT_DOUBLE_EQ(g->north_min(), e->north_min());
  EXPECT_DOUBLE_EQ(g->east_max(), e->east_max());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> un(e->north_min(), e->north_max()),
      ue(e->east_min(), e->east_max());
  for (int k = 0; k < 500; ++k) {
    const double n = un(rng), ea = ue(rng);
    EXPECT_NEAR(g->bed(n, ea).depth, e->bed(n, ea).depth, 1e-9) << n << " " << ea;
  }
  EXPECT_FALSE(g->geographic());
}

TEST(EnvRaster, BadRastersAreNamedErrors) {
  auto message = [](const std::string& path, const RasterReadOptions& o) {
    try {
      load_raster(path, o, {"env.xml", 7, "bathymetry"});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message((dir() / "none.tif").string(), {}).find("raster file not found"),
            std::string::npos);
  const fs::path text = dir() / "not_a_raster.tif";
  std::ofstream(text) << "hello\n";
  const std::string m1 = message(text.string(), {});
  EXPECT_NE(m1.find("GDAL cannot open it as a raster"), std::string::npos) << m1;
  EXPECT_NE(m1.find("env.xml:7"), std::string::npos) << m1;
  const fs::path bare = to_geotiff(write_asc("bare", false), "");
  EXPECT_NE(message(bare.string(), {}).find("has no CRS: give crs="), std::string::npos);
  RasterReadOptions band2;
  band2.band = 2;
  EXPECT_NE(message(bare.string(), band2).find("no band 2 (the raster has 1)"), std::string::npos);
  RasterReadOptions unknown;
  unknown.crs = "EPSG:999999";
  EXPECT_NE(message(bare.string(), unknown).find("EPSG:999999"), std::string::npos);
}

TEST(EnvRaster, EnvironmentSectionReportsTheRasterAndItsFrame) {
  const fs::path tif = to_geotiff(write_asc("env_linear", false), "EPSG:28992");
  const io::XmlSection sec = io::parse_xml("<environment><bathymetry type=\"raster\" file=\"" +
                                               tif.string() + "\" values=\"depth\"/></environment>",
                                           "env.xml");
  Particulars p;
  p.draft = 5;
  p.rho = 1025;
  const auto env = make_environment(sec, ".", p);
  const auto* ce = dynamic_cast<const ConfinedEnvironment*>(env.get());
  ASSERT_NE(ce, nullptr);
  EXPECT_EQ(ce->crs, "EPSG:28992");
  ASSERT_TRUE(ce->frame_origin.has_value());
  EXPECT_NEAR(ce->frame_origin->lat, 51.45, 0.1);  // near Vlissingen
  bool op = false;
  for (const auto& [k, v] : ce->notes)
    op = op || (k == "bathymetry_crs_operation" && v.find("Amersfoort") != std::string::npos);
  EXPECT_TRUE(op);
  // A misspelt option is refused by the strict reader.
  const io::XmlSection bad = io::parse_xml("<environment><bathymetry type=\"raster\" file=\"" +
                                               tif.string() + "\" bnad=\"1\"/></environment>",
                                           "env.xml");
  EXPECT_THROW(make_environment(bad, ".", p), InputError);
}
