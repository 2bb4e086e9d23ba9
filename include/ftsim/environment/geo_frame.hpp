#pragma once
// Coordinate reference systems (through PROJ) and ftsim's local metric frame.
//
// Inside ftsim every position is in a local frame: x NORTH, y EAST (m), the northing and easting
// of a transverse Mercator projection of WGS 84 (EPSG:4326; scale 1) centred on an origin given as
// latitude/longitude; scale error < 1e-4 within 90 km of the origin. Files give coordinates in
// their own CRS: "EPSG:4326" (lon/lat, degrees; PROJ's traditional GIS order lon first is used
// throughout, so x = longitude, y = latitude), or a projected CRS such as "EPSG:28992" (RD New)
// or "EPSG:32611" (UTM 11N), whose x is EASTING and y NORTHING. The frame swaps them: ftsim x =
// northing, y = easting.
//
// A file's coordinates reach the frame in two steps, both by PROJ: (1) file CRS -> WGS 84
// (EPSG:4326) with proj_create_crs_to_crs, i.e. PROJ's best available operation for the area
// (the datum shift, e.g. "Amersfoort to WGS 84 (4)" for RD New, "OSGB36 to WGS 84 (6)" for the
// British National Grid; a grid-based one where PROJ has the grid installed), and (2) the frame's
// transverse Mercator on WGS 84 (a conversion, no datum change). The operations actually used are
// named (LocalFrame::to_local's return value, `ftsim mesh`, summary.json). A CRS PROJ cannot
// resolve is an InputError naming it; a CRS PROJ can only relate to WGS 84 by a "ballpark"
// transformation (no datum shift, errors of 100 m and more) is refused too (docs/bad_inputs.md).
// docs/environment.md ("Meshes").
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
  /// The PROJ string of the frame's projection (a CRS on the WGS 84 datum).
  std::string proj_string() const;
  /// Transform points given in `crs` (x, y in PROJ's GIS order: lon/lat or easting/northing) to
  /// the local frame: returns (north, east) per point, and the names of the PROJ operations used
  /// ("; "-separated, each with its accuracy when PROJ states one). InputError at `where` for a
  /// CRS PROJ cannot resolve (its code in the message), a ballpark-only CRS, or a point PROJ
  /// cannot transform.
  std::string to_local(const std::string& crs, const std::vector<double>& x,
                       const std::vector<double>& y, std::vector<double>& north,
                       std::vector<double>& east, const SourceLocation& where) const;
  /// From the local frame (north, east) to `crs` (GIS order).
  std::pair<double, double> from_local(const std::string& crs, double north, double east,
                                       const SourceLocation& where = {}) const;
  /// Many points from the local frame to `crs` (GIS order), one PROJ transformation for all.
  void from_local(const std::string& crs, const std::vector<double>& north,
                  const std::vector<double>& east, std::vector<double>& x, std::vector<double>& y,
                  const SourceLocation& where = {}) const;

 private:
  GeoPoint origin_;
};

/// Mean longitude/latitude (WGS 84) of points given in `crs` (for a default frame origin).
GeoPoint centroid_lonlat(const std::string& crs, const std::vector<double>& x,
                         const std::vector<double>& y, const SourceLocation& where);

}  // namespace ftsim
