#include "ftsim/environment/current_field.hpp"

#include <cmath>

namespace ftsim {

UniformCurrent::UniformCurrent(double speed, double direction_to)
    : v_(speed * std::cos(direction_to), speed * std::sin(direction_to), 0.0) {}

CurrentQuery UniformCurrent::at(double, double, double) const {
  CurrentQuery q;
  q.velocity = v_;
  return q;
}

SeriesCurrent::SeriesCurrent(TimeSeries components) : s_(std::move(components)) {
  if (s_.channels() != 2) throw InputError("current series needs north and east components");
}

CurrentQuery SeriesCurrent::at(double t, double, double) const {
  CurrentQuery q;
  q.velocity = Vec3(s_.value(t, 0), s_.value(t, 1), 0.0);
  q.dvdt = Vec3(s_.rate(t, 0), s_.rate(t, 1), 0.0);
  return q;
}

GridCurrent::GridCurrent(std::shared_ptr<const DepthGrid> north,
                         std::shared_ptr<const DepthGrid> east, TimeSeries factor)
    : n_(std::move(north)), e_(std::move(east)), factor_(std::move(factor)) {}

CurrentQuery GridCurrent::at(double t, double x, double y) const {
  CurrentQuery q;
  double nx = 0, ny = 0, ex = 0, ey = 0;
  const BedQuery qn = n_->value_gradient(x, y, nx, ny);
  const BedQuery qe = e_->value_gradient(x, y, ex, ey);
  if (!qn.inside || !qe.inside) return q;  // no current outside its grid
  const double f = factor_.empty() ? 1.0 : factor_.value(t);
  const double fdot = factor_.empty() ? 0.0 : factor_.rate(t);
  q.velocity = Vec3(f * qn.depth, f * qe.depth, 0.0);
  q.dvdt = Vec3(fdot * qn.depth, fdot * qe.depth, 0.0);
  q.gradient << f * nx, f * ny, 0, f * ex, f * ey, 0, 0, 0, 0;
  return q;
}

}  // namespace ftsim
