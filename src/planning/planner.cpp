#include "ftsim/planning/planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "ftsim/core/text.hpp"

namespace ftsim::planning {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string fmt_point(const Point& p) {
  char b[96];
  std::snprintf(b, sizeof b, "(%.3f, %.3f) m", p.x, p.y);
  return b;
}

double wrap_pi(double a) {
  a = std::fmod(a + std::numbers::pi, 2.0 * std::numbers::pi);
  if (a < 0) a += 2.0 * std::numbers::pi;
  return a - std::numbers::pi;
}
}  // namespace

std::string method_name(Method m) {
  switch (m) {
    case Method::fmm:
      return "fmm";
    case Method::fms:
      return "fms";
    case Method::tfms:
      return "tfms";
    case Method::atfms:
      return "atfms";
  }
  return "?";
}

Method parse_method(const std::string& name) {
  const std::string n = text::lower(name);
  for (Method m : {Method::fmm, Method::fms, Method::tfms, Method::atfms})
    if (n == method_name(m)) return m;
  std::string hint;
  for (const char* c : {"fmm", "fms", "tfms", "atfms"})
    if (n.find(c) != std::string::npos || std::string(c).find(n) != std::string::npos) hint = c;
  throw InputError({"", 0, "--method"}, "unknown planning method '" + name +
                                            "' (known: fmm, fms, tfms, atfms)" +
                                            (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
}

std::string PlanningError::name(Kind k) {
  switch (k) {
    case Kind::start_off_map:
      return "start_off_map";
    case Kind::goal_off_map:
      return "goal_off_map";
    case Kind::start_on_obstacle:
      return "start_on_obstacle";
    case Kind::goal_on_obstacle:
      return "goal_on_obstacle";
    case Kind::unreachable_goal:
      return "unreachable_goal";
  }
  return "?";
}

PlanningError::PlanningError(Kind kind, const std::string& message)
    : InputError(name(kind) + ": " + message), kind_(kind) {}

namespace {
cv::Mat free_mask(const GridMap& m) {
  cv::Mat src(static_cast<int>(m.rows), static_cast<int>(m.cols), CV_8U);
  for (std::size_t i = 0; i < m.rows; ++i) {
    auto* row = src.ptr<std::uint8_t>(static_cast<int>(i));
    for (std::size_t j = 0; j < m.cols; ++j) row[j] = m.free[m.index(i, j)] ? 255 : 0;
  }
  return src;
}
bool has_obstacle(const GridMap& m) {
  return std::find(m.free.begin(), m.free.end(), 0) != m.free.end();
}
}  // namespace

std::vector<double> obstacle_distance(const GridMap& map, const FmmOptions& opt,
                                      SafetyDistance how) {
  if (how == SafetyDistance::edt) {
    // The map's edge counts as an obstacle: a one-pixel border of obstacle around the mask.
    cv::Mat padded, edt;
    cv::copyMakeBorder(free_mask(map), padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    cv::distanceTransform(padded, edt, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
    std::vector<double> d(map.size());
    for (std::size_t i = 0; i < map.rows; ++i) {
      const float* row = edt.ptr<float>(static_cast<int>(i) + 1) + 1;
      for (std::size_t j = 0; j < map.cols; ++j)
        d[map.index(i, j)] = static_cast<double>(row[j]) * map.cell;
    }
    return d;
  }
  std::vector<double> speed(map.size());
  std::vector<FmmSource> src;
  const long R = static_cast<long>(map.rows), C = static_cast<long>(map.cols);
  for (long i = 0; i < R; ++i)
    for (long j = 0; j < C; ++j) {
      const std::size_t k = static_cast<std::size_t>(i * C + j);
      speed[k] = map.free[k] ? 1.0 : 0.0;
      if (map.free[k]) {
        // The map's edge counts as an obstacle one cell beyond the edge cells.
        if (i == 0 || j == 0 || i == R - 1 || j == C - 1) src.push_back({k, map.cell});
        continue;
      }
      // Only obstacle cells on the obstacles' edges start the front (the others are shadowed).
      bool edge = false;
      for (long di = -1; di <= 1 && !edge; ++di)
        for (long dj = -1; dj <= 1 && !edge; ++dj) {
          const long a = i + di, b = j + dj;
          edge =
              a >= 0 && b >= 0 && a < R && b < C && map.free[static_cast<std::size_t>(a * C + b)];
        }
      if (edge) src.push_back({k, 0.0});
    }
  std::vector<double> d = fast_marching(map.rows, map.cols, map.cell, speed, src, opt);
  for (std::size_t k = 0; k < d.size(); ++k)
    if (!map.free[k]) d[k] = 0.0;
  return d;
}

std::vector<double> method_speed(const GridMap& map, Method m, double sat,
                                 const std::vector<double>& distance, std::vector<double>* safety) {
  std::vector<double> v(map.size(), 0.0);
  if (m == Method::fmm) {
    for (std::size_t k = 0; k < v.size(); ++k) v[k] = map.free[k] ? 1.0 : 0.0;
    return v;
  }
  double dmax = 0;
  for (std::size_t k = 0; k < v.size(); ++k)
    if (map.free[k] && std::isfinite(distance[k])) dmax = std::max(dmax, distance[k]);
  std::vector<double> s(map.size(), 0.0);
  for (std::size_t k = 0; k < v.size(); ++k)
    if (map.free[k]) s[k] = dmax > 0 ? std::min(1.0, distance[k] / dmax) : 1.0;  // scale(V)
  const double use_sat = m == Method::fms ? 1.0 : sat;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (!map.free[k]) continue;
    // Eq. (4.10): V_s = rescale(min(scale(V), sat)); sat = 0 -> FMM (unit speed on water).
    v[k] = use_sat > 0 ? std::min(s[k], use_sat) / use_sat : 1.0;
  }
  if (safety) *safety = std::move(s);
  return v;
}

void apply_guidance_range(const GridMap& map, const Point& start, const GuidanceRange& g,
                          std::vector<double>& speed) {
  const double h = map.cell;
  const double r0 = 1.5 * h;  // the start's own neighbourhood stays open (the front's seed)
  const double u0 = map.u(start.x), v0 = map.v(start.y), rc = g.range / h + 1;
  const long i0 = std::max(0L, static_cast<long>(std::floor(u0 - rc)));
  const long i1 = std::min(static_cast<long>(map.rows) - 1, static_cast<long>(std::ceil(u0 + rc)));
  const long j0 = std::max(0L, static_cast<long>(std::floor(v0 - rc)));
  const long j1 = std::min(static_cast<long>(map.cols) - 1, static_cast<long>(std::ceil(v0 + rc)));
  for (long i = i0; i <= i1; ++i)
    for (long j = j0; j <= j1; ++j) {
      const double dx = map.x_of(static_cast<double>(i)) - start.x;
      const double dy = map.y_of(static_cast<double>(j)) - start.y;
      const double r = std::hypot(dx, dy);
      if (r <= r0 || r > g.range) continue;
      if (std::abs(wrap_pi(std::atan2(dy, dx) - g.heading)) > g.turning_angle)
        speed[map.index(static_cast<std::size_t>(i), static_cast<std::size_t>(j))] = 0.0;
    }
}

namespace {

/// Gradient of T (per cell) at cell (i, j) by central differences, one-sided next to
/// unreachable cells; false if T is not finite there.
bool cell_gradient(const GridMap& m, const std::vector<double>& t, long i, long j, double& gu,
                   double& gv) {
  const long R = static_cast<long>(m.rows), C = static_cast<long>(m.cols);
  const double tc = t[static_cast<std::size_t>(i * C + j)];
  if (!std::isfinite(tc)) return false;
  auto at = [&](long a, long b) {
    return a >= 0 && b >= 0 && a < R && b < C ? t[static_cast<std::size_t>(a * C + b)] : kInf;
  };
  auto diff = [&](double tm, double tp) {
    const bool fm = std::isfinite(tm), fp = std::isfinite(tp);
    if (fm && fp) return 0.5 * (tp - tm);
    if (fp) return tp - tc;
    if (fm) return tc - tm;
    return 0.0;
  };
  gu = diff(at(i - 1, j), at(i + 1, j));
  gv = diff(at(i, j - 1), at(i, j + 1));
  return true;
}

}  // namespace

std::vector<Point> descend(const GridMap& m, const std::vector<double>& t, const Point& start,
                           const Point& goal, double step) {
  const long R = static_cast<long>(m.rows), C = static_cast<long>(m.cols);
  const double su = m.u(start.x), sv = m.v(start.y);
  double u = m.u(goal.x), v = m.v(goal.y);
  std::vector<Point> rev{goal};
  auto t_at = [&](long a, long b) {
    return a >= 0 && b >= 0 && a < R && b < C ? t[static_cast<std::size_t>(a * C + b)] : kInf;
  };
  const long max_iter = static_cast<long>(20.0 * static_cast<double>(R + C) / step) + 1000;
  for (long it = 0;; ++it) {
    if (std::hypot(u - su, v - sv) <= 1.0) break;
    if (it > max_iter)
      throw SimulationError("gradient descent on the arrival time did not reach the start");
    // Bilinear blend of the four surrounding cells' gradients (sub-cell path).
    const long i0 = std::clamp(static_cast<long>(std::floor(u)), 0L, R - 2);
    const long j0 = std::clamp(static_cast<long>(std::floor(v)), 0L, C - 2);
    const double fu = std::clamp(u - static_cast<double>(i0), 0.0, 1.0);
    const double fv = std::clamp(v - static_cast<double>(j0), 0.0, 1.0);
    double gu = 0, gv = 0, wsum = 0;
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        double cu, cv;
        if (!cell_gradient(m, t, i0 + a, j0 + b, cu, cv)) continue;
        const double n = std::hypot(cu, cv);
        if (!(n > 0)) continue;
        const double w = (a ? fu : 1 - fu) * (b ? fv : 1 - fv) + 1e-12;
        gu += w * cu / n;
        gv += w * cv / n;
        wsum += w;
      }
    const double gn = std::hypot(gu, gv);
    double nu = u, nv = v;
    const long ci = std::clamp(std::lround(u), 0L, R - 1);
    const long cj = std::clamp(std::lround(v), 0L, C - 1);
    bool ok = wsum > 0 && gn > 1e-9;
    if (ok) {
      nu = u - step * gu / gn;
      nv = v - step * gv / gn;
      const long ni = std::clamp(std::lround(nu), 0L, R - 1);
      const long nj = std::clamp(std::lround(nv), 0L, C - 1);
      ok = std::isfinite(t_at(ni, nj)) && t_at(ni, nj) <= t_at(ci, cj) + 1e-9 * (1 + t_at(ci, cj));
      // A step may stay within the same cell: accept as long as it does not climb.
    }
    if (!ok) {
      // Discrete fallback: to the centre of the neighbour with the smallest arrival time.
      double best = t_at(ci, cj);
      long bi = ci, bj = cj;
      for (long di = -1; di <= 1; ++di)
        for (long dj = -1; dj <= 1; ++dj)
          if (t_at(ci + di, cj + dj) < best)
            best = t_at(ci + di, cj + dj), bi = ci + di, bj = cj + dj;
      if (bi == ci && bj == cj) {
        if (std::hypot(static_cast<double>(ci) - su, static_cast<double>(cj) - sv) <= 2.0) break;
        throw SimulationError("gradient descent stuck in a local minimum of the arrival time");
      }
      nu = static_cast<double>(bi);
      nv = static_cast<double>(bj);
    }
    u = std::clamp(nu, 0.0, static_cast<double>(R - 1));  // stay on the map's cell centres
    v = std::clamp(nv, 0.0, static_cast<double>(C - 1));
    rev.push_back({m.x_of(u), m.y_of(v)});
  }
  rev.push_back(start);
  std::reverse(rev.begin(), rev.end());
  // Drop repeated points (zero-length legs).
  std::vector<Point> out;
  for (const Point& p : rev)
    if (out.empty() || std::hypot(p.x - out.back().x, p.y - out.back().y) > 1e-9 * m.cell)
      out.push_back(p);
  return out;
}

std::vector<Point> douglas_peucker(const std::vector<Point>& pts, double tol) {
  if (pts.size() <= 2) return pts;
  std::vector<char> keep(pts.size(), 0);
  keep.front() = keep.back() = 1;
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, pts.size() - 1}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    const double ex = pts[b].x - pts[a].x, ey = pts[b].y - pts[a].y;
    const double len2 = ex * ex + ey * ey;
    double worst = -1;
    std::size_t wi = a;
    for (std::size_t k = a + 1; k < b; ++k) {
      const double px = pts[k].x - pts[a].x, py = pts[k].y - pts[a].y;
      double d;
      if (len2 > 0) {
        const double s = std::clamp((px * ex + py * ey) / len2, 0.0, 1.0);
        d = std::hypot(px - s * ex, py - s * ey);
      } else {
        d = std::hypot(px, py);
      }
      if (d > worst) worst = d, wi = k;
    }
    if (worst > tol) {
      keep[wi] = 1;
      stack.push_back({a, wi});
      stack.push_back({wi, b});
    }
  }
  std::vector<Point> out;
  for (std::size_t k = 0; k < pts.size(); ++k)
    if (keep[k]) out.push_back(pts[k]);
  return out;
}

