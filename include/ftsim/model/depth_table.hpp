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
#include <limits>
#include <string>

#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/math/table.hpp"

namespace ftsim {

struct DepthTableSpec {
  std::string arg_si_unit = "rad";  // SI unit of the argument column
  std::string arg_default_unit = "deg";
  bool periodic = true;  // argument is an angle over the full circle
};

/// A table f(arg, T/h). Empty (evaluates to 0) if not given.
class DepthTable {
 public:
  DepthTable() = default;
  explicit DepthTable(math::Table2D t) : table_(std::move(t)) {}
  double operator()(double arg, double t_over_h) const {
    return table_.empty() ? 0.0 : table_(arg, t_over_h);
  }
  bool empty() const { return table_.empty(); }
  /// The largest T/h the table gives (infinity for an empty table: it covers every depth).
  double max_t_over_h() const {
    return table_.empty() || table_.y_axis().breakpoints.empty()
               ? std::numeric_limits<double>::infinity()
               : table_.y_axis().breakpoints.back();
  }
  const math::Table2D& table() const { return table_; }

 private:
  math::Table2D table_;
};

/// Read a depth table from `sec` by name; missing -> empty table (if !required) or InputError.
DepthTable read_depth_table(const io::XmlSection& sec, const std::string& name,
                            const DepthTableSpec& spec = {}, bool required = false);

/// Parse the T/h value from a column name "T/h=0.833" (InputError naming the column if not).
double parse_t_over_h(const io::XmlColumn& col, const io::XmlTable& t);

}  // namespace ftsim
