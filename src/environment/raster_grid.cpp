#include "ftsim/environment/raster_grid.hpp"

#include <cpl_error.h>
#include <gdal.h>
#include <ogr_srs_api.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "ftsim/core/path_checks.hpp"
#include "ftsim/core/shared_library.hpp"

namespace ftsim {

namespace {

// libgdal (and its ~100 libraries) is opened by the first raster read, not at program start
// (core/shared_library.hpp). Calls are written (name)(...): no argument-dependent lookup of the
// global declarations.
const SharedLibrary& gdal() {
  static const SharedLibrary lib(FTSIM_GDAL_LIBRARY, "GDAL (Debian libgdal32; tools/setup.sh)");
  return lib;
}
FTSIM_LAZY_FUNCTION(gdal(), GDALAllRegister)
FTSIM_LAZY_FUNCTION(gdal(), GDALOpenEx)
FTSIM_LAZY_FUNCTION(gdal(), GDALClose)
FTSIM_LAZY_FUNCTION(gdal(), GDALGetDatasetDriver)
FTSIM_LAZY_FUNCTION(gdal(), GDALGetDriverShortName)
FTSIM_LAZY_FUNCTION(gdal(), GDALGetRasterXSize)
FTSIM_LAZY_FUNCTION(gdal(), GDALGetRasterYSize)
FTSIM_LAZY_FUNCTION(gdal(), GDALGetRasterCount)
FTSIM_LAZY_FUNCTION(gdal(), GDALGetGeoTransform)
FTSIM_LAZY_FUNCTION(gdal(), GDALGetProjectionRef)
FTSIM_LAZY_FUNCTION(gdal(), GDALGetRasterBand)
FTSIM_LAZY_FUNCTION(gdal(), GDALGetRasterNoDataValue)
FTSIM_LAZY_FUNCTION(gdal(), GDALGetRasterScale)
FTSIM_LAZY_FUNCTION(gdal(), GDALGetRasterOffset)
FTSIM_LAZY_FUNCTION(gdal(), GDALRasterIO)
FTSIM_LAZY_FUNCTION(gdal(), CPLGetLastErrorMsg)
FTSIM_LAZY_FUNCTION(gdal(), CPLPushErrorHandler)
FTSIM_LAZY_FUNCTION(gdal(), CPLPopErrorHandler)
FTSIM_LAZY_FUNCTION(gdal(), CPLErrorReset)
FTSIM_LAZY_FUNCTION(gdal(), OSRNewSpatialReference)
FTSIM_LAZY_FUNCTION(gdal(), OSRDestroySpatialReference)
FTSIM_LAZY_FUNCTION(gdal(), OSRAutoIdentifyEPSG)
FTSIM_LAZY_FUNCTION(gdal(), OSRGetAuthorityName)
FTSIM_LAZY_FUNCTION(gdal(), OSRGetAuthorityCode)

constexpr double kMaxNodes = 1e8;  // pixels read, and nodes of the resampled grid

void quiet_errors(CPLErr, CPLErrorNum, const char*) {}  // GDAL's messages go into the error

/// The raster's band as bed depths per pixel (row-major, row 0 the raster's first row); NODATA
/// and non-finite pixels are land (0).
struct Pixels {
  int nx = 0, ny = 0;
  double gt[6] = {0, 1, 0, 0, 0, 1};  // X = gt0 + c gt1 + r gt2, Y = gt3 + c gt4 + r gt5
  std::vector<double> depth;
  std::string driver, wkt;
  bool any_finite = false;
};

Pixels read_pixels(const std::string& path, const RasterReadOptions& opt,
                   const SourceLocation& where) {
  (GDALAllRegister)();
  (CPLPushErrorHandler)(&quiet_errors);
  (CPLErrorReset)();
  struct Pop {
    ~Pop() { (CPLPopErrorHandler)(); }
  } pop;
  auto fail = [&](const std::string& what) -> InputError {
    std::string gdal_msg = (CPLGetLastErrorMsg)();
    return InputError(where,
                      path + ": " + what + (gdal_msg.empty() ? "" : " (GDAL: " + gdal_msg + ")"));
  };
  GDALDatasetH ds =
      (GDALOpenEx)(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr);
  if (!ds) throw fail("GDAL cannot open it as a raster");
  struct Close {
    GDALDatasetH d;
    ~Close() { (GDALClose)(d); }
  } close{ds};
  Pixels p;
  p.driver = (GDALGetDriverShortName)((GDALGetDatasetDriver)(ds));
  p.nx = (GDALGetRasterXSize)(ds);
  p.ny = (GDALGetRasterYSize)(ds);
  if (p.nx < 2 || p.ny < 2)
    throw fail("a raster of " + std::to_string(p.nx) + " x " + std::to_string(p.ny) +
               " pixels (at least 2 x 2)");
  if (static_cast<double>(p.nx) * p.ny > kMaxNodes)
    throw fail("a raster of " + std::to_string(p.nx) + " x " + std::to_string(p.ny) +
               " pixels is beyond what ftsim reads (at most 1e+08)");
  const int bands = (GDALGetRasterCount)(ds);
  if (opt.band < 1 || opt.band > bands)
    throw fail("no band " + std::to_string(opt.band) + " (the raster has " + std::to_string(bands) +
               ")");
  if ((GDALGetGeoTransform)(ds, p.gt) != CE_None)
    throw fail("no geotransform (where its pixels are): not a georeferenced raster");
  if (const char* w = (GDALGetProjectionRef)(ds)) p.wkt = w;
  GDALRasterBandH band = (GDALGetRasterBand)(ds, opt.band);
  int has_nodata = 0;
  const double nodata = (GDALGetRasterNoDataValue)(band, &has_nodata);
  int has_scale = 0, has_offset = 0;
  double scale = (GDALGetRasterScale)(band, &has_scale);
  double offset = (GDALGetRasterOffset)(band, &has_offset);
  if (!has_scale) scale = 1.0;
  if (!has_offset) offset = 0.0;
  std::vector<double> raw(static_cast<std::size_t>(p.nx) * static_cast<std::size_t>(p.ny));
  if ((GDALRasterIO)(band, GF_Read, 0, 0, p.nx, p.ny, raw.data(), p.nx, p.ny, GDT_Float64, 0, 0) !=
      CE_None)
    throw fail("band " + std::to_string(opt.band) + " cannot be read");
  p.depth.resize(raw.size());
  for (std::size_t k = 0; k < raw.size(); ++k) {
    const double v = raw[k];
    if ((has_nodata && v == nodata) || !std::isfinite(v)) {
      p.depth[k] = 0.0;  // land
      continue;
    }
    const double z = v * scale + offset;
    p.depth[k] = opt.elevation ? -z : z;
    p.any_finite = true;
  }
  if (!p.any_finite)
    throw fail("band " + std::to_string(opt.band) + " holds no value (all NODATA)");
  return p;
}

/// "EPSG:<code>" for a WKT GDAL identifies as an EPSG CRS, else the WKT itself (PROJ reads it).
std::string crs_of(const std::string& wkt) {
  OGRSpatialReferenceH srs = (OSRNewSpatialReference)(wkt.c_str());
  if (!srs) return wkt;
  std::string crs = wkt;
  (OSRAutoIdentifyEPSG)(srs);
  const char* name = (OSRGetAuthorityName)(srs, nullptr);
  const char* code = (OSRGetAuthorityCode)(srs, nullptr);
  if (name && code && std::string(name) == "EPSG") crs = "EPSG:" + std::string(code);
  (OSRDestroySpatialReference)(srs);
  return crs;
}

}  // namespace

RasterGrid::RasterGrid(DepthGrid grid, std::string file, std::string driver, std::string crs,
                       std::string crs_operation, LocalFrame frame)
    : DepthGrid(std::move(grid)),
      file_(std::move(file)),
      driver_(std::move(driver)),
      crs_(std::move(crs)),
      crs_operation_(std::move(crs_operation)),
      frame_(frame) {}

std::shared_ptr<const RasterGrid> load_raster(const std::string& path, const RasterReadOptions& opt,
                                              const SourceLocation& where) {
  if (!paths::is_file(path)) throw InputError(where, path + ": raster file not found");
  const Pixels p = read_pixels(path, opt, where);
  const double* g = p.gt;
  const double det = g[1] * g[5] - g[2] * g[4];
  if (!(std::abs(det) > 0) || !std::isfinite(det))
    throw InputError(where, path + ": singular geotransform");
  const bool local = opt.crs == "local";
  std::string crs = local ? "local" : opt.crs.empty() ? crs_of(p.wkt) : opt.crs;
  if (crs.empty())
    throw InputError(where, path +
                                ": the raster has no CRS: give crs=\"EPSG:...\" (or "
                                "crs=\"local\" for metres in the local frame, x east, y north)");

  // Raster (column c, row r: pixel corners at integers) <-> the raster's CRS.
  auto at = [&](double c, double r, double& X, double& Y) {
    X = g[0] + c * g[1] + r * g[2];
    Y = g[3] + c * g[4] + r * g[5];
  };
  // The footprint's outline (every pixel edge) and three pixel centres for the cell size.
  std::vector<double> X, Y;
  auto add = [&](double c, double r) {
    double x, y;
    at(c, r, x, y);
    X.push_back(x);
    Y.push_back(y);
  };
  const int cx = p.nx / 2, cy = p.ny / 2;
  add(cx + 0.5, cy + 0.5);
  add(cx + 1.5, cy + 0.5);
  add(cx + 0.5, cy + 1.5);
  for (int c = 0; c <= p.nx; ++c) add(c, 0), add(c, p.ny);
  for (int r = 1; r < p.ny; ++r) add(0, r), add(p.nx, r);

  LocalFrame frame;
  std::string operation;
  std::vector<double> north, east;
  if (local) {
    operation = "none (crs=\"local\": x east, y north in metres)";
    for (std::size_t k = 0; k < X.size(); ++k) {
      north.push_back(Y[k] - opt.origin_north);
      east.push_back(X[k] - opt.origin_east);
    }
  } else {
    const GeoPoint o = opt.origin ? *opt.origin
                                  : centroid_lonlat(crs, {X.begin() + 3, X.end()},
                                                    {Y.begin() + 3, Y.end()}, where);
    frame = LocalFrame(o.lat, o.lon);
    operation = frame.to_local(crs, X, Y, north, east, where);
  }
  const double cell = std::min(std::hypot(north[1] - north[0], east[1] - east[0]),
                               std::hypot(north[2] - north[0], east[2] - east[0]));
  if (!(cell > 0) || !std::isfinite(cell))
    throw InputError(where, path + ": its pixels have no size in the local frame");
  const auto [nmin, nmax] = std::minmax_element(north.begin() + 3, north.end());
  const auto [emin, emax] = std::minmax_element(east.begin() + 3, east.end());
  // Nodes at cell centres of a grid whose cell rectangles cover the footprint's bounding box.
  const double nrows_d = std::max(2.0, std::ceil((*nmax - *nmin) / cell - 1e-9));
  const double ncols_d = std::max(2.0, std::ceil((*emax - *emin) / cell - 1e-9));
  if (nrows_d * ncols_d > kMaxNodes)
    throw InputError(where, path + ": resampled onto " + std::to_string(nrows_d) + " x " +
                                std::to_string(ncols_d) + " nodes of " + std::to_string(cell) +
                                " m, beyond what ftsim grids (at most 1e+08)");
  const auto nrows = static_cast<std::size_t>(nrows_d), ncols = static_cast<std::size_t>(ncols_d);
  const double north0 = *nmin + 0.5 * cell, east0 = *emin + 0.5 * cell;

  // Each node back in the raster's CRS, then in pixel coordinates; bilinear between the four
  // pixel centres around it (edge values held in the outer half pixel), land outside.
  const double inv[4] = {g[5] / det, -g[2] / det, -g[4] / det, g[1] / det};
  const auto value = [&](double x, double y) {
    const double dx = x - g[0], dy = y - g[3];
    const double c = inv[0] * dx + inv[1] * dy, r = inv[2] * dx + inv[3] * dy;
    const double tol = 1e-9;
    if (!(c >= -tol && c <= p.nx + tol && r >= -tol && r <= p.ny + tol)) return 0.0;
    const double u = std::clamp(c - 0.5, 0.0, p.nx - 1.0), v = std::clamp(r - 0.5, 0.0, p.ny - 1.0);
    const int i0 = std::min(static_cast<int>(u), p.nx - 2),
              j0 = std::min(static_cast<int>(v), p.ny - 2);
    const double fu = u - i0, fv = v - j0;
    const auto px = [&](int i, int j) {
      return p.depth[static_cast<std::size_t>(j) * static_cast<std::size_t>(p.nx) +
                     static_cast<std::size_t>(i)];
    };
    return (1 - fu) * (1 - fv) * px(i0, j0) + fu * (1 - fv) * px(i0 + 1, j0) +
           (1 - fu) * fv * px(i0, j0 + 1) + fu * fv * px(i0 + 1, j0 + 1);
  };
  std::vector<double> depth(nrows * ncols);
  const std::size_t rows_per_batch = std::max<std::size_t>(1, 1000000 / ncols);
  std::vector<double> bn, be, bx, by;
  for (std::size_t i0 = 0; i0 < nrows; i0 += rows_per_batch) {
    const std::size_t i1 = std::min(nrows, i0 + rows_per_batch);
    bn.clear();
    be.clear();
    for (std::size_t i = i0; i < i1; ++i)
      for (std::size_t j = 0; j < ncols; ++j) {
        bn.push_back(north0 + static_cast<double>(i) * cell);
        be.push_back(east0 + static_cast<double>(j) * cell);
      }
    if (local) {
      bx.resize(bn.size());
      by.resize(bn.size());
      for (std::size_t k = 0; k < bn.size(); ++k) {
        bx[k] = be[k] + opt.origin_east;
        by[k] = bn[k] + opt.origin_north;
      }
    } else {
      frame.from_local(crs, bn, be, bx, by, where);
    }
    for (std::size_t k = 0; k < bn.size(); ++k) depth[i0 * ncols + k] = value(bx[k], by[k]);
  }
  DepthGrid grid(north0, east0, cell, nrows, ncols, std::move(depth), where);
  return std::make_shared<const RasterGrid>(std::move(grid), path, p.driver, crs, operation, frame);
}

}  // namespace ftsim
