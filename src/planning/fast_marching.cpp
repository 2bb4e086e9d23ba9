#include "ftsim/planning/fast_marching.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <utility>

namespace ftsim::planning {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
enum : std::uint8_t { kFar = 0, kTrial = 1, kKnown = 2 };

/// One upwind term a^2 (T - b)^2 of the discrete Eikonal equation (4.6).
struct Term {
  double a = 0, b = 0;
};

class Marcher {
 public:
  Marcher(std::size_t rows, std::size_t cols, double h, const std::vector<double>& speed,
          const FmmOptions& opt)
      : r_(static_cast<long>(rows)),
        c_(static_cast<long>(cols)),
        h_(h),
        v_(speed),
        opt_(opt),
        t_(rows * cols, kInf),
        s_(rows * cols, kFar) {}

  std::vector<double> run(const std::vector<FmmSource>& sources) {
    for (const FmmSource& s : sources) {
      if (s.index >= t_.size()) throw std::invalid_argument("fast_marching: source off the grid");
      if (!std::isfinite(s.time)) continue;  // a source may sit on an impassable cell
      t_[s.index] = std::min(t_[s.index], s.time);
      s_[s.index] = kKnown;
    }
    for (const FmmSource& s : sources)
      if (s_[s.index] == kKnown) relax_neighbours(static_cast<long>(s.index));
    while (!heap_.empty()) {
      const auto [t, k] = heap_.top();
      heap_.pop();
      if (s_[k] == kKnown || t > t_[k]) continue;  // stale heap entry (lazy deletion)
      s_[k] = kKnown;
      relax_neighbours(k);
    }
    return std::move(t_);
  }

 private:
  bool inside(long i, long j) const { return i >= 0 && j >= 0 && i < r_ && j < c_; }
  double known(long i, long j) const {
    if (!inside(i, j)) return kInf;
    const long k = i * c_ + j;
    return s_[k] == kKnown ? t_[k] : kInf;
  }

  /// The upwind term along direction (di, dj) with spacing d: first order T1 = min of the two
  /// known neighbours; second order (3T - 4T1 + T2) / 2d where the next cell is known, T2 <= T1.
  bool term(long i, long j, long di, long dj, double d, Term& out) const {
    const double tm = known(i - di, j - dj), tp = known(i + di, j + dj);
    const bool minus = tm <= tp;
    const double t1 = minus ? tm : tp;
    if (!std::isfinite(t1)) return false;
    if (opt_.order == 2) {
      const double t2 = minus ? known(i - 2 * di, j - 2 * dj) : known(i + 2 * di, j + 2 * dj);
      if (std::isfinite(t2) && t2 <= t1) {
        out = {1.5 / d, (4.0 * t1 - t2) / 3.0};
        return true;
      }
    }
    out = {1.0 / d, t1};
    return true;
  }

  /// Solve sum_k a_k^2 (T - b_k)^2 = 1 / V^2 over the upwind terms whose b_k < T (eqs. 4.6-4.9).
  static double solve(Term* terms, int n, double inv_v) {
    if (n == 0) return kInf;
    if (n == 2 && terms[1].b < terms[0].b) std::swap(terms[0], terms[1]);
    double t = terms[0].b + inv_v / terms[0].a;
    if (n == 2 && t > terms[1].b) {
      double A = 0, B = 0, C = -inv_v * inv_v;
      for (int k = 0; k < 2; ++k) {
        const double a2 = terms[k].a * terms[k].a;
        A += a2;
        B -= 2.0 * a2 * terms[k].b;
        C += a2 * terms[k].b * terms[k].b;
      }
      const double disc = B * B - 4.0 * A * C;
      if (disc >= 0) t = std::max((-B + std::sqrt(disc)) / (2.0 * A), terms[1].b);
    }
    return t;
  }

  double update(long i, long j) const {
    const double v = v_[i * c_ + j];
    const double inv_v = 1.0 / v;
    Term terms[2];
    int n = 0;
    if (term(i, j, 1, 0, h_, terms[n])) ++n;
    if (term(i, j, 0, 1, h_, terms[n])) ++n;
    double t = solve(terms, n, inv_v);
    if (opt_.neighbours == 8) {
      const double hd = h_ * std::sqrt(2.0);
      n = 0;
      if (term(i, j, 1, 1, hd, terms[n])) ++n;
      if (term(i, j, 1, -1, hd, terms[n])) ++n;
      t = std::min(t, solve(terms, n, inv_v));
    }
    return t;
  }

  void relax(long i, long j) {
    if (!inside(i, j)) return;
    const long k = i * c_ + j;
    if (s_[k] == kKnown || !(v_[k] > 0)) return;
    const double t = update(i, j);
    if (t < t_[k]) {
      t_[k] = t;
      s_[k] = kTrial;
      heap_.emplace(t, k);
    }
  }

  void relax_neighbours(long k) {
    const long i = k / c_, j = k % c_;
    relax(i - 1, j);
    relax(i + 1, j);
    relax(i, j - 1);
    relax(i, j + 1);
    if (opt_.neighbours == 8) {
      relax(i - 1, j - 1);
      relax(i - 1, j + 1);
      relax(i + 1, j - 1);
      relax(i + 1, j + 1);
    }
  }

  long r_, c_;
  double h_;
  const std::vector<double>& v_;
  FmmOptions opt_;
  std::vector<double> t_;
  std::vector<std::uint8_t> s_;
  using Entry = std::pair<double, long>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap_;  // binary heap
};

}  // namespace

std::vector<double> fast_marching(std::size_t rows, std::size_t cols, double h,
                                  const std::vector<double>& speed,
                                  const std::vector<FmmSource>& sources, const FmmOptions& opt) {
  if (speed.size() != rows * cols)
    throw std::invalid_argument("fast_marching: speed map size differs from rows x cols");
  if (!(h > 0)) throw std::invalid_argument("fast_marching: cell size must be positive");
  if (opt.order != 1 && opt.order != 2)
    throw std::invalid_argument("fast_marching: order must be 1 or 2");
  if (opt.neighbours != 4 && opt.neighbours != 8)
    throw std::invalid_argument("fast_marching: neighbours must be 4 or 8");
  return Marcher(rows, cols, h, speed, opt).run(sources);
}

std::vector<FmmSource> point_sources(std::size_t rows, std::size_t cols, double h,
                                     const std::vector<double>& speed, double u, double v,
                                     double radius) {
  std::vector<FmmSource> out;
  const long i0 = static_cast<long>(std::floor(u - radius)),
             i1 = static_cast<long>(std::ceil(u + radius));
  const long j0 = static_cast<long>(std::floor(v - radius)),
             j1 = static_cast<long>(std::ceil(v + radius));
  for (long i = std::max(0L, i0); i <= std::min(static_cast<long>(rows) - 1, i1); ++i)
    for (long j = std::max(0L, j0); j <= std::min(static_cast<long>(cols) - 1, j1); ++j) {
      const double d = std::hypot(static_cast<double>(i) - u, static_cast<double>(j) - v);
      const std::size_t k = static_cast<std::size_t>(i) * cols + static_cast<std::size_t>(j);
      if (d <= radius && speed[k] > 0) out.push_back({k, d * h / speed[k]});
    }
  return out;
}

}  // namespace ftsim::planning
