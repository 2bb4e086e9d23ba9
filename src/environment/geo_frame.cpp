#include "ftsim/environment/geo_frame.hpp"

#include <proj.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <set>
#include <tuple>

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
FTSIM_LAZY_FUNCTION(proj(), proj_coordoperation_get_accuracy)
FTSIM_LAZY_FUNCTION(proj(), proj_create)
FTSIM_LAZY_FUNCTION(proj(), proj_create_crs_to_crs)
FTSIM_LAZY_FUNCTION(proj(), proj_destroy)
FTSIM_LAZY_FUNCTION(proj(), proj_get_name)
FTSIM_LAZY_FUNCTION(proj(), proj_log_level)
FTSIM_LAZY_FUNCTION(proj(), proj_normalize_for_visualization)
FTSIM_LAZY_FUNCTION(proj(), proj_trans)
FTSIM_LAZY_FUNCTION(proj(), proj_trans_get_last_used_operation)

constexpr const char* kWgs84 = "EPSG:4326";

// One PROJ context and transformation per call: load-time only, so no sharing between threads.
// proj_create_crs_to_crs finds the candidate operations between the two CRSs for the area and
// keeps those it can instantiate (the grids it has); proj_trans then uses, per point, the most
// accurate one whose area contains the point: PROJ's best available operation, as pyproj's
// Transformer.from_crs does. The operations used are collected (used()).
class Transform {
 public:
  Transform(const std::string& from, const std::string& to, const SourceLocation& where)
      : from_(from), to_(to) {
    ctx_ = (proj_context_create)();
    (proj_log_level)(ctx_, PJ_LOG_NONE);
    for (const std::string* c : {&from, &to}) {
      // Resolve each CRS on its own first, so that the message names the one PROJ does not know.
      PJ* crs = (proj_create)(ctx_, c->c_str());
      if (!crs) {
        const int err = (proj_context_errno)(ctx_);
        const std::string msg = err ? (proj_context_errno_string)(ctx_, err) : "unknown";
        (proj_context_destroy)(ctx_);
        throw InputError(where, "PROJ cannot resolve the CRS '" + *c + "' (" + msg +
                                    "); give e.g. crs=\"EPSG:28992\" or \"EPSG:4326\"");
      }
      (proj_destroy)(crs);
    }
    PJ* raw = (proj_create_crs_to_crs)(ctx_, from.c_str(), to.c_str(), nullptr);
    if (!raw) {
      const int err = (proj_context_errno)(ctx_);
      const std::string msg = err ? (proj_context_errno_string)(ctx_, err) : "no operation";
      (proj_context_destroy)(ctx_);
      throw InputError(where, "PROJ finds no transformation from CRS '" + from + "' to '" + to +
                                  "' (" + msg + ")");
    }
    pj_ = (proj_normalize_for_visualization)(ctx_, raw);  // GIS order: lon/lat, easting/northing
    (proj_destroy)(raw);
    if (!pj_) {
      (proj_context_destroy)(ctx_);
      throw InputError(where, "PROJ cannot normalise the axis order of CRS '" + from + "'");
    }
  }
  ~Transform() {
    (proj_destroy)(pj_);
    (proj_context_destroy)(ctx_);
  }
  Transform(const Transform&) = delete;
  Transform& operator=(const Transform&) = delete;

  /// `note`: record the operation PROJ used for this point (proj_trans_get_last_used_operation
  /// clones the operation, a few ms with database look-ups: to_local notes the first point and
  /// the extremes of the points in x and y; PROJ chooses among operations by their areas of use,
  /// so a change of operation across the points shows at an extreme).
  std::pair<double, double> apply(double x, double y, const SourceLocation& where,
                                  PJ_DIRECTION dir = PJ_FWD, bool note = true) {
    PJ_COORD c = (proj_coord)(x, y, 0, 0);
    c = (proj_trans)(pj_, dir, c);
    if (!std::isfinite(c.xy.x) || !std::isfinite(c.xy.y) || c.xy.x == HUGE_VAL)
      throw InputError(where, "PROJ cannot transform the point (" + std::to_string(x) + ", " +
                                  std::to_string(y) + ") from '" + from_ + "' to '" + to_ + "'");
    if (note) note_operation(where);
    return {c.xy.x, c.xy.y};
  }
  const std::set<std::string>& used() const { return used_; }

