#pragma once
// Survey rasters read through GDAL (GeoTIFF, BAG, NetCDF-CF grids, ESRI grids, ... any raster
// driver of the installed libgdal): `<bathymetry type="raster" file="survey.tif">`
// (docs/environment.md, "Rasters"). The raster's cells are given in its CRS; ftsim works in its
// local frame (environment/geo_frame.hpp), which is not aligned with a projected CRS's grid
// (meridian convergence, scale) and not metric in a geographic one. So the raster is resampled
// once, at load, onto a regular local grid (a DepthGrid) whose cell is the raster's finest pixel
// spacing in metres: each node is taken back to the raster's CRS by PROJ (the same datum-aware
// operation as meshes) and the bed is bilinear between the four pixel centres around it. A bed
// that is linear in the raster's coordinates is therefore reproduced exactly (the test's
// oracle); elsewhere the resampling adds at most the bilinear error of one pixel. NODATA pixels
// are land (depth 0), as in an ESRI grid; nodes outside the raster's footprint are land too, and
// the grid's rectangle is the footprint's bounding box in the local frame.
//
// With crs="local" the raster's x, y are local metres (x east, y north, less origin_east /
// origin_north), as an ESRI grid's: a north-up raster with square pixels then maps node for node
// onto its pixel centres (no resampling).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ftsim/core/error.hpp"
#include "ftsim/environment/depth_field.hpp"
#include "ftsim/environment/geo_frame.hpp"

namespace ftsim {

struct RasterReadOptions {
  std::string crs;                 // "" = the raster's own; "local"; or any CRS PROJ resolves
  int band = 1;                    // 1-based
  bool elevation = false;          // the band holds bed elevations (negative below datum): negate
  std::optional<GeoPoint> origin;  // the local frame's origin; default the raster's centre
  double origin_north = 0.0, origin_east = 0.0;  // crs="local": subtracted from y, x
};

/// A raster resampled onto the local frame, with what the summary reports about it.
class RasterGrid : public DepthGrid {
 public:
  RasterGrid(DepthGrid grid, std::string file, std::string driver, std::string crs,
             std::string crs_operation, LocalFrame frame);
  const std::string& file() const { return file_; }
  const std::string& driver() const { return driver_; }  // GDAL's short name, e.g. "GTiff"
  const std::string& crs() const { return crs_; }        // "EPSG:28992", a WKT, or "local"
  const std::string& crs_operation() const { return crs_operation_; }
  const LocalFrame& frame() const { return frame_; }
  bool geographic() const { return crs_ != "local"; }

 private:
  std::string file_, driver_, crs_, crs_operation_;
  LocalFrame frame_;
};

/// Read band `opt.band` of the raster `path` through GDAL and resample it onto the local frame.
/// InputError (at `where`, naming the file): GDAL missing or unable to open the file as a
/// raster, no such band, a rotated geotransform that is singular, no CRS in the file and none
/// given, a CRS PROJ cannot resolve, more than 1e8 pixels or resampled nodes, no finite value.
std::shared_ptr<const RasterGrid> load_raster(const std::string& path, const RasterReadOptions& opt,
                                              const SourceLocation& where = {});

}  // namespace ftsim
