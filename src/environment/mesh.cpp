#include "ftsim/environment/mesh.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

namespace ftsim {

namespace {

std::atomic<std::uint32_t> g_next_mesh_id{1};

// Per-thread cache of the triangles found last (several, because a run queries bow, midship and
// stern in turn).
struct CacheEntry {
  std::uint32_t mesh = 0;
  std::int32_t tri = -1;
};
constexpr int kCacheSize = 4;
thread_local std::array<CacheEntry, kCacheSize> t_cache{};
thread_local int t_cache_next = 0;

double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

}  // namespace

TriMesh::TriMesh(std::vector<double> x, std::vector<double> y,
                 const std::vector<std::int32_t>& cell_nodes,
                 const std::vector<std::int32_t>& cell_offsets, const SourceLocation& where,
                 const std::vector<bool>& active)
    : x_(std::move(x)), y_(std::move(y)), id_(g_next_mesh_id++) {
  if (x_.size() != y_.size() || x_.size() < 3)
    throw InputError(where, "mesh needs at least 3 nodes with x and y (found " +
                                std::to_string(x_.size()) + " x, " + std::to_string(y_.size()) +
                                " y)");
  for (std::size_t i = 0; i < x_.size(); ++i)
    if (!std::isfinite(x_[i]) || !std::isfinite(y_[i]))
      throw InputError(where, "mesh node " + std::to_string(i) + " has a non-finite coordinate");
  if (cell_offsets.size() < 2 || cell_offsets.front() != 0 ||
      static_cast<std::size_t>(cell_offsets.back()) != cell_nodes.size())
    throw InputError(where, "mesh has no cells or inconsistent cell offsets");
  n_cells_ = cell_offsets.size() - 1;
  if (!active.empty() && active.size() != n_cells_)
    throw InputError(where, "mesh activity mask does not match the cells");
  const auto n_nodes = static_cast<std::int32_t>(x_.size());
  for (std::size_t c = 0; c < n_cells_; ++c) {
    const std::int32_t b = cell_offsets[c], e = cell_offsets[c + 1];
    const std::int32_t k = e - b;
    const std::string cname = "cell " + std::to_string(c) + " (0-based)";
    if (k < 3 || k > 8)
      throw InputError(where, cname + " has " + std::to_string(k) + " nodes (expected 3..8)");
    std::vector<std::int32_t> poly(cell_nodes.begin() + b, cell_nodes.begin() + e);
    for (std::int32_t i = 0; i < k; ++i) {
      if (poly[static_cast<std::size_t>(i)] < 0 || poly[static_cast<std::size_t>(i)] >= n_nodes)
        throw InputError(where, cname + " refers to node " +
                                    std::to_string(poly[static_cast<std::size_t>(i)]) +
                                    " of a mesh of " + std::to_string(n_nodes) + " nodes");
      for (std::int32_t j = 0; j < i; ++j)
        if (poly[static_cast<std::size_t>(i)] == poly[static_cast<std::size_t>(j)])
          throw InputError(where, cname + " lists node " +
                                      std::to_string(poly[static_cast<std::size_t>(i)]) + " twice");
    }
    // Orientation from the shoelace area in (east, north) = (y, x): make it anticlockwise.
    auto px = [&](std::int32_t n) { return y_[static_cast<std::size_t>(n)]; };  // east
    auto py = [&](std::int32_t n) { return x_[static_cast<std::size_t>(n)]; };  // north
    double area2 = 0;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const std::int32_t a = poly[i], z = poly[(i + 1) % poly.size()];
      area2 += px(a) * py(z) - px(z) * py(a);
    }
    if (!(std::abs(area2) > 0)) throw InputError(where, cname + " has zero area");
    if (area2 < 0) std::reverse(poly.begin(), poly.end());
    if (!active.empty() && !active[c]) continue;
    // Fan from a node such that every triangle has positive area (a convex cell: any node; a
    // non-convex quad: its reflex node).
    bool done = false;
    for (std::size_t f = 0; f < poly.size() && !done; ++f) {
      bool ok = true;
      for (std::size_t i = 1; i + 1 < poly.size() && ok; ++i) {
        const std::int32_t a = poly[f], bb = poly[(f + i) % poly.size()],
                           cc = poly[(f + i + 1) % poly.size()];
        const double ar = cross(px(bb) - px(a), py(bb) - py(a), px(cc) - px(a), py(cc) - py(a));
        ok = ar > 1e-12 * std::abs(area2);
      }
      if (!ok) continue;
      for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
        tri_.push_back({poly[f], poly[(f + i) % poly.size()], poly[(f + i + 1) % poly.size()]});
        tri_cell_.push_back(static_cast<std::int32_t>(c));
      }
      done = true;
    }
    if (!done)
      throw InputError(where, cname + " cannot be split into triangles (self-intersecting)");
  }
  if (tri_.empty()) throw InputError(where, "mesh has no active (wet) cells");
  // Affine maps to barycentric coordinates (in the x, y of the frame; the sign of the
  // determinant does not matter here).
  affine_.resize(tri_.size());
  x0_ = y0_ = std::numeric_limits<double>::infinity();
  x1_ = y1_ = -std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < tri_.size(); ++t) {
    const auto& n = tri_[t];
    const double xa = x_[n[0]], ya = y_[n[0]], xb = x_[n[1]], yb = y_[n[1]], xc = x_[n[2]],
                 yc = y_[n[2]];
    const double det = (xb - xa) * (yc - ya) - (xc - xa) * (yb - ya);
    // l1 = ((x - xa)(yc - ya) - (xc - xa)(y - ya)) / det; l2 = ((xb - xa)(y - ya) - (x - xa)(yb -
    // ya)) / det
    auto& a = affine_[t];
    a[0] = (yc - ya) / det;
    a[1] = -(xc - xa) / det;
    a[2] = -(a[0] * xa + a[1] * ya);
    a[3] = -(yb - ya) / det;
    a[4] = (xb - xa) / det;
    a[5] = -(a[3] * xa + a[4] * ya);
    for (int k = 0; k < 3; ++k) {
      x0_ = std::min(x0_, x_[n[k]]);
      x1_ = std::max(x1_, x_[n[k]]);
      y0_ = std::min(y0_, y_[n[k]]);
      y1_ = std::max(y1_, y_[n[k]]);
    }
  }
  // Bucket grid with about two triangles per bucket.
  const double w = std::max(x1_ - x0_, 1e-9), h = std::max(y1_ - y0_, 1e-9);
  bs_ = std::sqrt(w * h / (0.5 * static_cast<double>(tri_.size())));
  nbx_ = std::max<std::int32_t>(1, static_cast<std::int32_t>(std::ceil(w / bs_)));
  nby_ = std::max<std::int32_t>(1, static_cast<std::int32_t>(std::ceil(h / bs_)));
  const auto nb = static_cast<std::size_t>(nbx_) * static_cast<std::size_t>(nby_);
  std::vector<std::int32_t> count(nb + 1, 0);
  auto range = [&](std::size_t t, std::int32_t& i0, std::int32_t& i1, std::int32_t& j0,
                   std::int32_t& j1) {
    const auto& n = tri_[t];
    const double ax = std::min({x_[n[0]], x_[n[1]], x_[n[2]]}),
                 bx = std::max({x_[n[0]], x_[n[1]], x_[n[2]]});
    const double ay = std::min({y_[n[0]], y_[n[1]], y_[n[2]]}),
                 by = std::max({y_[n[0]], y_[n[1]], y_[n[2]]});
    i0 = std::clamp(static_cast<std::int32_t>(std::floor((ax - x0_) / bs_)), 0, nbx_ - 1);
    i1 = std::clamp(static_cast<std::int32_t>(std::floor((bx - x0_) / bs_)), 0, nbx_ - 1);
    j0 = std::clamp(static_cast<std::int32_t>(std::floor((ay - y0_) / bs_)), 0, nby_ - 1);
    j1 = std::clamp(static_cast<std::int32_t>(std::floor((by - y0_) / bs_)), 0, nby_ - 1);
  };
  for (std::size_t t = 0; t < tri_.size(); ++t) {
    std::int32_t i0, i1, j0, j1;
    range(t, i0, i1, j0, j1);
    for (std::int32_t i = i0; i <= i1; ++i)
      for (std::int32_t j = j0; j <= j1; ++j) ++count[static_cast<std::size_t>(i * nby_ + j) + 1];
  }
  bucket_start_.assign(nb + 1, 0);
  for (std::size_t b = 0; b < nb; ++b) bucket_start_[b + 1] = bucket_start_[b] + count[b + 1];
  bucket_tri_.assign(static_cast<std::size_t>(bucket_start_[nb]), 0);
  std::vector<std::int32_t> fill(bucket_start_.begin(), bucket_start_.end() - 1);
  for (std::size_t t = 0; t < tri_.size(); ++t) {
    std::int32_t i0, i1, j0, j1;
    range(t, i0, i1, j0, j1);
    for (std::int32_t i = i0; i <= i1; ++i)
      for (std::int32_t j = j0; j <= j1; ++j)
        bucket_tri_[static_cast<std::size_t>(fill[static_cast<std::size_t>(i * nby_ + j)]++)] =
            static_cast<std::int32_t>(t);
  }
}