 private:
  void note_operation(const SourceLocation& where) {
    PJ* op = (proj_trans_get_last_used_operation)(pj_);
    if (!op) return;
    std::string name = (proj_get_name)(op) ? (proj_get_name)(op) : "unnamed operation";
    const double acc = (proj_coordoperation_get_accuracy)(ctx_, op);
    (proj_destroy)(op);
    if (name.find("Ballpark") != std::string::npos || name.find("ballpark") != std::string::npos)
      throw InputError(where, "PROJ knows no datum transformation from CRS '" + from_ + "' to '" +
                                  to_ + "', only a ballpark one (\"" + name +
                                  "\": no datum shift, errors of 100 m and more); give the CRS "
                                  "with its datum (an EPSG code)");
    if (acc >= 0) {
      char buf[48];
      std::snprintf(buf, sizeof buf, " (accuracy %g m)", acc);
      name += buf;
    }
    used_.insert(name);
  }
  std::string from_, to_;
  PJ_CONTEXT* ctx_ = nullptr;
  PJ* pj_ = nullptr;
  std::set<std::string> used_;
};

std::string joined(const std::set<std::string>& s) {
  std::string out;
  for (const auto& x : s) out += (out.empty() ? "" : "; ") + x;
  return out;
}

}  // namespace

LocalFrame::LocalFrame(double lat, double lon) : origin_{lat, lon} {
  if (!(std::abs(lat) < 85) || !(std::abs(lon) <= 360))
    throw InputError("frame origin latitude/longitude out of range: " + std::to_string(lat) + ", " +
                     std::to_string(lon));
}

std::string LocalFrame::proj_string() const {
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "+proj=tmerc +lat_0=%.10f +lon_0=%.10f +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m "
                "+no_defs +type=crs",
                origin_.lat, origin_.lon);
  return buf;
}

std::string LocalFrame::to_local(const std::string& crs, const std::vector<double>& x,
                                 const std::vector<double>& y, std::vector<double>& north,
                                 std::vector<double>& east, const SourceLocation& where) const {
  Transform to_wgs(crs, kWgs84, where);
  Transform to_frame(kWgs84, proj_string(), where);
  north.resize(x.size());
  east.resize(x.size());
  std::set<std::size_t> noted = {0};
  if (!x.empty()) {
    noted.insert(static_cast<std::size_t>(std::min_element(x.begin(), x.end()) - x.begin()));
    noted.insert(static_cast<std::size_t>(std::max_element(x.begin(), x.end()) - x.begin()));
    noted.insert(static_cast<std::size_t>(std::min_element(y.begin(), y.end()) - y.begin()));
    noted.insert(static_cast<std::size_t>(std::max_element(y.begin(), y.end()) - y.begin()));
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    const bool note = noted.count(i) > 0;
    const auto [lon, lat] = to_wgs.apply(x[i], y[i], where, PJ_FWD, note);
    const auto [e, n] = to_frame.apply(lon, lat, where, PJ_FWD, i == 0);
    north[i] = n;
    east[i] = e;
  }
  std::string ops = joined(to_wgs.used());
  if (ops.empty()) ops = "none";
  return crs + " -> WGS 84: " + ops + "; WGS 84 -> local frame: transverse Mercator at " +
         std::to_string(origin_.lat) + " N " + std::to_string(origin_.lon) + " E";
}

std::pair<double, double> LocalFrame::from_local(const std::string& crs, double north, double east,
                                                 const SourceLocation& where) const {
  Transform to_frame(kWgs84, proj_string(), where);
  Transform to_wgs(crs, kWgs84, where);
  const auto [lon, lat] = to_frame.apply(east, north, where, PJ_INV);
  return to_wgs.apply(lon, lat, where, PJ_INV);
}

void LocalFrame::from_local(const std::string& crs, const std::vector<double>& north,
                            const std::vector<double>& east, std::vector<double>& x,
                            std::vector<double>& y, const SourceLocation& where) const {
  Transform to_frame(kWgs84, proj_string(), where);
  Transform to_wgs(crs, kWgs84, where);
  x.resize(north.size());
  y.resize(north.size());
  for (std::size_t i = 0; i < north.size(); ++i) {
    const auto [lon, lat] = to_frame.apply(east[i], north[i], where, PJ_INV, false);
    std::tie(x[i], y[i]) = to_wgs.apply(lon, lat, where, PJ_INV, i == 0);  // (ballpark check)
  }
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
  Transform t(crs, kWgs84, where);
  const auto [lon, lat] = t.apply(mx, my, where);
  return {lat, lon};
}

}  // namespace ftsim
