#pragma once
// The environment fields a mesh gives: bathymetry (DepthField), water level (WaterLevelField) and
// the depth-averaged current (CurrentField), all linear on the mesh's triangles and in time
// between frames. They share one MeshData read-only. A point outside the mesh (or on a dry / no
// data cell) is `inside = false` (the run's outside_domain event), never NaN.
#include <memory>
#include <string>

#include "ftsim/environment/current_field.hpp"
#include "ftsim/environment/depth_field.hpp"
#include "ftsim/environment/mesh_data.hpp"
#include "ftsim/environment/water_level.hpp"

namespace ftsim {

/// The message of a level or current asked of undated frames (MeshData::undated).
std::string undated_message();

class MeshBathymetry : public DepthField {
 public:
  explicit MeshBathymetry(std::shared_ptr<const MeshData> d);
  /// Outside: inside = false and depth 0 (the bed at the datum).
  BedQuery bed(double x, double y) const override;
  const MeshData& data() const { return *d_; }
  const std::shared_ptr<const MeshData>& shared_data() const { return d_; }

 private:
  std::shared_ptr<const MeshData> d_;
};

class MeshWaterLevel : public WaterLevelField {
 public:
  explicit MeshWaterLevel(std::shared_ptr<const MeshData> d);
  LevelQuery at(double t_abs, double x, double y) const override;
  const MeshData& data() const { return *d_; }

 private:
  std::shared_ptr<const MeshData> d_;
};

/// Current from the mesh frames; `epoch` = absolute time (UTC s) of simulation time 0. Outside
/// the mesh: no current (zero; the bathymetry reports the domain).
class MeshCurrent : public CurrentField {
 public:
  MeshCurrent(std::shared_ptr<const MeshData> d, double epoch);
  CurrentQuery at(double t, double x, double y) const override;
  const MeshData& data() const { return *d_; }

 private:
  std::shared_ptr<const MeshData> d_;
  double epoch_;
};

}  // namespace ftsim
