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

const char* cell_rule_name(CellRule r) {
  switch (r) {
    case CellRule::barycentric:
      return "barycentric (triangle)";
    case CellRule::bilinear:
      return "bilinear (quad, inverse isoparametric map)";
    case CellRule::split_quad:
      return "linear on the split at the reflex node (non-convex cell)";
    case CellRule::centre_fan:
      return "linear on the fan from the vertex mean (polygon)";
    case CellRule::none:
      break;
  }
  return "none (outside)";
}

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
  cell_start_.assign(1, 0);
  cell_rule_.assign(n_cells_, CellRule::none);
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
    cell_node_.insert(cell_node_.end(), poly.begin(), poly.end());
    cell_start_.push_back(static_cast<std::int32_t>(cell_node_.size()));
    // The cell's rule: strictly convex (every corner turns left) or not.
    bool convex = true;
    for (std::size_t i = 0; i < poly.size() && convex; ++i) {
      const std::int32_t a = poly[i], bb = poly[(i + 1) % poly.size()],
                         cc = poly[(i + 2) % poly.size()];
      convex = cross(px(bb) - px(a), py(bb) - py(a), px(cc) - px(bb), py(cc) - py(bb)) >
               1e-12 * std::abs(area2);
    }
    cell_rule_[c] = k == 3    ? CellRule::barycentric
                    : !convex ? CellRule::split_quad
                    : k == 4  ? CellRule::bilinear
                              : CellRule::centre_fan;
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

bool TriMesh::in_triangle(std::size_t t, double x, double y, double& l1, double& l2) const {
  const auto& a = affine_[t];
  l1 = a[0] * x + a[1] * y + a[2];
  l2 = a[3] * x + a[4] * y + a[5];
  const double l0 = 1.0 - l1 - l2;
  constexpr double eps = -1e-12;
  return l0 >= eps && l1 >= eps && l2 >= eps;
}

