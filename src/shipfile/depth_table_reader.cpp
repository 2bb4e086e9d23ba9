#include "ftsim/shipfile/depth_table_reader.hpp"

#include <algorithm>
#include <cmath>

#include "ftsim/core/text.hpp"
#include "ftsim/core/units.hpp"

namespace ftsim {

double parse_t_over_h(const io::XmlColumn& col, const io::XmlTable& t) {
  const auto eq = col.name.find('=');
  const SourceLocation where{t.file, col.line, "col '" + col.name + "'"};
  if (eq == std::string::npos || col.name.substr(0, eq) != "T/h")
    throw InputError(where, "depth column must be named T/h=<value>, found '" + col.name + "'");
  const double v = io::parse_real(col.name.substr(eq + 1), where);
  if (v < 0 || v >= 1) throw InputError(where, "T/h must be in [0, 1), found " + std::to_string(v));
  return v;
}

namespace {

math::Axis make_axis(std::vector<double> b, const std::string& name, bool periodic) {
  math::Axis a;
  a.name = name;
  a.breakpoints = std::move(b);
  if (periodic) {
    a.edge = math::EdgePolicy::Periodic;
    a.period = 2.0 * units::pi;
  } else {
    a.edge = math::EdgePolicy::Clamp;
  }
  return a;
}

/// Whether the last breakpoint of a periodic axis is the first one plus a period (the +180 row
/// duplicating -180): it is dropped, the axis wraps there.
bool wraps(const std::vector<double>& b) {
  return b.size() > 1 && b.back() - b.front() >= 2.0 * units::pi - 1e-9;
}

void check_equal(const io::XmlTable& t, std::size_t first, std::size_t last, std::size_t col) {
  const double a = t.number(first, t.cols[col].name, "-");
  const double b = t.number(last, t.cols[col].name, "-");
  if (std::abs(a - b) > 1e-9 * std::max(1.0, std::abs(a)))
    throw InputError(t.where(last), "value at +180 deg differs from -180 deg in column '" +
                                        t.cols[col].name + "' (periodic table must be continuous)");
}

/// The two-argument form: a full grid of (arg, arg2) rows, T/h columns from column 2 on.
DepthTable read_two_argument(const io::XmlTable& t, const std::string& name,
                             const DepthTableSpec& spec, const DepthTableArgument& second) {
  if (t.cols.size() < 3)
    throw InputError(t.where(), "needs the two argument columns and at least one T/h=... column");
  const std::vector<double> a1 = t.column(t.cols[0].name, spec.arg_si_unit, spec.arg_default_unit);
  const std::vector<double> a2 = t.column(t.cols[1].name, second.si_unit, second.default_unit);
  // Block length: rows until the first argument changes.
  std::size_t n2 = 1;
  while (n2 < a1.size() && a1[n2] == a1[0]) ++n2;
  if (n2 < 2 || a1.size() % n2 != 0 || a1.size() / n2 < 2)
    throw InputError(t.where(), "rows must form a full grid: each value of '" + t.cols[0].name +
                                    "' with the same " + std::to_string(n2) + " values of '" +
                                    t.cols[1].name + "' (at least 2 x 2)");
  const std::size_t n1 = a1.size() / n2;
  std::vector<double> ax1, ax2(a2.begin(), a2.begin() + static_cast<long>(n2));
  for (std::size_t i = 0; i < n1; ++i) {
    ax1.push_back(a1[i * n2]);
    for (std::size_t j = 0; j < n2; ++j) {
      const std::size_t r = i * n2 + j;
      if (a1[r] != a1[i * n2])
        throw InputError(t.where(r), "column '" + t.cols[0].name +
                                         "' changes within a block of the grid (expected " +
                                         std::to_string(n2) + " rows per value)");
      if (a2[r] != ax2[j])
        throw InputError(t.where(r), "column '" + t.cols[1].name +
                                         "' must repeat the same values in every block");
    }
  }
  const bool drop1 = spec.periodic && wraps(ax1), drop2 = second.periodic && wraps(ax2);
  std::vector<std::size_t> th_cols;
  math::Axis th;
  th.name = name + ":T/h";
  th.edge = math::EdgePolicy::Clamp;
  for (std::size_t c = 2; c < t.cols.size(); ++c)
    th.breakpoints.push_back(parse_t_over_h(t.cols[c], t));
  math::validate_axis(th, t.where());
  const std::size_t m1 = n1 - (drop1 ? 1 : 0), m2 = n2 - (drop2 ? 1 : 0);
  std::vector<math::Table2D> slices;
  for (std::size_t c = 2; c < t.cols.size(); ++c) {
    std::vector<std::vector<double>> v(m1, std::vector<double>(m2));
    for (std::size_t i = 0; i < n1; ++i)
      for (std::size_t j = 0; j < n2; ++j) {
        const std::size_t r = i * n2 + j;
        const double x = t.number(r, t.cols[c].name, "-");
        if (drop1 && i == n1 - 1) {
          check_equal(t, j, r, c);
          continue;
        }
        if (drop2 && j == n2 - 1) {
          check_equal(t, i * n2, r, c);
          continue;
        }
        v[i][j] = x;
      }
    std::vector<double> b1(ax1.begin(), ax1.begin() + static_cast<long>(m1));
    std::vector<double> b2(ax2.begin(), ax2.begin() + static_cast<long>(m2));
    slices.emplace_back(make_axis(b1, name + ":" + t.cols[0].name, spec.periodic),
                        make_axis(b2, name + ":" + t.cols[1].name, second.periodic), std::move(v),
                        t.where());
  }
  return DepthTable(std::move(slices), std::move(th), second.name);
}

}  // namespace

DepthTable read_depth_table(const io::XmlSection& sec, const std::string& name,
                            const DepthTableSpec& spec, bool required) {
  const io::XmlTable* t = nullptr;
  for (const auto& tab : sec.tables)
    if (tab.name == name) t = &tab;
  if (!t) {
    if (required) throw InputError(sec.where(), "missing table '" + name + "'");
    return {};
  }
  if (t->cols.size() < 2)
    throw InputError(t->where(), "needs an argument column and at least one T/h=... column");
  if (t->rows() < 2) throw InputError(t->where(), "needs at least 2 rows");
  if (t->cols[1].name.rfind("T/h", 0) != 0) {
    // A second argument column.
    std::string allowed;
    for (const auto& s : spec.second) {
      if (text::lower(s.name) == text::lower(t->cols[1].name))
        return read_two_argument(*t, name, spec, s);
      allowed += (allowed.empty() ? "" : ", ") + s.name;
    }
    const SourceLocation where{t->file, t->cols[1].line, "col '" + t->cols[1].name + "'"};
    throw InputError(where,
                     "depth column must be named T/h=<value>" +
                         (allowed.empty() ? std::string()
                                          : " (or column 2 a second argument: " + allowed + ")") +
                         ", found '" + t->cols[1].name + "' in table '" + name + "'");
  }
  math::Axis arg = make_axis(t->column(t->cols[0].name, spec.arg_si_unit, spec.arg_default_unit),
                             name + ":" + t->cols[0].name, spec.periodic);
  // A row at +180 deg duplicates -180 deg: drop it (the periodic axis wraps there).
  if (spec.periodic && wraps(arg.breakpoints)) arg.breakpoints.pop_back();
  math::Axis th;
  th.name = name + ":T/h";
  th.edge = math::EdgePolicy::Clamp;
  for (std::size_t c = 1; c < t->cols.size(); ++c)
    th.breakpoints.push_back(parse_t_over_h(t->cols[c], *t));
  std::vector<std::vector<double>> v(arg.breakpoints.size(),
                                     std::vector<double>(th.breakpoints.size()));
  // Column by column (XmlTable::column: located and converted once); on any bad cell the
  // original row-by-row reading names the first one in row order.
  bool read = true;
  try {
    for (std::size_t c = 1; c < t->cols.size(); ++c) {
      const std::vector<double> col = t->column(t->cols[c].name, "-");
      for (std::size_t r = 0; r < arg.breakpoints.size(); ++r) v[r][c - 1] = col[r];
    }
  } catch (const InputError&) {
    read = false;
  }
  if (!read)
    for (std::size_t r = 0; r < arg.breakpoints.size(); ++r)
      for (std::size_t c = 1; c < t->cols.size(); ++c)
        v[r][c - 1] = t->number(r, t->cols[c].name, "-");
  if (spec.periodic && arg.breakpoints.size() + 1 == t->rows()) {
    // Check the dropped +180 row equals the -180 row (a table must be continuous there).
    for (std::size_t c = 1; c < t->cols.size(); ++c) check_equal(*t, 0, t->rows() - 1, c);
  }
  return DepthTable(math::Table2D(std::move(arg), std::move(th), std::move(v), t->where()));
}

}  // namespace ftsim
