#pragma once
// Current fields. The current is the velocity of the water over ground in the earth frame
// (north, east), in the direction the water flows TOWARDS (docs/conventions.md): a current
// "towards east" of 1 m/s is (0, 1).
#include <memory>
#include <string>

#include "ftsim/core/types.hpp"
#include "ftsim/environment/depth_field.hpp"
#include "ftsim/environment/series.hpp"

namespace ftsim {

struct CurrentQuery {
  Vec3 velocity = Vec3::Zero();  // (north, east, 0) m/s, flowing towards
  Vec3 dvdt = Vec3::Zero();      // local time derivative at a fixed point
  Mat3 gradient = Mat3::Zero();  // d velocity_i / d position_j (earth frame)
};

class CurrentField {
 public:
  virtual ~CurrentField() = default;
  virtual CurrentQuery at(double t, double x, double y) const = 0;
};

/// Steady, uniform.
class UniformCurrent : public CurrentField {
 public:
  UniformCurrent(double speed, double direction_to);
  CurrentQuery at(double, double, double) const override;

 private:
  Vec3 v_;
};

/// Uniform in space, varying in time (tidal): a series of (speed, direction_to); the velocity
/// COMPONENTS are interpolated linearly between samples (so a reversing tide passes through 0).
class SeriesCurrent : public CurrentField {
 public:
  /// series channels: 0 = north component, 1 = east component (m/s).
  explicit SeriesCurrent(TimeSeries components);
  CurrentQuery at(double t, double, double) const override;

 private:
  TimeSeries s_;
};

/// Spatial field from two grids of the north and east components (bilinear, with its
/// gradient), optionally scaled in time by a factor series (e.g. a tidal coefficient).
class GridCurrent : public CurrentField {
 public:
  GridCurrent(std::shared_ptr<const DepthGrid> north, std::shared_ptr<const DepthGrid> east,
              TimeSeries factor /* may be empty = 1 */);
  CurrentQuery at(double t, double x, double y) const override;

 private:
  std::shared_ptr<const DepthGrid> n_, e_;
  TimeSeries factor_;
};

}  // namespace ftsim
