#pragma once
// Coefficient tables given at several water depths (thesis 3.2.3: tables at h/T = 1.1, 1.2,
// 1.35, 2.0 and deep water), interpolated linearly in T/h (deep water = 0).
//
//   <table name="Y_beta">
//     <col name="beta" unit="deg"/> <col name="T/h=0"/> <col name="T/h=0.5"/> <col
//     name="T/h=0.909"/> <row>-180; 0; 0; 0</row> ...
//   </table>
//
// The first column is the argument (an angle over the four quadrants -> periodic axis, or any
// other quantity); every further column is named "T/h=<value>" with increasing values.
//
// A table may have a second argument (a column between the first and the T/h columns, named by
// the reader's DepthTableSpec::second, e.g. the propeller loading angle "eps" or the depth
// Froude number "Fn_h"): then the rows are a full grid, the first argument in blocks and the
// second increasing within each block, the same values in every block:
//   <col name="beta" unit="deg"/><col name="eps" unit="deg"/><col name="T/h=0"/>...
//   <row>-180; -180; ...</row> <row>-180; -170; ...</row> ... <row>-170; -180; ...</row> ...
// and the value is bilinear in the two arguments and linear in T/h.
#include <limits>
#include <string>
#include <vector>

#include "ftsim/math/table.hpp"

namespace ftsim {

/// A second argument a table may have (DepthTableSpec::second).
struct DepthTableArgument {
  std::string name;  // column name, e.g. "eps", "Fn_h"
  std::string si_unit = "-";
  std::string default_unit = "-";
  bool periodic = false;  // an angle over the full circle
};

struct DepthTableSpec {
  std::string arg_si_unit = "rad";  // SI unit of the argument column
  std::string arg_default_unit = "deg";
  bool periodic = true;                    // argument is an angle over the full circle
  std::vector<DepthTableArgument> second;  // second arguments the table may have (none: 1-arg)
};

/// A table f(arg, T/h) or f(arg, arg2, T/h). Empty (evaluates to 0) if not given.
class DepthTable {
 public:
  DepthTable() = default;
  explicit DepthTable(math::Table2D t) : table_(std::move(t)) {}
  /// A two-argument table: slices[j] = f(arg, arg2) at T/h = t_over_h.breakpoints[j].
  DepthTable(std::vector<math::Table2D> slices, math::Axis t_over_h, std::string second_name);

  /// One-argument table (a two-argument table is evaluated at arg2 = 0).
  double operator()(double arg, double t_over_h) const {
    if (!slices_.empty()) return (*this)(arg, 0.0, t_over_h);
    return table_.empty() ? 0.0 : table_(arg, t_over_h);
  }
  /// Two-argument table (a one-argument table ignores arg2).
  double operator()(double arg, double arg2, double t_over_h) const;
  bool empty() const { return table_.empty() && slices_.empty(); }
  /// Name of the second argument ("" for a one-argument table).
  const std::string& second() const { return second_; }
  /// The largest T/h the table gives (infinity for an empty table: it covers every depth).
  double max_t_over_h() const;
  /// The (arg, T/h) table of a one-argument table (empty for a two-argument one).
  const math::Table2D& table() const { return table_; }

 private:
  math::Table2D table_;
  std::vector<math::Table2D> slices_;
  math::Axis th_;
  std::string second_;
};

}  // namespace ftsim
