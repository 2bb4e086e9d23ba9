#pragma once
// A water-level field in space and absolute time (UTC seconds since 1970): from a mesh's time
// axis (MeshWaterLevel, mesh_fields.hpp) or a tide gauge with a lag along the route
// (GaugeWaterLevel, tide_gauge.hpp).
namespace ftsim {

struct LevelQuery {
  bool inside = true;  // false: the point is outside the field's mesh
  double level = 0;    // m above the depth datum
};

class WaterLevelField {
 public:
  virtual ~WaterLevelField() = default;
  /// SimulationError when t_abs lies outside the field's record.
  virtual LevelQuery at(double t_abs, double x, double y) const = 0;
};

}  // namespace ftsim
