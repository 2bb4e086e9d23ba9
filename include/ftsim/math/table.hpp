#pragma once
// 1-D and 2-D lookup tables with linear interpolation, validated at construction
// (strictly increasing breakpoints, finite values, matching sizes) and an explicit edge policy.
// Periodic axes cover the four quadrants of the hydrodynamic angles (period 2 pi).
#include <cstdint>
#include <string>
#include <vector>

#include "ftsim/core/error.hpp"

namespace ftsim::math {

enum class EdgePolicy {
  Clamp,        // hold the end value outside the breakpoints
  Extrapolate,  // extend the end segments linearly
  Error,        // outside the breakpoints is a SimulationError
  Periodic,     // axis is periodic with the given period (first..first+period)
};

struct Axis {
  std::vector<double> breakpoints;
  EdgePolicy edge = EdgePolicy::Clamp;
  double period = 0.0;  // only for Periodic
  std::string name;     // for messages
};

/// Throws InputError (naming `where`) if the axis is not strictly increasing and finite, or a
/// periodic axis does not fit in one period.
void validate_axis(const Axis& axis, const SourceLocation& where);

/// Locate x on an axis: index i of the segment [b_i, b_{i+1}] and the fraction in it.
struct Bracket {
  std::size_t i = 0;
  double frac = 0.0;
};
Bracket locate(const Axis& axis, double x);

/// What a table precomputes about an axis to locate arguments fast: on a uniform axis the
/// segment comes from one multiplication, on any other from a table of uniform buckets (the
/// segment at each bucket's start); either way it is then checked against the neighbouring
/// breakpoints, so the bracket is exactly the one of the binary search.
struct AxisIndex {
  bool uniform = false;
  double b0 = 0, inv_step = 0;        // uniform: the breakpoint spacing; else the bucket width
  std::vector<std::uint32_t> bucket;  // non-uniform: segment at the start of each bucket
  static AxisIndex of(const Axis& axis);
};
/// locate() with the precomputed index; the same bracket, bit for bit.
Bracket locate(const Axis& axis, const AxisIndex& index, double x);

/// Same breakpoints, edge policy and period: a bracket located on one serves the other.
bool same_axis(const Axis& a, const Axis& b);

class Table1D {
 public:
  Table1D() = default;
  Table1D(Axis axis, std::vector<double> values, const SourceLocation& where = {});
  double operator()(double x) const;
  Bracket bracket(double x) const;    // locate x on the axis
  double at(const Bracket& b) const;  // value at a bracket located on this (or an equal) axis
  const Axis& axis() const { return axis_; }
  const AxisIndex& index() const { return index_; }
  const std::vector<double>& values() const { return values_; }
  bool empty() const { return values_.empty(); }

 private:
  Axis axis_;
  AxisIndex index_;
  std::vector<double> values_;
};

/// values[i][j] at (x_i, y_j).
class Table2D {
 public:
  Table2D() = default;
  Table2D(Axis x, Axis y, std::vector<std::vector<double>> values,
          const SourceLocation& where = {});
  double operator()(double x, double y) const;
  /// Locate once, evaluate many: brackets on the x / y axis, and the value at given brackets
  /// (located on this table's axes or on equal ones, see same_axis); at(bracket_x(x),
  /// bracket_y(y)) == operator()(x, y) exactly.
  Bracket bracket_x(double x) const;
  Bracket bracket_y(double y) const;
  double at(const Bracket& bx, const Bracket& by) const {
    // The next index along each axis: i + 1, or 0 past the last breakpoint (a periodic axis's
    // wrap segment, or a single-breakpoint axis); locate() gives i <= n - 2 otherwise.
    const std::size_t i1 = bx.i + 1 == nx_ ? 0 : bx.i + 1;
    const std::size_t j1 = by.i + 1 == ny_ ? 0 : by.i + 1;
    const double* r0 = flat_.data() + bx.i * ny_;
    const double* r1 = flat_.data() + i1 * ny_;
    const double v00 = r0[by.i], v01 = r0[j1];
    const double v10 = r1[by.i], v11 = r1[j1];
    const double a = v00 + by.frac * (v01 - v00);
    const double b = v10 + by.frac * (v11 - v10);
    return a + bx.frac * (b - a);
  }
  const Axis& x_axis() const { return x_; }
  const AxisIndex& x_index() const { return ix_; }
  const AxisIndex& y_index() const { return iy_; }
  const Axis& y_axis() const { return y_; }
  const std::vector<std::vector<double>>& values() const { return values_; }
  bool empty() const { return values_.empty(); }

 private:
  Axis x_, y_;
  AxisIndex ix_, iy_;
  std::vector<std::vector<double>> values_;
  std::vector<double> flat_;  // values_ row by row (at() reads it)
  std::size_t nx_ = 0, ny_ = 0;
};

}  // namespace ftsim::math
