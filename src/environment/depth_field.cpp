#include "ftsim/environment/depth_field.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "ftsim/core/input_file.hpp"
#include "ftsim/core/text.hpp"

namespace ftsim {

namespace {
// The largest grid a reader builds (8 bytes a node: 800 MB); a header or point set asking for
// more is an input error, not an allocation failure or an overflowing size.
constexpr double kMaxGridNodes = 1e8;
// A grid interpolated from scattered points costs a bucket and an inverse-distance search per
// node: 1e7 nodes (80 MB) is ~1 s; fuzz_grid found 3 points at 10 m cells spanning 3,300 km
// (1.5e7 nodes) taking 35-42 s and 0.7-0.9 GB under ASan and its coverage instrumentation.
constexpr double kMaxPointGridNodes = 1e7;
std::string count_text(double v) {  // "1.2e+130", "4500"
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

constexpr double kLand = -1.0e4;  // bed depth used for "no water here" in profiles

/// First offset o in [0, range] where f(o) < level (searched with `step`, refined by bisection);
/// infinity if none.
template <class F>
double first_below(const F& f, double level, double step, double range) {
  if (f(0.0) < level) return 0.0;
  double lo = 0.0;
  for (double o = step; o <= range + 1e-9 * range; o += step) {
    if (f(o) < level) {
      double hi = o;
      for (int it = 0; it < 40; ++it) {
        const double mid = 0.5 * (lo + hi);
        (f(mid) < level ? hi : lo) = mid;
      }
      return 0.5 * (lo + hi);
    }
    lo = o;
  }
  return std::numeric_limits<double>::infinity();
}

/// Whether first_below(f, a, ...) or first_below(f, b, ...) is finite: the same offsets (the same
/// accumulated o += step), stopping at the first one below either level.
template <class F>
bool any_below(const F& f, double a, double b, double step, double range) {
  if (const double d = f(0.0); d < a || d < b) return true;
  for (double o = step; o <= range + 1e-9 * range; o += step)
    if (const double d = f(o); d < a || d < b) return true;
  return false;
}

/// Keel-level line, toe and slope on one side given the bed depth f(o) at lateral offset o.
template <class F>
void side_banks(const F& f, double bed_threshold, double step, double range, double& line,
                double& toe, double& slope, double toe_fraction) {
  const double centre = f(0.0);
  const double toe_level = centre - toe_fraction * std::abs(centre);  // bed risen this much
  line = first_below(f, bed_threshold, step, range);
  toe = first_below(f, toe_level, step, range);
  slope = 0.0;
  if (std::isfinite(line) && std::isfinite(toe) && line > toe) {
    const double rise = f(toe) - f(line);
    slope = rise > 1e-9 ? (line - toe) / rise : 0.0;
  }
}
}  // namespace

// ---------------------------------------------------------------------------------------------
// Generic lateral profile and bank search by point queries.

/// Depth assumed beyond the edge of a field's data (see lateral_profile).
constexpr double kBeyondData = std::numeric_limits<double>::infinity();

void DepthField::lateral_profile(double x, double y, double heading, const double* offsets,
                                 std::size_t n, double* port, double* starboard) const {
  const double sx = -std::sin(heading), sy = std::cos(heading);  // starboard unit (north, east)
  for (std::size_t k = 0; k < n; ++k) {
    const double o = offsets[k];
    const BedQuery s = bed(x + o * sx, y + o * sy);
    const BedQuery p = bed(x - o * sx, y - o * sy);
    // Beyond the field's edge nothing is known: open water there, not a bank (leaving the field
    // is the run's outside_domain event). NODATA inside a grid is land.
    starboard[k] = s.inside ? s.depth : kBeyondData;
    port[k] = p.inside ? p.depth : kBeyondData;
  }
}

LateralBanks DepthField::banks(double x, double y, double heading, double bed_threshold,
                               double step, double range) const {
  LateralBanks b;
  const double sx = -std::sin(heading), sy = std::cos(heading);
  for (int side = 0; side < 2; ++side) {
    const double sgn = side == 0 ? 1.0 : -1.0;  // 0 = starboard, 1 = port
    auto depth_at = [&](double o) {
      const BedQuery q = bed(x + sgn * o * sx, y + sgn * o * sy);
      return q.inside ? q.depth : kBeyondData;
    };
    if (side == 0)
      side_banks(depth_at, bed_threshold, step, range, b.line_starboard, b.toe_starboard,
                 b.slope_starboard, 0.01);
    else
      side_banks(depth_at, bed_threshold, step, range, b.line_port, b.toe_port, b.slope_port, 0.01);
  }
  return b;
}

bool DepthField::bank_within(double x, double y, double heading, double bed_threshold, double step,
                             double range) const {
  const double sx = -std::sin(heading), sy = std::cos(heading);
  for (const double sgn : {1.0, -1.0}) {  // starboard, port: banks()'s order
    auto depth_at = [&](double o) {
      const BedQuery q = bed(x + sgn * o * sx, y + sgn * o * sy);
      return q.inside ? q.depth : kBeyondData;
    };
    // side_banks()'s two searches: the keel-level line and the toe (bed risen 1 % of the centre).
    const double centre = depth_at(0.0);
    if (any_below(depth_at, bed_threshold, centre - 0.01 * std::abs(centre), step, range))
      return true;
  }
  return false;
}

// ---------------------------------------------------------------------------------------------
// Regular grid.

DepthGrid::DepthGrid(double north0, double east0, double cell, std::size_t nrows, std::size_t ncols,
                     std::vector<double> depth, const SourceLocation& where)
    : north0_(north0),
      east0_(east0),
      cell_(cell),
      nrows_(nrows),
      ncols_(ncols),
      d_(std::move(depth)) {
  if (!(cell > 0) || !std::isfinite(cell))
    throw InputError(where, "cellsize must be positive and finite, found " + std::to_string(cell));
  if (nrows < 2 || ncols < 2)
    throw InputError(where, "a depth grid needs at least 2 x 2 nodes, found " +
                                std::to_string(nrows) + " x " + std::to_string(ncols));
  if (d_.size() != nrows * ncols)
    throw InputError(where, "grid holds " + std::to_string(d_.size()) + " values, expected " +
                                std::to_string(nrows * ncols));
  if (!std::isfinite(north0) || !std::isfinite(east0))
    throw InputError(where, "grid origin is not finite");
  for (double v : d_)
    if (!std::isfinite(v)) throw InputError(where, "grid value is not finite");
}

BedQuery DepthGrid::value_gradient(double x, double y, double& d_dx, double& d_dy) const {
  d_dx = d_dy = 0.0;
  double fi = (x - north0_) / cell_, fj = (y - east0_) / cell_;
  const double ni = static_cast<double>(nrows_ - 1), nj = static_cast<double>(ncols_ - 1);
  if (!(fi >= -0.5 && fi <= ni + 0.5 && fj >= -0.5 && fj <= nj + 0.5)) return {false, kLand};
  const bool clamp_i = fi < 0 || fi > ni, clamp_j = fj < 0 || fj > nj;
  fi = std::clamp(fi, 0.0, ni);
  fj = std::clamp(fj, 0.0, nj);
  const std::size_t i = std::min(static_cast<std::size_t>(fi), nrows_ - 2);
  const std::size_t j = std::min(static_cast<std::size_t>(fj), ncols_ - 2);
  const double a = fi - static_cast<double>(i), b = fj - static_cast<double>(j);
  const double v00 = d_[i * ncols_ + j], v01 = d_[i * ncols_ + j + 1];
  const double v10 = d_[(i + 1) * ncols_ + j], v11 = d_[(i + 1) * ncols_ + j + 1];
  const double v = (1 - a) * (1 - b) * v00 + (1 - a) * b * v01 + a * (1 - b) * v10 + a * b * v11;
  if (!clamp_i) d_dx = ((1 - b) * (v10 - v00) + b * (v11 - v01)) / cell_;
  if (!clamp_j) d_dy = ((1 - a) * (v01 - v00) + a * (v11 - v10)) / cell_;
  return {true, v};
}

BedQuery DepthGrid::bed(double x, double y) const {
  double gx, gy;
  return value_gradient(x, y, gx, gy);
}

namespace {

using text::lower;
double parse_number(const std::string& tok, const SourceLocation& where) {
  char* end = nullptr;
  const double v = std::strtod(tok.c_str(), &end);
  if (end == tok.c_str() || *end != '\0') throw InputError(where, "'" + tok + "' is not a number");
  if (!std::isfinite(v)) throw InputError(where, "value '" + tok + "' is not finite");
  return v;
}

std::string read_file(const std::string& path) { return paths::read_input_file(path); }

}  // namespace

std::unique_ptr<DepthGrid> parse_esri_ascii(const std::string& text, const std::string& name,
                                            const GridReadOptions& opt) {
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  double ncols = -1, nrows = -1, xll = NAN, yll = NAN, cell = NAN, nodata = NAN;
  bool centre_x = false, centre_y = false, have_nodata = false;
  // Header: "key value" lines until the first line starting with a number.
  std::vector<std::pair<int, std::string>> data_lines;
  while (std::getline(in, line)) {
    ++lineno;
    std::istringstream ls(line);
    std::string key;
    if (!(ls >> key)) continue;
    const bool numeric = std::isdigit(static_cast<unsigned char>(key[0])) || key[0] == '-' ||
                         key[0] == '+' || key[0] == '.';
    if (numeric || !data_lines.empty()) {
      data_lines.emplace_back(lineno, line);
      continue;
    }
    std::string val;
    if (!(ls >> val)) throw InputError({name, lineno, key}, "header field without a value");
    const SourceLocation at{name, lineno, key};
    const std::string k = lower(key);
    const double v = parse_number(val, at);
    if (k == "ncols")
      ncols = v;
    else if (k == "nrows")
      nrows = v;
    else if (k == "xllcorner")
      xll = v;
    else if (k == "xllcenter") {
      xll = v;
      centre_x = true;
    } else if (k == "yllcorner")
      yll = v;
    else if (k == "yllcenter") {
      yll = v;
      centre_y = true;
    } else if (k == "cellsize")
      cell = v;
    else if (k == "nodata_value") {
      nodata = v;
      have_nodata = true;
    } else
      throw InputError(at, "unknown ESRI ASCII grid header field '" + key + "'");
  }
  const SourceLocation hdr{name, 1, "header"};
  auto need = [&](bool ok, const std::string& field) {
    if (!ok) throw InputError({name, 0, field}, "ESRI ASCII grid header lacks " + field);
  };
  need(ncols >= 0, "ncols");
  need(nrows >= 0, "nrows");
  need(std::isfinite(xll), "xllcorner");
  need(std::isfinite(yll), "yllcorner");
  need(std::isfinite(cell), "cellsize");
  if (ncols != std::floor(ncols) || nrows != std::floor(nrows) || ncols < 2 || nrows < 2)
    throw InputError(hdr, "ncols and nrows must be whole numbers >= 2");
  if (!(cell > 0))
    throw InputError({name, 0, "cellsize"},
                     "cellsize must be positive, found " + std::to_string(cell));
  if (nrows * ncols > kMaxGridNodes)
    throw InputError(hdr, "a grid of " + count_text(nrows) + " x " + count_text(ncols) +
                              " nodes is beyond what ftsim reads (at most " +
                              count_text(kMaxGridNodes) + " nodes)");
  const auto nr = static_cast<std::size_t>(nrows), nc = static_cast<std::size_t>(ncols);
  if (data_lines.size() != nr)
    throw InputError({name, data_lines.empty() ? lineno : data_lines.back().first, "rows"},
                     "expected " + std::to_string(nr) + " data rows (nrows), found " +
                         std::to_string(data_lines.size()));
  std::vector<double> d(nr * nc);
  for (std::size_t r = 0; r < nr; ++r) {
    std::istringstream ls(data_lines[r].second);
    const SourceLocation at{name, data_lines[r].first, "row " + std::to_string(r + 1)};
    std::string tok;
    std::size_t c = 0;
    const std::size_t i = nr - 1 - r;  // first row is the northernmost
    while (ls >> tok) {
      if (c >= nc) throw InputError(at, "more than ncols = " + std::to_string(nc) + " values");
      double v = parse_number(tok, at);
      if (have_nodata && v == nodata)
        v = 0.0;  // land: bed at the datum
      else if (opt.elevation)
        v = -v;
      d[i * nc + c++] = v;
    }
    if (c != nc)
      throw InputError(
          at, "expected ncols = " + std::to_string(nc) + " values, found " + std::to_string(c));
  }
  const double east0 = (centre_x ? xll : xll + 0.5 * cell) - opt.origin_east;
  const double north0 = (centre_y ? yll : yll + 0.5 * cell) - opt.origin_north;
  return std::make_unique<DepthGrid>(north0, east0, cell, nr, nc, std::move(d), hdr);
}

std::unique_ptr<DepthGrid> load_esri_ascii(const std::string& path, const GridReadOptions& opt) {
  return parse_esri_ascii(read_file(path), path, opt);
}

std::unique_ptr<DepthGrid> grid_points(const std::vector<double>& x, const std::vector<double>& y,
                                       const std::vector<double>& depth, double cell, double radius,
                                       const SourceLocation& where) {
  if (x.size() < 3) throw InputError(where, "need at least 3 depth points");
  if (!(cell > 0)) throw InputError(where, "cell size must be positive");
  if (!(radius > 0)) throw InputError(where, "search radius must be positive");
  const auto [xmin, xmax] = std::minmax_element(x.begin(), x.end());
  const auto [ymin, ymax] = std::minmax_element(y.begin(), y.end());
  const double rows = std::floor((*xmax - *xmin) / cell) + 1,
               cols = std::floor((*ymax - *ymin) / cell) + 1;
  if (!(rows * cols <= kMaxPointGridNodes))  // (also a non-finite span)
    throw InputError(where, "the depth points span " + count_text(rows) + " x " + count_text(cols) +
                                " cells of " + count_text(cell) +
                                " m: beyond what ftsim grids (at most " +
                                count_text(kMaxPointGridNodes) + " nodes; a larger cell size?)");
  if (!(radius / cell <= 1e4))
    throw InputError(where, "search radius " + count_text(radius) +
                                " m is more than 10,000 cells of " + count_text(cell) + " m");
  const auto nr = static_cast<std::size_t>(rows), nc = static_cast<std::size_t>(cols);
  if (nr < 2 || nc < 2) throw InputError(where, "depth points span less than two cells");
  // Bucket the points by node cell so each node looks only at nearby buckets.
  const auto reach = static_cast<long>(std::ceil(radius / cell));
  std::vector<std::vector<std::size_t>> bucket(nr * nc);
  for (std::size_t k = 0; k < x.size(); ++k) {
    const auto i = std::min(nr - 1, static_cast<std::size_t>(std::lround((x[k] - *xmin) / cell)));
    const auto j = std::min(nc - 1, static_cast<std::size_t>(std::lround((y[k] - *ymin) / cell)));
    bucket[i * nc + j].push_back(k);
  }
  std::vector<double> d(nr * nc, 0.0);
  for (std::size_t i = 0; i < nr; ++i)
    for (std::size_t j = 0; j < nc; ++j) {
      const double px = *xmin + static_cast<double>(i) * cell;
      const double py = *ymin + static_cast<double>(j) * cell;
      double wsum = 0, vsum = 0;
      bool exact = false;
      for (long di = -reach; di <= reach && !exact; ++di)
        for (long dj = -reach; dj <= reach && !exact; ++dj) {
          const long ii = static_cast<long>(i) + di, jj = static_cast<long>(j) + dj;
          if (ii < 0 || jj < 0 || ii >= static_cast<long>(nr) || jj >= static_cast<long>(nc))
            continue;
          for (std::size_t k :
               bucket[static_cast<std::size_t>(ii) * nc + static_cast<std::size_t>(jj)]) {
            const double r2 = (x[k] - px) * (x[k] - px) + (y[k] - py) * (y[k] - py);
            if (r2 > radius * radius) continue;
            if (r2 < 1e-12) {
              vsum = depth[k];
              wsum = 1;
              exact = true;
              break;
            }
            wsum += 1.0 / r2;  // inverse distance, power 2
            vsum += depth[k] / r2;
          }
        }
      d[i * nc + j] = wsum > 0 ? vsum / wsum : 0.0;  // no point near: land (NODATA)
    }
  return std::make_unique<DepthGrid>(*xmin, *ymin, cell, nr, nc, std::move(d), where);
}

std::unique_ptr<DepthGrid> load_xyz_points(const std::string& path, double cell, double radius) {
  std::istringstream in(read_file(path));
  std::string line;
  int lineno = 0;
  std::vector<double> x, y, d;
  while (std::getline(in, line)) {
    ++lineno;
    if (auto h = line.find('#'); h != std::string::npos) line.resize(h);
    for (auto& c : line)
      if (c == ',' || c == ';' || c == '\t') c = ' ';
    std::istringstream ls(line);
    std::vector<std::string> tok;
    std::string t;
    while (ls >> t) tok.push_back(t);
    if (tok.empty()) continue;
    const SourceLocation at{path, lineno, "point"};
    if (tok.size() != 3)
      throw InputError(at, "expected 'x y depth', found " + std::to_string(tok.size()) + " fields");
    x.push_back(parse_number(tok[0], at));
    y.push_back(parse_number(tok[1], at));
    d.push_back(parse_number(tok[2], at));
  }
  return grid_points(x, y, d, cell, radius, {path, 0, "points"});
}

// ---------------------------------------------------------------------------------------------
// Canal section.

CanalSection::CanalSection(CanalSectionSpec spec, const SourceLocation& where)
    : s_(std::move(spec)) {
  if (s_.x.size() != s_.y.size() || s_.x.size() < 2)
    throw InputError(where, "canal centreline needs at least 2 points");
  for (std::size_t k = 0; k < s_.x.size(); ++k)
    if (!std::isfinite(s_.x[k]) || !std::isfinite(s_.y[k]))
      throw InputError(where, "canal centreline point " + std::to_string(k + 1) + " is not finite");
  if (s_.profile_e.empty()) {
    if (!(s_.bottom_width > 0) || !std::isfinite(s_.bottom_width))
      throw InputError(
          where, "canal bottom_width must be positive, found " + std::to_string(s_.bottom_width));
    if (!(s_.depth > 0) || !std::isfinite(s_.depth))
      throw InputError(where, "canal depth must be positive, found " + std::to_string(s_.depth));
    if (!(s_.slope_port >= 0) || !std::isfinite(s_.slope_port))
      throw InputError(where, "canal slope_port (run per rise) must be >= 0, found " +
                                  std::to_string(s_.slope_port));
    if (!(s_.slope_starboard >= 0) || !std::isfinite(s_.slope_starboard))
      throw InputError(where, "canal slope_starboard (run per rise) must be >= 0, found " +
                                  std::to_string(s_.slope_starboard));
    const double half = 0.5 * s_.bottom_width;
    pe_ = {-half - s_.slope_port * s_.depth, -half, half, half + s_.slope_starboard * s_.depth};
    pb_ = {0.0, s_.depth, s_.depth, 0.0};
  } else {
    pe_ = s_.profile_e;
    pb_ = s_.profile_bed;
    if (pe_.size() != pb_.size() || pe_.size() < 2)
      throw InputError(where, "canal profile needs at least 2 (offset, depth) points");
    for (std::size_t k = 0; k < pe_.size(); ++k) {
      if (!std::isfinite(pe_[k]) || !std::isfinite(pb_[k]))
        throw InputError(where, "canal profile point " + std::to_string(k + 1) + " is not finite");
      if (k > 0 && pe_[k] < pe_[k - 1])
        throw InputError(
            where, "canal profile offsets must not decrease (point " + std::to_string(k + 1) + ")");
      if (k > 1 && pe_[k] == pe_[k - 1] && pe_[k - 1] == pe_[k - 2])
        throw InputError(
            where, "three profile points at one offset (point " + std::to_string(k + 1) + ")");
    }
  }
  fairway_ = *std::max_element(pb_.begin(), pb_.end());
  if (!(fairway_ > 0)) throw InputError(where, "canal profile has no water (no depth > 0)");
  cum_.assign(s_.x.size(), 0.0);
  for (std::size_t k = 1; k < s_.x.size(); ++k) {
    const double l = std::hypot(s_.x[k] - s_.x[k - 1], s_.y[k] - s_.y[k - 1]);
    if (!(l > 0))
      throw InputError(where, "canal centreline points " + std::to_string(k) + " and " +
                                  std::to_string(k + 1) + " coincide");
    cum_[k] = cum_[k - 1] + l;
  }
  for (std::size_t k = 0; k + 1 < s_.x.size(); ++k) {
    Segment g;
    g.dx = s_.x[k + 1] - s_.x[k];
    g.dy = s_.y[k + 1] - s_.y[k];
    g.len = cum_[k + 1] - cum_[k];
    g.len2 = g.len * g.len;
    g.heading = std::atan2(g.dy, g.dx);
    seg_.push_back(g);
  }
  build_index();
}

void CanalSection::build_index() {
  const std::size_t nseg = s_.x.size() - 1;
  const auto [xmin, xmax] = std::minmax_element(s_.x.begin(), s_.x.end());
  const auto [ymin, ymax] = std::minmax_element(s_.y.begin(), s_.y.end());
  const double margin = std::max(2000.0, 0.05 * std::max(*xmax - *xmin, *ymax - *ymin));
  gx0_ = *xmin - margin;
  gy0_ = *ymin - margin;
  const double wx = *xmax - *xmin + 2 * margin, wy = *ymax - *ymin + 2 * margin;
  gcell_ = std::max(25.0, std::sqrt(wx * wy / 16384.0));
  gnx_ = static_cast<std::size_t>(std::ceil(wx / gcell_));
  gny_ = static_cast<std::size_t>(std::ceil(wy / gcell_));
  // Squared distances (the bound has slack for rounding, so the candidate lists are supersets
  // of the nearest segments as with the distances themselves) and each segment's bounding box
  // computed once: the index is built in a few milliseconds for ~16,000 cells.
  struct Seg {
    double x0, y0, dx, dy, inv_len2, bx0, bx1, by0, by1;
  };
  std::vector<Seg> segs(nseg);
  for (std::size_t k = 0; k < nseg; ++k) {
    const double dx = s_.x[k + 1] - s_.x[k], dy = s_.y[k + 1] - s_.y[k];
    segs[k] = {s_.x[k],
               s_.y[k],
               dx,
               dy,
               1.0 / (dx * dx + dy * dy),
               std::min(s_.x[k], s_.x[k + 1]),
               std::max(s_.x[k], s_.x[k + 1]),
               std::min(s_.y[k], s_.y[k + 1]),
               std::max(s_.y[k], s_.y[k + 1])};
  }
  auto seg_dist2 = [&](const Seg& g, double px, double py) {  // point-segment distance squared
    const double t = std::clamp(((px - g.x0) * g.dx + (py - g.y0) * g.dy) * g.inv_len2, 0.0, 1.0);
    const double ex = px - (g.x0 + t * g.dx), ey = py - (g.y0 + t * g.dy);
    return ex * ex + ey * ey;
  };
  gstart_.assign(1, 0);
  gseg_.clear();
  const double half_diag = 0.5 * std::sqrt(2.0) * gcell_;
  for (std::size_t i = 0; i < gnx_; ++i)
    for (std::size_t j = 0; j < gny_; ++j) {
      const double cx0 = gx0_ + static_cast<double>(i) * gcell_;
      const double cy0 = gy0_ + static_cast<double>(j) * gcell_;
      // Every point of the cell is within `bound` of some segment...
      double d2 = std::numeric_limits<double>::infinity();
      for (const Seg& g : segs)
        d2 = std::min(d2, seg_dist2(g, cx0 + 0.5 * gcell_, cy0 + 0.5 * gcell_));
      double bound = std::sqrt(d2) + half_diag;
      bound = bound * (1 + 1e-9) + 1e-6;  // (rounding)
      const double bound2 = bound * bound;
      // ...so only segments whose bounding box comes that close to the cell can be nearest.
      for (std::size_t k = 0; k < nseg; ++k) {
        const Seg& g = segs[k];
        const double ddx = std::max({0.0, g.bx0 - (cx0 + gcell_), cx0 - g.bx1});
        const double ddy = std::max({0.0, g.by0 - (cy0 + gcell_), cy0 - g.by1});
        if (ddx * ddx + ddy * ddy <= bound2) gseg_.push_back(static_cast<std::uint32_t>(k));
      }
      gstart_.push_back(static_cast<std::uint32_t>(gseg_.size()));
    }
}

CanalSection::Station CanalSection::project(double x, double y) const {
  Station best;
  double best_d2 = std::numeric_limits<double>::infinity();
  const std::size_t n = s_.x.size();
  std::size_t best_k = n;
  double best_tr = 0;
  // Candidate segments from the index (all of them off the grid), in index order.
  const double gi = std::floor((x - gx0_) / gcell_), gj = std::floor((y - gy0_) / gcell_);
  std::uint32_t c0 = 0, c1 = 0;
  const bool on_grid =
      gi >= 0 && gj >= 0 && gi < static_cast<double>(gnx_) && gj < static_cast<double>(gny_);
  if (on_grid) {
    const std::size_t c = static_cast<std::size_t>(gi) * gny_ + static_cast<std::size_t>(gj);
    c0 = gstart_[c];
    c1 = gstart_[c + 1];
  }
  const std::size_t count = on_grid ? c1 - c0 : n - 1;
  for (std::size_t m = 0; m < count; ++m) {
    const std::size_t k = on_grid ? gseg_[c0 + m] : m;
    const Segment& g = seg_[k];
    const double tr = ((x - s_.x[k]) * g.dx + (y - s_.y[k]) * g.dy) / g.len2;
    const double t = std::clamp(tr, 0.0, 1.0);
    const double px = s_.x[k] + t * g.dx, py = s_.y[k] + t * g.dy;
    const double d2 = (x - px) * (x - px) + (y - py) * (y - py);
    if (d2 < best_d2) {
      best_d2 = d2;
      best_k = k;
      best_tr = tr;
    }
  }
  if (best_k < n) {
    const std::size_t k = best_k;
    const Segment& g = seg_[k];
    best.along = cum_[k] + best_tr * g.len;
    // lateral offset, > 0 to starboard: starboard unit of the segment = (-dy, dx) / len
    best.lateral = ((x - s_.x[k]) * (-g.dy) + (y - s_.y[k]) * g.dx) / g.len;
    best.inside = !((k == 0 && best_tr < 0.0) || (k + 2 == n && best_tr > 1.0));
    best.heading = g.heading;
  }
  return best;
}

double CanalSection::bed_at_offset(double e) const {
  return bed_from(
      e, static_cast<std::size_t>(std::lower_bound(pe_.begin(), pe_.end(), e) - pe_.begin()));
}

double CanalSection::bed_from(double e, std::size_t k) const {
  const std::size_t n = pe_.size();
  auto extend = [&](std::size_t a, std::size_t b) {  // extend segment a-b linearly, or land
    if (pe_[b] == pe_[a]) return kLand;
    return std::max(kLand, pb_[a] + (e - pe_[a]) * (pb_[b] - pb_[a]) / (pe_[b] - pe_[a]));
  };
  if (e < pe_.front()) return extend(0, 1);
  if (e > pe_.back()) return extend(n - 2, n - 1);
  // k = first point with offset >= e (at a vertical step the deeper side wins at the step itself)
  if (k == 0) return pb_[0];
  if (pe_[k] == e) {
    double v = pb_[k];
    for (std::size_t j = k; j < n && pe_[j] == e; ++j) v = std::max(v, pb_[j]);
    return v;
  }
  if (pb_[k - 1] == pb_[k]) return pb_[k];  // a flat segment (the interpolation gives it exactly)
  const double f = (e - pe_[k - 1]) / (pe_[k] - pe_[k - 1]);
  return pb_[k - 1] + f * (pb_[k] - pb_[k - 1]);
}

void CanalSection::profile_at(double e, const double* offsets, std::size_t n, double* port,
                              double* starboard) const {
  const std::size_t m = pe_.size();
  const std::size_t k0 =
      static_cast<std::size_t>(std::lower_bound(pe_.begin(), pe_.end(), e) - pe_.begin());
  // Beyond an end of the profile the bed is the end segment extended (or land at a vertical
  // end); where it falls away outward, once it reaches land it stays land.
  const bool land_beyond_right = pe_[m - 1] == pe_[m - 2] || pb_[m - 1] <= pb_[m - 2];
  const bool land_beyond_left = pe_[1] == pe_[0] || pb_[0] <= pb_[1];
  // Strictly inside segment k-1..k (k = lower_bound), where bed_from interpolates: the same
  // expressions inline (a flat segment gives its depth exactly).
  auto inner = [&](double x, std::size_t kk) {
    return kk > 0 && kk < m && pe_[kk - 1] < x && x < pe_[kk];
  };
  auto interpolate = [&](double x, std::size_t kk) {
    if (pb_[kk - 1] == pb_[kk]) return pb_[kk];
    const double f = (x - pe_[kk - 1]) / (pe_[kk] - pe_[kk - 1]);
    return pb_[kk - 1] + f * (pb_[kk] - pb_[kk - 1]);
  };
  std::size_t k = k0;  // lower_bound of the offset, moved along as the offsets grow
  for (std::size_t i = 0; i < n; ++i) {
    const double es = e + offsets[i];
    while (k < m && pe_[k] < es) ++k;
    starboard[i] = inner(es, k) ? interpolate(es, k) : bed_from(es, k);
    if (land_beyond_right && es > pe_[m - 1] && starboard[i] == kLand) {
      std::fill(starboard + i + 1, starboard + n, kLand);
      break;
    }
  }
  k = k0;
  for (std::size_t i = 0; i < n; ++i) {
    const double ep = e - offsets[i];
    while (k > 0 && pe_[k - 1] >= ep) --k;
    port[i] = inner(ep, k) ? interpolate(ep, k) : bed_from(ep, k);
    if (land_beyond_left && ep < pe_[0] && port[i] == kLand) {
      std::fill(port + i + 1, port + n, kLand);
      break;
    }
  }
}

double CanalSection::first_below(double e0, int dir, double level, double range) const {
  // Walk the profile's vertices from e0 in direction dir (mirrored coordinates E = dir * e, so
  // E grows); between vertices the bed is linear, so the crossing of `level` is interpolated.
  const std::size_t n = pe_.size();
  auto idx = [&](std::size_t i) { return dir > 0 ? i : n - 1 - i; };
  auto E = [&](std::size_t i) { return dir * pe_[idx(i)]; };
  auto B = [&](std::size_t i) { return pb_[idx(i)]; };
  const double inf = std::numeric_limits<double>::infinity();
  const double E0 = dir * e0;
  double prev_o = 0.0, prev_v = bed_at_offset(e0);
  if (prev_v < level) return 0.0;
  auto cross = [&](double o, double v) {  // linear crossing in (prev_o, o]
    const double oc = prev_o + (prev_v - level) / (prev_v - v) * (o - prev_o);
    return oc <= range ? oc : inf;
  };
  std::size_t i = 0;
  while (i < n && E(i) <= E0) ++i;
  while (i < n) {
    const double o = E(i) - E0;
    const double v_in = B(i);  // approaching the vertex
    if (v_in < level) return cross(o, v_in);
    if (o > range) return inf;
    std::size_t j = i;
    while (j + 1 < n && E(j + 1) == E(i)) ++j;  // a vertical step: leave it at its far point
    const double v_out = B(j);
    if (v_out < level) return o;
    prev_o = o;
    prev_v = v_out;
    i = j + 1;
  }
  // Beyond the last vertex: the end segment extended (if sloped), else land.
  const double Ea = E(n - 2), Eb = E(n - 1), Ba = B(n - 2), Bb = B(n - 1);
  if (Ea == Eb) return prev_o <= range ? prev_o : inf;
  const double slope = (Bb - Ba) / (Eb - Ea);
  if (!(slope < 0) || !(level > kLand)) return inf;
  const double oc = Ea + (level - Ba) / slope - E0;
  return oc <= range ? std::max(oc, prev_o) : inf;
}

LateralBanks CanalSection::banks_at(double e, double bed_threshold, double range, bool toes) const {
  LateralBanks b;
  const double centre = toes ? bed_at_offset(e) : 0.0;
  const double toe_level = centre - 1e-9 * std::abs(centre);  // bed risen this much
  for (int dir : {+1, -1}) {
    const double line = first_below(e, dir, bed_threshold, range);
    if (!toes) {
      (dir > 0 ? b.line_starboard : b.line_port) = line;
      continue;
    }
    const double toe = first_below(e, dir, toe_level, range);
    double slope = 0.0;
    if (std::isfinite(line) && std::isfinite(toe) && line > toe) {
      const double rise = bed_at_offset(e + dir * toe) - bed_at_offset(e + dir * line);
      slope = rise > 1e-9 ? (line - toe) / rise : 0.0;
    }
    (dir > 0 ? b.line_starboard : b.line_port) = line;
    (dir > 0 ? b.toe_starboard : b.toe_port) = toe;
    (dir > 0 ? b.slope_starboard : b.slope_port) = slope;
  }
  return b;
}

BedQuery CanalSection::bed(double x, double y) const {
  const Station st = project(x, y);
  return {st.inside, bed_at_offset(st.lateral)};
}

std::optional<double> CanalSection::axis_heading(double x, double y) const {
  return project(x, y).heading;
}

void CanalSection::lateral_profile(double x, double y, double, const double* offsets, std::size_t n,
                                   double* port, double* starboard) const {
  profile_at(project(x, y).lateral, offsets, n, port, starboard);
}

LateralBanks CanalSection::banks(double x, double y, double, double bed_threshold, double,
                                 double range) const {
  return banks_at(project(x, y).lateral, bed_threshold, range);
}

bool CanalSection::bank_within(double x, double y, double heading, double bed_threshold,
                               double step, double range) const {
  const LateralBanks b = banks(x, y, heading, bed_threshold, step, range);
  return std::isfinite(b.line_port) || std::isfinite(b.line_starboard) ||
         std::isfinite(b.toe_port) || std::isfinite(b.toe_starboard);
}

}  // namespace ftsim
