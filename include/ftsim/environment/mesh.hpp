#pragma once
// An unstructured 2-D mesh in ftsim's local metric frame (x north, y east, m): nodes, cells
// (triangles, quads, mixed polygons) and a spatial index for point location.
//
// Interpolation follows the cell: a triangle is interpolated barycentrically (linear); a convex
// quad bilinearly, through the inverse of its isoparametric map (the (xi, eta) in [0, 1]^2 whose
// bilinear image is the point, by Newton's method); a non-convex quad (no bilinear map onto it)
// linearly on the two triangles that split it at its reflex node (the only split inside it); a
// polygon of 5..8 nodes linearly on the fan of triangles from its vertex mean, whose value is the
// mean of the node values. Each rule reproduces a linear field exactly and reduces to linear
// interpolation between the two nodes along a cell edge, so the interpolant is continuous across
// cells of every kind. Orientation in the file is not trusted: each cell is oriented
// anticlockwise in (east, north) on load. docs/environment.md ("Cells").
//
// Point location: a bucket grid over the triangles' bounding boxes (about two triangles per
// bucket), plus a small per-thread cache of the last triangles found, so consecutive queries of
// the same run (bow, midship, stern of successive right-hand-side evaluations) usually cost one
// point-in-triangle test. The mesh is immutable after construction and shared read-only between
// threads (the cache is thread_local).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ftsim/core/error.hpp"

namespace ftsim {

/// How a point's value was interpolated in its cell.
enum class CellRule : std::uint8_t { none, barycentric, bilinear, split_quad, centre_fan };
const char* cell_rule_name(CellRule r);

/// Where a point fell: the cell, its nodes and their interpolation weights at the point, and the
/// weights' gradients d/dx, d/dy there.
struct MeshHit {
  static constexpr int kMaxNodes = 8;
  bool inside = false;
  std::int32_t triangle = -1;  // the location triangle
  std::int32_t cell = -1;      // the source cell
  CellRule rule = CellRule::none;
  int count = 0;  // nodes of the cell
  std::array<std::int32_t, kMaxNodes> nodes{};
  std::array<double, kMaxNodes> weights{}, ddx{}, ddy{};
  /// Weighted sum of node values.
  double interpolate(const double* node_values) const {
    double v = 0;
    for (int i = 0; i < count; ++i)
      v += weights[static_cast<std::size_t>(i)] * node_values[nodes[static_cast<std::size_t>(i)]];
    return v;
  }
  /// d/dx and d/dy of the interpolant of node values at the point.
  void gradient(const double* node_values, double& gx, double& gy) const {
    gx = gy = 0;
    for (int i = 0; i < count; ++i) {
      const double v = node_values[nodes[static_cast<std::size_t>(i)]];
      gx += ddx[static_cast<std::size_t>(i)] * v;
      gy += ddy[static_cast<std::size_t>(i)] * v;
    }
  }
};

class TriMesh {
 public:
  /// x (north), y (east) of the nodes; cells as a flat list of node indices (0-based) with
  /// offsets (cell c = nodes[offsets[c] .. offsets[c+1])). Cells of fewer than 3 or more than
  /// 8 nodes, node indices out of range, repeated nodes in a cell, degenerate (zero-area) or
  /// non-convex cells: InputError at `where` naming the cell. `active[c] = false` leaves a cell
  /// out of the index (dry or missing data); empty = all active.
  TriMesh(std::vector<double> x, std::vector<double> y, const std::vector<std::int32_t>& cell_nodes,
          const std::vector<std::int32_t>& cell_offsets, const SourceLocation& where,
          const std::vector<bool>& active = {});

  std::size_t nodes() const { return x_.size(); }
  std::size_t cells() const { return n_cells_; }
  std::size_t triangles() const { return tri_.size(); }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  /// Node indices of cell c (oriented anticlockwise in east, north) and its rule.
  std::vector<std::int32_t> cell_nodes(std::size_t c) const {
    return {cell_node_.begin() + cell_start_[c], cell_node_.begin() + cell_start_[c + 1]};
  }
  /// Node indices of location triangle t.
  const std::array<std::int32_t, 3>& triangle_nodes(std::size_t t) const { return tri_[t]; }

  /// The triangle containing (x, y) (edges and vertices count as inside), using the per-thread
  /// cache and the bucket grid.
  MeshHit locate(double x, double y) const;
  /// Same by testing every triangle (the oracle for the tests).
  MeshHit locate_brute_force(double x, double y) const;

  double min_x() const { return x0_; }
  double min_y() const { return y0_; }
  double max_x() const { return x1_; }
  double max_y() const { return y1_; }

 private:
  bool in_triangle(std::size_t t, double x, double y, double& l1, double& l2) const;
  /// The cell's weights at (x, y), a point of its location triangle t (barycentric l1, l2).
  void cell_weights(std::size_t t, double x, double y, double l1, double l2, MeshHit& hit) const;
  std::vector<double> x_, y_;
  std::vector<std::array<std::int32_t, 3>> tri_;
  std::vector<std::int32_t> tri_cell_;
  std::vector<std::array<double, 6>> affine_;  // l1 = a0 x + a1 y + a2, l2 = a3 x + a4 y + a5
  std::size_t n_cells_ = 0;
  std::vector<std::int32_t> cell_start_, cell_node_;  // every cell, oriented (CSR)
  std::vector<CellRule> cell_rule_;
  // Bucket grid: nbx x nby buckets of size bs, from (x0_, y0_); CSR lists of triangles.
  double x0_ = 0, y0_ = 0, x1_ = 0, y1_ = 0, bs_ = 1;
  std::int32_t nbx_ = 1, nby_ = 1;
  std::vector<std::int32_t> bucket_start_, bucket_tri_;
  std::uint32_t id_ = 0;  // distinguishes meshes in the thread-local cache
};

}  // namespace ftsim
