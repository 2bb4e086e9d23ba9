#include "ftsim/planning/fast_marching.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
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

/// The march on a grid padded by two cells on every side (the padding is frozen at +inf), so
/// that the upwind look-ups need no bounds checks.
class Marcher {
 public:
  static constexpr long kPad = 2;

  Marcher(std::size_t rows, std::size_t cols, double h, const std::vector<double>& speed,
          const FmmOptions& opt)
      : r_(static_cast<long>(rows)),
        c_(static_cast<long>(cols)),
        w_(static_cast<long>(cols) + 2 * kPad),
        h_(h),
        opt_(opt),
        v_((rows + 2 * kPad) * (cols + 2 * kPad), 0.0),
        t_(v_.size(), kInf),
        s_(v_.size(), kKnown) {
    for (long i = 0; i < r_; ++i)
      for (long j = 0; j < c_; ++j) {
        const long k = pad(i, j);
        v_[k] = speed[static_cast<std::size_t>(i * c_ + j)];
        s_[k] = kFar;
      }
    offsets_[0] = -w_, offsets_[1] = w_, offsets_[2] = -1, offsets_[3] = 1;
    offsets_[4] = -w_ - 1, offsets_[5] = -w_ + 1, offsets_[6] = w_ - 1, offsets_[7] = w_ + 1;
  }

  std::vector<double> run(const std::vector<FmmSource>& sources) {
    std::vector<long> frozen;
    for (const FmmSource& s : sources) {
      if (s.index >= static_cast<std::size_t>(r_ * c_))
        throw std::invalid_argument("fast_marching: source off the grid");
      if (!std::isfinite(s.time)) continue;  // a source may sit on an impassable cell
      const long k = pad(static_cast<long>(s.index) / c_, static_cast<long>(s.index) % c_);
      t_[k] = std::min(t_[k], s.time);
      s_[k] = kKnown;
      frozen.push_back(k);
    }
    for (long k : frozen) relax_neighbours(k);
    while (!heap_.empty()) {
      const long k = pop();
      s_[k] = kKnown;
      relax_neighbours(k);
    }
    std::vector<double> out(static_cast<std::size_t>(r_ * c_));
    for (long i = 0; i < r_; ++i)
      for (long j = 0; j < c_; ++j) out[static_cast<std::size_t>(i * c_ + j)] = t_[pad(i, j)];
    return out;
  }

 private:
  long pad(long i, long j) const { return (i + kPad) * w_ + j + kPad; }
  double known(long k) const { return s_[k] == kKnown ? t_[k] : kInf; }

  /// The upwind term along the direction with index step `d` and spacing `dist`: first order
  /// T1 = min of the two known neighbours; second order (3T - 4T1 + T2) / 2 dist where the next
  /// cell on that side is known with T2 <= T1 (Sethian 1999).
  bool term(long k, long d, double dist, Term& out) const {
    const double tm = known(k - d), tp = known(k + d);
    const bool minus = tm <= tp;
    const double t1 = minus ? tm : tp;
    if (!(t1 < kInf)) return false;
    if (opt_.order == 2) {
      const double t2 = known(minus ? k - 2 * d : k + 2 * d);
      if (t2 <= t1) {
        out = {1.5 / dist, (4.0 * t1 - t2) / 3.0};
        return true;
      }
    }
    out = {1.0 / dist, t1};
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

  double update(long k) const {
    const double inv_v = 1.0 / v_[k];
    Term terms[2];
    int n = 0;
    if (term(k, w_, h_, terms[n])) ++n;
    if (term(k, 1, h_, terms[n])) ++n;
    double t = solve(terms, n, inv_v);
    if (opt_.neighbours == 8) {
      const double hd = h_ * std::sqrt(2.0);
      n = 0;
      if (term(k, w_ + 1, hd, terms[n])) ++n;
      if (term(k, w_ - 1, hd, terms[n])) ++n;
      t = std::min(t, solve(terms, n, inv_v));
    }
    return t;
  }

  void relax_neighbours(long k) {
    const int n = opt_.neighbours == 8 ? 8 : 4;
    for (int q = 0; q < n; ++q) {
      const long m = k + offsets_[q];
      if (s_[m] == kKnown || !(v_[m] > 0)) continue;
      const double t = update(m);
      if (t < t_[m]) {
        t_[m] = t;
        if (s_[m] == kFar) {
          s_[m] = kTrial;
          pos_[m] = static_cast<std::int32_t>(heap_.size());
          heap_.push_back(m);
        }
        sift_up(pos_[m]);  // decrease-key
      }
    }
  }

  long r_, c_, w_;
  double h_;
  FmmOptions opt_;
  std::vector<double> v_, t_;
  std::vector<std::uint8_t> s_;
  long offsets_[8];

  // Binary min-heap of the trial cells keyed by their arrival time, with each cell's position in
  // the heap (pos_) for decrease-key: every cell enters once and leaves once.
  std::vector<long> heap_;
  std::vector<std::int32_t> pos_ = std::vector<std::int32_t>(t_.size(), -1);

  void place(std::size_t at, long k) {
    heap_[at] = k;
    pos_[k] = static_cast<std::int32_t>(at);
  }
  void sift_up(std::size_t at) {
    const long k = heap_[at];
    const double t = t_[k];
    while (at > 0) {
      const std::size_t parent = (at - 1) / 2;
      if (!(t < t_[heap_[parent]])) break;
      place(at, heap_[parent]);
      at = parent;
    }
    place(at, k);
  }
  long pop() {
    const long top = heap_.front();
    const long last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) {
      std::size_t at = 0;
      const double t = t_[last];
      const std::size_t n = heap_.size();
      for (;;) {
        std::size_t child = 2 * at + 1;
        if (child >= n) break;
        if (child + 1 < n && t_[heap_[child + 1]] < t_[heap_[child]]) ++child;
        if (!(t_[heap_[child]] < t)) break;
        place(at, heap_[child]);
        at = child;
      }
      place(at, last);
    }
    pos_[top] = -1;
    return top;
  }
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
