#include "ftsim/environment/geo_frame.hpp"

#include <proj.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "ftsim/core/shared_library.hpp"

namespace ftsim {

namespace {

// libproj is opened when the first coordinate transformation is made, not at program start
// (core/shared_library.hpp); the calls below go through these wrappers of the same names (the
// names in parentheses: no argument-dependent lookup of the global declarations).
const SharedLibrary& proj() {
  static const SharedLibrary lib(FTSIM_PROJ_LIBRARY, "PROJ");
  return lib;
}
FTSIM_LAZY_FUNCTION(proj(), proj_context_create)
FTSIM_LAZY_FUNCTION(proj(), proj_context_destroy)
FTSIM_LAZY_FUNCTION(proj(), proj_context_errno)
FTSIM_LAZY_FUNCTION(proj(), proj_context_errno_string)
FTSIM_LAZY_FUNCTION(proj(), proj_coord)
FTSIM_LAZY_FUNCTION(proj(), proj_create_crs_to_crs)
FTSIM_LAZY_FUNCTION(proj(), proj_destroy)
FTSIM_LAZY_FUNCTION(proj(), proj_log_level)
FTSIM_LAZY_FUNCTION(proj(), proj_normalize_for_visualization)
FTSIM_LAZY_FUNCTION(proj(), proj_trans)

}  // namespace

namespace {

// One PROJ context and transformation per call: load-time only, so no sharing between threads.
struct Transform {
  PJ_CONTEXT* ctx = nullptr;
  PJ* pj = nullptr;
  Transform(const std::string& from, const std::string& to, const SourceLocation& where) {
    ctx = (proj_context_create)();
    (proj_log_level)(ctx, PJ_LOG_NONE);
    PJ* raw = (proj_create_crs_to_crs)(ctx, from.c_str(), to.c_str(), nullptr);
    if (!raw) {
      const std::string msg = (proj_context_errno_string)(ctx, (proj_context_errno)(ctx));
      (proj_context_destroy)(ctx);
      throw InputError(where, "PROJ cannot transform from CRS '" + from + "' (" + msg +
                                  "); give e.g. crs=\"EPSG:28992\" or \"EPSG:4326\"");
    }
    pj = (proj_normalize_for_visualization)(ctx, raw);  // GIS order: lon/lat, easting/northing
    (proj_destroy)(raw);
    if (!pj) {
      (proj_context_destroy)(ctx);
      throw InputError(where, "PROJ cannot normalise the axis order of CRS '" + from + "'");
    }
  }
  ~Transform() {
    (proj_destroy)(pj);
    (proj_context_destroy)(ctx);
  }
  Transform(const Transform&) = delete;
  Transform& operator=(const Transform&) = delete;
  std::pair<double, double> apply(double x, double y, const SourceLocation& where) const {
    PJ_COORD c = (proj_coord)(x, y, 0, 0);
    c = (proj_trans)(pj, PJ_FWD, c);
    if (!std::isfinite(c.xy.x) || !std::isfinite(c.xy.y))
      throw InputError(where, "PROJ cannot transform the point (" + std::to_string(x) + ", " +
                                  std::to_string(y) + ")");
    return {c.xy.x, c.xy.y};
  }
};

}  // namespace

LocalFrame::LocalFrame(double lat, double lon) : origin_{lat, lon} {
  if (!(std::abs(lat) < 85) || !(std::abs(lon) <= 360))
    throw InputError("frame origin latitude/longitude out of range: " + std::to_string(lat) + ", " +
                     std::to_string(lon));
}

std::string LocalFrame::proj_string() const {
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "+proj=tmerc +lat_0=%.10f +lon_0=%.10f +k=1 +x_0=0 +y_0=0 +ellps=WGS84 +units=m "
                "+no_defs +type=crs",
                origin_.lat, origin_.lon);
  return buf;
}

void LocalFrame::to_local(const std::string& crs, const std::vector<double>& x,
                          const std::vector<double>& y, std::vector<double>& north,
                          std::vector<double>& east, const SourceLocation& where) const {
  const Transform t(crs, proj_string(), where);
  north.resize(x.size());
  east.resize(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto [e, n] = t.apply(x[i], y[i], where);
    north[i] = n;
    east[i] = e;
  }
}

std::pair<double, double> LocalFrame::from_local(const std::string& crs, double north, double east,
                                                 const SourceLocation& where) const {
  const Transform t(proj_string(), crs, where);
  return t.apply(east, north, where);
}

GeoPoint centroid_lonlat(const std::string& crs, const std::vector<double>& x,
                         const std::vector<double>& y, const SourceLocation& where) {
  if (x.empty()) throw InputError(where, "no points for a frame origin");
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(x.size());
  my /= static_cast<double>(x.size());
  const Transform t(crs, "EPSG:4326", where);
  const auto [lon, lat] = t.apply(mx, my, where);
  return {lat, lon};
}

}  // namespace ftsim