void TriMesh::cell_weights(std::size_t t, double x, double y, double l1, double l2,
                           MeshHit& hit) const {
  const auto c = static_cast<std::size_t>(tri_cell_[t]);
  hit.inside = true;
  hit.triangle = static_cast<std::int32_t>(t);
  hit.cell = static_cast<std::int32_t>(c);
  hit.rule = cell_rule_[c];
  const std::int32_t* cn = cell_node_.data() + cell_start_[c];
  const int k = cell_start_[c + 1] - cell_start_[c];
  if (hit.rule == CellRule::barycentric || hit.rule == CellRule::split_quad) {
    // Linear on the location triangle (for a triangle cell: the cell itself).
    const auto& a = affine_[t];
    hit.count = 3;
    for (int i = 0; i < 3; ++i)
      hit.nodes[static_cast<std::size_t>(i)] = tri_[t][static_cast<std::size_t>(i)];
    hit.weights[0] = 1.0 - l1 - l2;
    hit.weights[1] = l1;
    hit.weights[2] = l2;
    hit.ddx[0] = -(a[0] + a[3]);
    hit.ddx[1] = a[0];
    hit.ddx[2] = a[3];
    hit.ddy[0] = -(a[1] + a[4]);
    hit.ddy[1] = a[1];
    hit.ddy[2] = a[4];
    return;
  }
  hit.count = k;
  for (int i = 0; i < k; ++i) hit.nodes[static_cast<std::size_t>(i)] = cn[i];
  if (hit.rule == CellRule::bilinear) {
    // p(xi, eta) = (1-xi)(1-eta) p0 + xi (1-eta) p1 + xi eta p2 + (1-xi) eta p3; Newton on
    // p(xi, eta) = (x, y) from the centre. A strictly convex quad has a positive Jacobian
    // everywhere in [0, 1]^2, so the root is unique and Newton converges from the centre.
    double X[4], Y[4];
    for (int i = 0; i < 4; ++i) {
      X[i] = x_[static_cast<std::size_t>(cn[i])];
      Y[i] = y_[static_cast<std::size_t>(cn[i])];
    }
    double xi = 0.5, eta = 0.5;
    double j11 = 0, j12 = 0, j21 = 0, j22 = 0;
    // Quadratic convergence: once a step is below 1e-10 (of the unit square), the next one would
    // be ~1e-20; 3-5 iterations on real cells.
    for (int it = 0; it < 30; ++it) {
      const double n0 = (1 - xi) * (1 - eta), n1 = xi * (1 - eta), n2 = xi * eta,
                   n3 = (1 - xi) * eta;
      const double rx = n0 * X[0] + n1 * X[1] + n2 * X[2] + n3 * X[3] - x;
      const double ry = n0 * Y[0] + n1 * Y[1] + n2 * Y[2] + n3 * Y[3] - y;
      // dp/dxi, dp/deta
      j11 = (1 - eta) * (X[1] - X[0]) + eta * (X[2] - X[3]);
      j12 = (1 - xi) * (X[3] - X[0]) + xi * (X[2] - X[1]);
      j21 = (1 - eta) * (Y[1] - Y[0]) + eta * (Y[2] - Y[3]);
      j22 = (1 - xi) * (Y[3] - Y[0]) + xi * (Y[2] - Y[1]);
      const double det = j11 * j22 - j12 * j21;
      const double dxi = (j22 * rx - j12 * ry) / det, deta = (-j21 * rx + j11 * ry) / det;
      xi -= dxi;
      eta -= deta;
      if (std::abs(dxi) + std::abs(deta) < 1e-10) break;
    }
    xi = std::clamp(xi, 0.0, 1.0);
    eta = std::clamp(eta, 0.0, 1.0);
    j11 = (1 - eta) * (X[1] - X[0]) + eta * (X[2] - X[3]);
    j12 = (1 - xi) * (X[3] - X[0]) + xi * (X[2] - X[1]);
    j21 = (1 - eta) * (Y[1] - Y[0]) + eta * (Y[2] - Y[3]);
    j22 = (1 - xi) * (Y[3] - Y[0]) + xi * (Y[2] - Y[1]);
    const double det = j11 * j22 - j12 * j21;
    const double N[4] = {(1 - xi) * (1 - eta), xi * (1 - eta), xi * eta, (1 - xi) * eta};
    const double dNxi[4] = {-(1 - eta), 1 - eta, eta, -eta};
    const double dNeta[4] = {-(1 - xi), -xi, xi, 1 - xi};
    for (std::size_t i = 0; i < 4; ++i) {
      hit.weights[i] = N[i];
      // [dN/dx, dN/dy] = J^-T [dN/dxi, dN/deta], J = [[j11, j12], [j21, j22]]
      hit.ddx[i] = (j22 * dNxi[i] - j21 * dNeta[i]) / det;
      hit.ddy[i] = (-j12 * dNxi[i] + j11 * dNeta[i]) / det;
    }
    return;
  }
  // centre_fan: the sub-triangle (m, v_i, v_i+1) with m the vertex mean.
  double mx = 0, my = 0;
  for (int i = 0; i < k; ++i) {
    mx += x_[static_cast<std::size_t>(cn[i])];
    my += y_[static_cast<std::size_t>(cn[i])];
  }
  mx /= k;
  my /= k;
  int best = 0;
  double best_min = -std::numeric_limits<double>::infinity();
  double bl[3] = {1, 0, 0}, gx[3] = {0, 0, 0}, gy[3] = {0, 0, 0};
  for (int i = 0; i < k; ++i) {
    const auto a = static_cast<std::size_t>(cn[i]), b = static_cast<std::size_t>(cn[(i + 1) % k]);
    const double xa = x_[a], ya = y_[a], xb = x_[b], yb = y_[b];
    const double det = (xa - mx) * (yb - my) - (xb - mx) * (ya - my);
    // barycentric of (x, y) in (m, a, b): la, lb
    const double a0 = (yb - my) / det, a1 = -(xb - mx) / det;
    const double b0 = -(ya - my) / det, b1 = (xa - mx) / det;
    const double la = a0 * (x - mx) + a1 * (y - my), lb = b0 * (x - mx) + b1 * (y - my);
    const double lm = 1 - la - lb;
    const double mn = std::min({la, lb, lm});
    if (mn > best_min) {
      best_min = mn;
      best = i;
      bl[0] = lm;
      bl[1] = la;
      bl[2] = lb;
      gx[1] = a0;
      gy[1] = a1;
      gx[2] = b0;
      gy[2] = b1;
      gx[0] = -(a0 + b0);
      gy[0] = -(a1 + b1);
    }
  }
  for (int i = 0; i < k; ++i) {
    hit.weights[static_cast<std::size_t>(i)] = bl[0] / k;
    hit.ddx[static_cast<std::size_t>(i)] = gx[0] / k;
    hit.ddy[static_cast<std::size_t>(i)] = gy[0] / k;
  }
  const auto ia = static_cast<std::size_t>(best), ib = static_cast<std::size_t>((best + 1) % k);
  hit.weights[ia] += bl[1];
  hit.ddx[ia] += gx[1];
  hit.ddy[ia] += gy[1];
  hit.weights[ib] += bl[2];
  hit.ddx[ib] += gx[2];
  hit.ddy[ib] += gy[2];
}

MeshHit TriMesh::locate(double x, double y) const {
  MeshHit hit;
  if (!(x >= x0_ && x <= x1_ && y >= y0_ && y <= y1_)) return hit;  // NaN lands here too
  double l1, l2;
  for (const auto& c : t_cache)
    if (c.mesh == id_ && in_triangle(static_cast<std::size_t>(c.tri), x, y, l1, l2)) {
      cell_weights(static_cast<std::size_t>(c.tri), x, y, l1, l2, hit);
      return hit;
    }
  const auto i = std::min(static_cast<std::int32_t>((x - x0_) / bs_), nbx_ - 1);
  const auto j = std::min(static_cast<std::int32_t>((y - y0_) / bs_), nby_ - 1);
  const auto b = static_cast<std::size_t>(i * nby_ + j);
  for (auto k = bucket_start_[b]; k < bucket_start_[b + 1]; ++k) {
    const auto t = static_cast<std::size_t>(bucket_tri_[static_cast<std::size_t>(k)]);
    if (in_triangle(t, x, y, l1, l2)) {
      cell_weights(t, x, y, l1, l2, hit);
      t_cache[static_cast<std::size_t>(t_cache_next)] = {id_, static_cast<std::int32_t>(t)};
      t_cache_next = (t_cache_next + 1) % kCacheSize;
      return hit;
    }
  }
  return hit;
}

MeshHit TriMesh::locate_brute_force(double x, double y) const {
  MeshHit hit;
  double l1, l2;
  for (std::size_t t = 0; t < tri_.size(); ++t)
    if (in_triangle(t, x, y, l1, l2)) {
      cell_weights(t, x, y, l1, l2, hit);
      return hit;
    }
  return hit;
}

}  // namespace ftsim
