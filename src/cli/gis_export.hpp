#pragma once
// GIS layers of a run or study folder (ftsim export, ftsim study --report; docs/gis.md), written
// by GDAL/OGR: GeoJSON (RFC 7946, WGS 84 lon/lat, one file per layer) and a GeoPackage holding
// every layer twice, in the waterway's CRS and in WGS 84 (EPSG:4326, "<layer>_wgs84").
#include <string>
#include <vector>

#include "output_model.hpp"

namespace ftsim::cli {

struct GisFormats {
  bool geojson = true, gpkg = true;
};

/// Write the layers of `m` into the existing folder `dir` (files named by the layers; the
/// GeoPackage `<name>.gpkg` with name a safe file name of m.name). Returns the files written (names
/// inside `dir`). InputError if `m` has no geographic CRS (a local frame only: its coordinates
/// cannot be placed on the earth); OutputError if GDAL cannot write.
std::vector<std::string> write_gis(const OutputsModel& m, const std::string& dir,
                                   const GisFormats& f);

/// Why `m` cannot be exported ("" if it can): no geographic CRS.
std::string gis_problem(const OutputsModel& m);

}  // namespace ftsim::cli
