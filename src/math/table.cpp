#include "ftsim/math/table.hpp"

#include <algorithm>
#include <cmath>

namespace ftsim::math {

void validate_axis(const Axis& a, const SourceLocation& where) {
  const std::string nm = a.name.empty() ? std::string("axis") : "axis '" + a.name + "'";
  if (a.breakpoints.empty()) throw InputError(where, nm + " has no breakpoints");
  if (a.breakpoints.size() < 2 && a.edge != EdgePolicy::Clamp)
    throw InputError(where, nm + " needs at least 2 breakpoints");
  for (std::size_t i = 0; i < a.breakpoints.size(); ++i) {
    if (!std::isfinite(a.breakpoints[i]))
      throw InputError(where, nm + " breakpoint " + std::to_string(i + 1) + " is not finite");
    if (i > 0 && !(a.breakpoints[i] > a.breakpoints[i - 1]))
      throw InputError(where, nm + " breakpoints not strictly increasing at " +
                                  std::to_string(i + 1) + " (" +
                                  std::to_string(a.breakpoints[i - 1]) + " then " +
                                  std::to_string(a.breakpoints[i]) + ")");
  }
  if (a.edge == EdgePolicy::Periodic) {
    if (!(a.period > 0)) throw InputError(where, nm + " is periodic with no positive period");
    if (a.breakpoints.back() - a.breakpoints.front() > a.period * (1 + 1e-12))
      throw InputError(where, nm + " spans more than one period");
  }
}

Bracket locate(const Axis& a, double x) { return locate(a, AxisIndex{}, x); }

AxisIndex AxisIndex::of(const Axis& a) {
  AxisIndex ix;
  const auto& b = a.breakpoints;
  if (b.size() < 3) return ix;
  const double h = (b.back() - b.front()) / static_cast<double>(b.size() - 1);
  bool uniform = true;
  for (std::size_t i = 1; i < b.size() && uniform; ++i)
    uniform = !(std::abs((b[i] - b[i - 1]) - h) > 1e-9 * h);
  ix.b0 = b.front();
  if (uniform) {
    ix.uniform = true;
    ix.inv_step = 1.0 / h;
    return ix;
  }
  // Four buckets per segment on average: the bucket's start segment, then a step or two.
  const std::size_t m = std::min<std::size_t>(4 * (b.size() - 1), 4096);
  const double w = (b.back() - b.front()) / static_cast<double>(m);
  ix.inv_step = 1.0 / w;
  ix.bucket.resize(m);
  std::size_t i = 0;
  for (std::size_t j = 0; j < m; ++j) {
    const double start = b.front() + static_cast<double>(j) * w;
    while (i + 2 < b.size() && b[i + 1] <= start) ++i;
    ix.bucket[j] = static_cast<std::uint32_t>(i);
  }
  return ix;
}

bool same_axis(const Axis& a, const Axis& b) {
  return a.breakpoints == b.breakpoints && a.edge == b.edge && a.period == b.period;
}

Bracket locate(const Axis& a, const AxisIndex& ix, double x) {
  const auto& b = a.breakpoints;
  const std::size_t n = b.size();
  if (n == 1) return {0, 0.0};
  if (a.edge == EdgePolicy::Periodic) {
    // Map into [b0, b0 + period); the wrap segment joins the last breakpoint to b0 + period.
    // (fmod is exact, and the identity inside the first period: skip it there.)
    const double d = x - b.front();
    double xp = b.front() + (d >= 0 && d < a.period ? d : std::fmod(d, a.period));
    if (xp < b.front()) xp += a.period;
    if (xp >= b.back()) {
      const double span = b.front() + a.period - b.back();
      if (span <= 1e-15) return {n - 1, 0.0};
      return {n - 1, (xp - b.back()) / span};  // segment n-1 wraps to index 0
    }
    x = xp;
  } else if (x < b.front() || x > b.back()) {
    if (a.edge == EdgePolicy::Error)
      throw SimulationError("table " + (a.name.empty() ? std::string("axis") : a.name) +
                            ": value " + std::to_string(x) + " outside [" +
                            std::to_string(b.front()) + ", " + std::to_string(b.back()) + "]");
    if (a.edge == EdgePolicy::Clamp) return x < b.front() ? Bracket{0, 0.0} : Bracket{n - 2, 1.0};
    // Extrapolate
    if (x < b.front()) return {0, (x - b[0]) / (b[1] - b[0])};
    return {n - 2, (x - b[n - 2]) / (b[n - 1] - b[n - 2])};
  }
  std::size_t i;
  if ((ix.uniform || !ix.bucket.empty()) && x >= b.front() && x <= b.back()) {
    // Guess from the uniform spacing (or the segment at the start of x's bucket), then settle
    // on the binary search's segment: the last breakpoint <= x (the segment n-2 at the upper
    // end).
    const double g = (x - ix.b0) * ix.inv_step;
    const auto k = static_cast<std::size_t>(g > 0 ? g : 0);
    i = ix.uniform ? std::min(k, n - 2) : ix.bucket[std::min(k, ix.bucket.size() - 1)];
    while (i > 0 && b[i] > x) --i;
    while (i + 2 < n && b[i + 1] <= x) ++i;
  } else {
    auto it = std::upper_bound(b.begin(), b.end(), x);
    i = static_cast<std::size_t>(it - b.begin());
    i = i == 0 ? 0 : std::min(i - 1, n - 2);
  }
  return {i, (x - b[i]) / (b[i + 1] - b[i])};
}

namespace {
// Next index along an axis (wraps for a periodic axis).
std::size_t next(const Axis& a, std::size_t i) {
  return (a.edge == EdgePolicy::Periodic && i + 1 == a.breakpoints.size()) ? 0 : i + 1;
}
}  // namespace

Table1D::Table1D(Axis axis, std::vector<double> values, const SourceLocation& where)
    : axis_(std::move(axis)), values_(std::move(values)) {
  validate_axis(axis_, where);
  index_ = AxisIndex::of(axis_);
  if (values_.size() != axis_.breakpoints.size())
    throw InputError(where, "table has " + std::to_string(values_.size()) + " values for " +
                                std::to_string(axis_.breakpoints.size()) + " breakpoints");
  for (std::size_t i = 0; i < values_.size(); ++i)
    if (!std::isfinite(values_[i]))
      throw InputError(where, "table value " + std::to_string(i + 1) + " is not finite");
}

double Table1D::operator()(double x) const {
  if (values_.size() == 1) return values_[0];
  return at(locate(axis_, index_, x));
}

Bracket Table1D::bracket(double x) const {
  return values_.size() == 1 ? Bracket{} : locate(axis_, index_, x);
}

double Table1D::at(const Bracket& br) const {
  if (values_.size() == 1) return values_[0];
  const double v0 = values_[br.i], v1 = values_[next(axis_, br.i)];
  return v0 + br.frac * (v1 - v0);
}

Table2D::Table2D(Axis x, Axis y, std::vector<std::vector<double>> values,
                 const SourceLocation& where)
    : x_(std::move(x)), y_(std::move(y)), values_(std::move(values)) {
  validate_axis(x_, where);
  validate_axis(y_, where);
  ix_ = AxisIndex::of(x_);
  iy_ = AxisIndex::of(y_);
  if (values_.size() != x_.breakpoints.size())
    throw InputError(where, "table has " + std::to_string(values_.size()) + " rows for " +
                                std::to_string(x_.breakpoints.size()) + " breakpoints of " +
                                (x_.name.empty() ? "x" : x_.name));
  for (std::size_t i = 0; i < values_.size(); ++i) {
    if (values_[i].size() != y_.breakpoints.size())
      throw InputError(where, "ragged table: row " + std::to_string(i + 1) + " has " +
                                  std::to_string(values_[i].size()) + " values, expected " +
                                  std::to_string(y_.breakpoints.size()));
    for (std::size_t j = 0; j < values_[i].size(); ++j)
      if (!std::isfinite(values_[i][j]))
        throw InputError(where, "table value (" + std::to_string(i + 1) + ", " +
                                    std::to_string(j + 1) + ") is not finite");
  }
  nx_ = x_.breakpoints.size();
  ny_ = y_.breakpoints.size();
  flat_.reserve(nx_ * ny_);
  for (const auto& row : values_) flat_.insert(flat_.end(), row.begin(), row.end());
}

double Table2D::operator()(double x, double y) const { return at(bracket_x(x), bracket_y(y)); }

Bracket Table2D::bracket_x(double x) const {
  return x_.breakpoints.size() == 1 ? Bracket{} : locate(x_, ix_, x);
}
Bracket Table2D::bracket_y(double y) const {
  return y_.breakpoints.size() == 1 ? Bracket{} : locate(y_, iy_, y);
}

}  // namespace ftsim::math
