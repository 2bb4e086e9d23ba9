#pragma once
// A 2-D fast marching solver of the Eikonal equation |grad T| V = 1 (thesis 4.2.3.1, eqs.
// 4.1-4.9; Sethian 1996, 1999) on a regular grid of square cells. Upwind differences of first
// or second order (Sethian 1999, ch. 8), a binary min-heap of trial cells with decrease-key,
// and a 4-neighbour stencil or the 8-neighbour multi-stencil of Hassouna & Farag (2007): the
// axis stencil and the diagonal stencil (spacing h sqrt 2) are both solved and the smaller
// arrival time is kept.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ftsim::planning {

struct FmmOptions {
  int order = 2;       // 1 or 2 (second order falls back to first where the upwind is short)
  int neighbours = 4;  // 4 or 8
};

/// A cell whose arrival time is given (frozen before the march starts).
struct FmmSource {
  std::size_t index = 0;  // i * cols + j
  double time = 0;
};

/// Sources are frozen even on impassable cells (the obstacle cells of a distance map).
/// Arrival times T (row-major, index i * cols + j; i along x, j along y) for the propagation
/// speed `speed` (same layout; <= 0 = impassable, T = +inf there and wherever the front cannot
/// reach) from the frozen `sources`, with cell size h (T in units of h / speed).
/// Throws std::invalid_argument on inconsistent sizes or options.
std::vector<double> fast_marching(std::size_t rows, std::size_t cols, double h,
                                  const std::vector<double>& speed,
                                  const std::vector<FmmSource>& sources,
                                  const FmmOptions& opt = {});

/// Sources for a point at grid coordinates (u, v) (cell (i, j) has its centre at u = i, v = j):
/// every passable cell within `radius` cells of the point gets the straight-line time
/// |p - c| h / V(c) (exact for a locally uniform speed), the usual way to start a march from a
/// point without the first-order error of a one-cell source (3 cells: the second-order scheme
/// is then within 1.5 % of the Euclidean distance beyond 5 cells, tests/unit/planning).
std::vector<FmmSource> point_sources(std::size_t rows, std::size_t cols, double h,
                                     const std::vector<double>& speed, double u, double v,
                                     double radius = 3.0);

}  // namespace ftsim::planning
