#pragma once
// Coordinate reference systems (through PROJ) and ftsim's local metric frame.
//
// Inside ftsim every position is in a local frame: x NORTH, y EAST (m), the northing and easting
// of a transverse Mercator projection (WGS84 ellipsoid, scale 1) centred on an origin given as
// latitude/longitude; scale error < 1e-4 within 90 km of the origin. Files give coordinates in
// their own CRS: "EPSG:4326" (lon/lat, degrees; PROJ's traditional GIS order lon first is used
// throughout, so x = longitude, y = latitude), or a projected CRS such as "EPSG:28992" (RD New)
// or "EPSG:32611" (UTM 11N), whose x is EASTING and y NORTHING. The frame swaps them: ftsim x =
// northing, y = easting. docs/environment.md ("Meshes").
#include <string>
#include <utility>
#include <vector>

#include "ftsim/core/error.hpp"

namespace ftsim {

struct GeoPoint {
  double lat = 0, lon = 0;  // degrees
};

class LocalFrame {
 public:
  LocalFrame() = default;
  LocalFrame(double origin_lat_deg, double origin_lon_deg);
  GeoPoint origin() const { return origin_; }
  /// The PROJ string of the frame's projection.
  std::string proj_string() const;
  /// Transform points given in `crs` (x, y in PROJ's GIS order: lon/lat or easting/northing) to
  /// the local frame: returns (north, east) per point. InputError at `where` for an unknown CRS
  /// or a point PROJ cannot transform.
  void to_local(const std::string& crs, const std::vector<double>& x, const std::vector<double>& y,
                std::vector<double>& north, std::vector<double>& east,
                const SourceLocation& where) const;
  /// From the local frame (north, east) to `crs` (GIS order).
  std::pair<double, double> from_local(const std::string& crs, double north, double east,
                                       const SourceLocation& where = {}) const;

 private:
  GeoPoint origin_;
};

/// Mean longitude/latitude of points given in `crs` (for a default frame origin).
GeoPoint centroid_lonlat(const std::string& crs, const std::vector<double>& x,
                         const std::vector<double>& y, const SourceLocation& where);

}  // namespace ftsim
