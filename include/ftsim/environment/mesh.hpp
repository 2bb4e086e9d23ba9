#pragma once
// An unstructured 2-D mesh in ftsim's local metric frame (x north, y east, m): nodes, cells
// (triangles, quads, mixed polygons) and a spatial index for point location.
//
// Interpolation is linear on triangles: a triangle is interpolated barycentrically; a quad (or any
// convex polygon) is split into a fan of triangles from its first node (a quad 0-1-2-3 into 0-1-2
// and 0-2-3), so a field that is linear in space is reproduced exactly on every cell kind and the
// interpolant is continuous across cells (bilinear quads would not be continuous with their
// triangle neighbours in a mixed mesh). Orientation in the file is not trusted: each triangle is
// oriented anticlockwise in (east, north) on load.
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

/// Where a point fell: the triangle, its three nodes and their barycentric weights.
struct MeshHit {
  bool inside = false;
  std::int32_t triangle = -1;
  std::int32_t cell = -1;  // the source cell of the triangle
  std::array<std::int32_t, 3> nodes{};
  std::array<double, 3> weights{};
  /// Weighted sum of node values.
  double interpolate(const double* node_values) const {
    return weights[0] * node_values[nodes[0]] + weights[1] * node_values[nodes[1]] +
           weights[2] * node_values[nodes[2]];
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
  /// Node indices of triangle t.
  const std::array<std::int32_t, 3>& triangle_nodes(std::size_t t) const { return tri_[t]; }

  /// The triangle containing (x, y) (edges and vertices count as inside), using the per-thread
  /// cache and the bucket grid.
  MeshHit locate(double x, double y) const;
  /// Same by testing every triangle (the oracle for the tests).
  MeshHit locate_brute_force(double x, double y) const;
  /// d(weight_i)/dx and d(weight_i)/dy on triangle t (constant on a triangle).
  void weight_gradients(std::int32_t t, std::array<double, 3>& ddx,
                        std::array<double, 3>& ddy) const;

  double min_x() const { return x0_; }
  double min_y() const { return y0_; }
  double max_x() const { return x1_; }
  double max_y() const { return y1_; }

 private:
  bool weights(std::size_t t, double x, double y, MeshHit& hit) const;
  std::vector<double> x_, y_;
  std::vector<std::array<std::int32_t, 3>> tri_;
  std::vector<std::int32_t> tri_cell_;
  std::vector<std::array<double, 6>> affine_;  // l1 = a0 x + a1 y + a2, l2 = a3 x + a4 y + a5
  std::size_t n_cells_ = 0;
  // Bucket grid: nbx x nby buckets of size bs, from (x0_, y0_); CSR lists of triangles.
  double x0_ = 0, y0_ = 0, x1_ = 0, y1_ = 0, bs_ = 1;
  std::int32_t nbx_ = 1, nby_ = 1;
  std::vector<std::int32_t> bucket_start_, bucket_tri_;
  std::uint32_t id_ = 0;  // distinguishes meshes in the thread-local cache
};

}  // namespace ftsim