void fill_bend_radii(std::vector<Waypoint>& w) {
  for (auto& p : w) p.radius = 0;
  for (std::size_t k = 1; k + 1 < w.size(); ++k) {
    const double ax = w[k].x - w[k - 1].x, ay = w[k].y - w[k - 1].y;
    const double bx = w[k + 1].x - w[k].x, by = w[k + 1].y - w[k].y;
    const double la = std::hypot(ax, ay), lb = std::hypot(bx, by);
    const double delta = std::abs(wrap_pi(std::atan2(by, bx) - std::atan2(ay, ax)));
    if (delta < 1e-6 || la <= 0 || lb <= 0) continue;
    w[k].radius = 0.5 * std::min(la, lb) / std::tan(0.5 * delta);
  }
}

double polyline_length(const std::vector<Point>& p) {
  double s = 0;
  for (std::size_t k = 1; k < p.size(); ++k)
    s += std::hypot(p[k].x - p[k - 1].x, p[k].y - p[k - 1].y);
  return s;
}

double min_clearance(const GridMap& m, const std::vector<Point>& poly) {
  if (!has_obstacle(m)) return kInf;
  cv::Mat edt;
  cv::distanceTransform(free_mask(m), edt, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  const long R = static_cast<long>(m.rows), C = static_cast<long>(m.cols);
  auto sample = [&](double x, double y) {
    const double u = std::clamp(m.u(x), 0.0, static_cast<double>(R - 1));
    const double v = std::clamp(m.v(y), 0.0, static_cast<double>(C - 1));
    const long i0 = std::min(static_cast<long>(u), R - 2);
    const long j0 = std::min(static_cast<long>(v), C - 2);
    const double fu = u - static_cast<double>(i0), fv = v - static_cast<double>(j0);
    auto e = [&](long a, long b) {
      return static_cast<double>(edt.at<float>(static_cast<int>(a), static_cast<int>(b)));
    };
    // Inside an obstacle cell the clearance is negative (distance transform 0 there).
    if (!m.free[m.cell_of({std::clamp(x, m.x0, m.x0 + static_cast<double>(R) * m.cell),
                           std::clamp(y, m.y0, m.y0 + static_cast<double>(C) * m.cell)})])
      return -0.5 * m.cell;
    const double d = (1 - fu) * (1 - fv) * e(i0, j0) + fu * (1 - fv) * e(i0 + 1, j0) +
                     (1 - fu) * fv * e(i0, j0 + 1) + fu * fv * e(i0 + 1, j0 + 1);
    return (d - 0.5) * m.cell;
  };
  double best = kInf;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    best = std::min(best, sample(poly[k].x, poly[k].y));
    if (k + 1 == poly.size()) break;
    const double len = std::hypot(poly[k + 1].x - poly[k].x, poly[k + 1].y - poly[k].y);
    const int n = static_cast<int>(std::ceil(len / (0.25 * m.cell)));
    for (int s = 1; s < n; ++s) {
      const double f = static_cast<double>(s) / n;
      best = std::min(best, sample(poly[k].x + f * (poly[k + 1].x - poly[k].x),
                                   poly[k].y + f * (poly[k + 1].y - poly[k].y)));
    }
  }
  return best;
}

