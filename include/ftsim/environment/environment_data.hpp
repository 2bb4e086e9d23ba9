#pragma once
// Where make_environment() gets the file-backed parts of an environment: meshes, ESRI grids,
// GDAL rasters, gridded point sets and tide-gauge records. FileEnvironmentData reads each file
// whenever it is asked (a one-off run); scenario/resources.hpp keeps one copy of each for a whole
// program (a study's 78 cases share one mesh, one gauge record, one ship), keyed by canonical path
// and read options. Everything handed out is immutable and shared read-only by the runs.
#include <memory>
#include <string>

#include "ftsim/environment/depth_field.hpp"
#include "ftsim/environment/mesh_data.hpp"
#include "ftsim/environment/raster_grid.hpp"
#include "ftsim/environment/tide_gauge.hpp"

namespace ftsim {

class EnvironmentData {
 public:
  virtual ~EnvironmentData() = default;
  virtual std::shared_ptr<const MeshData> mesh(const std::string& path,
                                               const MeshReadOptions& opt) = 0;
  /// An ESRI ASCII grid (depth_field.hpp load_esri_ascii).
  virtual std::shared_ptr<const DepthGrid> esri_grid(const std::string& path,
                                                     const GridReadOptions& opt) = 0;
  /// A GDAL raster resampled onto the local frame (raster_grid.hpp load_raster).
  virtual std::shared_ptr<const RasterGrid> raster(const std::string& path,
                                                   const RasterReadOptions& opt,
                                                   const SourceLocation& where) = 0;
  /// Scattered "x y depth" points gridded by inverse distance (depth_field.hpp load_xyz_points).
  virtual std::shared_ptr<const DepthGrid> xyz_points(const std::string& path, double cell,
                                                      double radius) = 0;
  virtual std::shared_ptr<const GaugeRecord> gauge(const std::string& path) = 0;
};

/// Reads the file on every call: nothing is shared between calls.
class FileEnvironmentData final : public EnvironmentData {
 public:
  std::shared_ptr<const MeshData> mesh(const std::string& path,
                                       const MeshReadOptions& opt) override;
  std::shared_ptr<const DepthGrid> esri_grid(const std::string& path,
                                             const GridReadOptions& opt) override;
  std::shared_ptr<const RasterGrid> raster(const std::string& path, const RasterReadOptions& opt,
                                           const SourceLocation& where) override;
  std::shared_ptr<const DepthGrid> xyz_points(const std::string& path, double cell,
                                              double radius) override;
  std::shared_ptr<const GaugeRecord> gauge(const std::string& path) override;
};

}  // namespace ftsim
