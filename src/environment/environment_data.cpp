#include "ftsim/environment/environment_data.hpp"

namespace ftsim {

std::shared_ptr<const DepthGrid> FileEnvironmentData::esri_grid(const std::string& path,
                                                                const GridReadOptions& opt) {
  return load_esri_ascii(path, opt);
}
std::shared_ptr<const RasterGrid> FileEnvironmentData::raster(const std::string& path,
                                                              const RasterReadOptions& opt,
                                                              const SourceLocation& where) {
  return load_raster(path, opt, where);
}
std::shared_ptr<const DepthGrid> FileEnvironmentData::xyz_points(const std::string& path,
                                                                 double cell, double radius) {
  return load_xyz_points(path, cell, radius);
}
std::shared_ptr<const MeshData> FileEnvironmentData::mesh(const std::string& path,
                                                          const MeshReadOptions& opt) {
  return load_mesh(path, opt);
}
std::shared_ptr<const GaugeRecord> FileEnvironmentData::gauge(const std::string& path) {
  return std::make_shared<const GaugeRecord>(read_gauge(path));
}

}  // namespace ftsim