bool TriMesh::weights(std::size_t t, double x, double y, MeshHit& hit) const {
  const auto& a = affine_[t];
  const double l1 = a[0] * x + a[1] * y + a[2];
  const double l2 = a[3] * x + a[4] * y + a[5];
  const double l0 = 1.0 - l1 - l2;
  constexpr double eps = -1e-12;
  if (l0 < eps || l1 < eps || l2 < eps) return false;
  hit.inside = true;
  hit.triangle = static_cast<std::int32_t>(t);
  hit.cell = tri_cell_[t];
  hit.nodes = tri_[t];
  hit.weights = {l0, l1, l2};
  return true;
}

MeshHit TriMesh::locate(double x, double y) const {
  MeshHit hit;
  if (!(x >= x0_ && x <= x1_ && y >= y0_ && y <= y1_)) return hit;  // NaN lands here too
  for (const auto& c : t_cache)
    if (c.mesh == id_ && weights(static_cast<std::size_t>(c.tri), x, y, hit)) return hit;
  const auto i = std::min(static_cast<std::int32_t>((x - x0_) / bs_), nbx_ - 1);
  const auto j = std::min(static_cast<std::int32_t>((y - y0_) / bs_), nby_ - 1);
  const auto b = static_cast<std::size_t>(i * nby_ + j);
  for (auto k = bucket_start_[b]; k < bucket_start_[b + 1]; ++k) {
    const auto t = static_cast<std::size_t>(bucket_tri_[static_cast<std::size_t>(k)]);
    if (weights(t, x, y, hit)) {
      t_cache[static_cast<std::size_t>(t_cache_next)] = {id_, static_cast<std::int32_t>(t)};
      t_cache_next = (t_cache_next + 1) % kCacheSize;
      return hit;
    }
  }
  return hit;
}

void TriMesh::weight_gradients(std::int32_t t, std::array<double, 3>& ddx,
                               std::array<double, 3>& ddy) const {
  const auto& a = affine_[static_cast<std::size_t>(t)];
  ddx = {-(a[0] + a[3]), a[0], a[3]};
  ddy = {-(a[1] + a[4]), a[1], a[4]};
}

MeshHit TriMesh::locate_brute_force(double x, double y) const {
  MeshHit hit;
  for (std::size_t t = 0; t < tri_.size(); ++t)
    if (weights(t, x, y, hit)) return hit;
  return hit;
}

}  // namespace ftsim
