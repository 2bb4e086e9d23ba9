#include "ftsim/model/depth_table.hpp"

#include <algorithm>
#include <cmath>

#include "ftsim/core/text.hpp"
#include "ftsim/core/units.hpp"

namespace ftsim {

DepthTable::DepthTable(std::vector<math::Table2D> slices, math::Axis t_over_h,
                       std::string second_name)
    : slices_(std::move(slices)), th_(std::move(t_over_h)), second_(std::move(second_name)) {}

double DepthTable::operator()(double arg, double arg2, double t_over_h) const {
  if (slices_.empty()) return table_.empty() ? 0.0 : table_(arg, t_over_h);
  const math::Bracket b = math::locate(th_, t_over_h);
  const double f0 = slices_[b.i](arg, arg2);
  if (b.frac == 0.0 || b.i + 1 >= slices_.size()) return f0;
  return f0 + b.frac * (slices_[b.i + 1](arg, arg2) - f0);
}

double DepthTable::max_t_over_h() const {
  if (!slices_.empty()) return th_.breakpoints.back();
  return table_.empty() || table_.y_axis().breakpoints.empty()
             ? std::numeric_limits<double>::infinity()
             : table_.y_axis().breakpoints.back();
}

}  // namespace ftsim