PlanResult plan(const GridMap& map, const Point& start, const Point& goal, const PlanOptions& o) {
  using K = PlanningError::Kind;
  if (!(o.saturation >= 0 && o.saturation <= 1))
    throw InputError({"", 0, "--saturation"}, "saturation must be in [0, 1] (eq. 4.10)");
  if (!(o.step > 0 && o.step <= 1))
    throw InputError({"", 0, "step"}, "gradient-descent step must be in (0, 1] cells");
  if (!std::isfinite(o.tolerance))
    throw InputError({"", 0, "--tolerance"}, "tolerance must be a finite number");
  if (o.method == Method::atfms) {
    const GuidanceRange& g = o.guidance;
    if (!std::isfinite(g.heading))
      throw InputError({"", 0, "--heading"}, "ATFMS needs a finite initial heading");
    if (!(g.turning_angle > 0 && g.turning_angle <= std::numbers::pi))
      throw InputError({"", 0, "--turning-angle"}, "turning angle must be in (0, 180] deg");
    if (!(g.range > 0) || !std::isfinite(g.range))
      throw InputError({"", 0, "--range"}, "guidance range distance must be positive");
  }
  if (!map.contains(start))
    throw PlanningError(K::start_off_map, "start " + fmt_point(start) + " is off the map");
  if (!map.contains(goal))
    throw PlanningError(K::goal_off_map, "goal " + fmt_point(goal) + " is off the map");
  if (!map.is_free(start))
    throw PlanningError(K::start_on_obstacle, "start " + fmt_point(start) + " is on an obstacle");
  if (!map.is_free(goal))
    throw PlanningError(K::goal_on_obstacle, "goal " + fmt_point(goal) + " is on an obstacle");

  PlanResult r;
  r.method = o.method;
  std::vector<double> dist;
  if (o.method != Method::fmm) dist = obstacle_distance(map, o.fmm, o.safety);
  r.speed = method_speed(map, o.method, o.saturation, dist, &r.safety);
  if (o.method == Method::atfms) {
    apply_guidance_range(map, start, o.guidance, r.speed);
    if (!(r.speed[map.cell_of(goal)] > 0))
      throw PlanningError(K::unreachable_goal, "goal " + fmt_point(goal) +
                                                   " lies in the part of the guidance range "
                                                   "outside the heading cone");
  }
  // The start's source disc (3 cells), without the cells hidden from the start behind an
  // obstacle or a closed cell of the guidance range (the straight line to them must be open).
  auto src = point_sources(map.rows, map.cols, map.cell, r.speed, map.u(start.x), map.v(start.y));
  std::erase_if(src, [&](const FmmSource& s) {
    const double cu = static_cast<double>(s.index / map.cols);
    const double cv = static_cast<double>(s.index % map.cols);
    const double su = map.u(start.x), sv = map.v(start.y);
    for (double f = 0; f <= 1.0; f += 0.05) {
      const long i = std::lround(su + f * (cu - su)), j = std::lround(sv + f * (cv - sv));
      if (!(r.speed[map.index(static_cast<std::size_t>(i), static_cast<std::size_t>(j))] > 0))
        return true;
    }
    return false;
  });
  r.arrival = fast_marching(map.rows, map.cols, map.cell, r.speed, src, o.fmm);
  if (!std::isfinite(r.arrival[map.cell_of(goal)]))
    throw PlanningError(K::unreachable_goal, "goal " + fmt_point(goal) +
                                                 " cannot be reached from the start " +
                                                 fmt_point(start) + " through navigable cells");
  r.path = descend(map, r.arrival, start, goal, o.step);
  r.tolerance = o.tolerance < 0 ? map.cell : o.tolerance;
  for (const Point& p : douglas_peucker(r.path, r.tolerance)) r.waypoints.push_back({p.x, p.y, 0});
  if (o.bend_radii) fill_bend_radii(r.waypoints);
  std::vector<Point> wp;
  for (const auto& w : r.waypoints) wp.push_back({w.x, w.y});
  r.path_length = polyline_length(r.path);
  r.length = polyline_length(wp);
  // A track needs two waypoints (the track reader refuses one), and one shorter than a cell is
  // no plan: start and goal are in one cell.
  if (r.waypoints.size() < 2 || !(r.length >= map.cell))
    throw InputError({"", 0, "--goal"},
                     "the plan from " + fmt_point(start) + " to " + fmt_point(goal) + " is " +
                         (r.waypoints.size() < 2 ? std::string("a single waypoint")
                                                 : std::to_string(r.length) + " m long") +
                         ", less than one cell of " + std::to_string(map.cell) +
                         " m: no track; give a goal farther from the start or a finer map");
  r.path_min_clearance = min_clearance(map, r.path);
  r.min_clearance = min_clearance(map, wp);
  return r;
}

}  // namespace ftsim::planning
