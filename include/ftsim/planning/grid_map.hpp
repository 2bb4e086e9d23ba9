#pragma once
// Grid maps for path planning (thesis 4.2.3): a regular grid of square cells, each navigable
// water or an obstacle, in the earth frame of docs/conventions.md (x north, y east, metres).
// Row i runs along x (north), column j along y (east); cell (i, j) spans
// [x0 + i h, x0 + (i+1) h] x [y0 + j h, y0 + (j+1) h].
// Sources: a greyscale image (dark = obstacle, light = water; the image's lower-left corner is
// the origin, x up the image, y to the right) or ftsim bathymetry (ESRI grid, scattered points,
// canal section, or a scenario's <environment>) with the navigability rule
//   water depth >= T (1 + UKC_min) + squat.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ftsim {
class DepthField;
}

namespace ftsim::planning {

struct Point {
  double x = 0;  // north (m)
  double y = 0;  // east (m)
};

struct GridMap {
  std::size_t rows = 0, cols = 0;
  double cell = 1.0;               // h (m)
  double x0 = 0, y0 = 0;           // south-west corner of cell (0, 0) (m)
  std::vector<std::uint8_t> free;  // 1 = navigable water, 0 = obstacle; index i * cols + j
  std::vector<double> depth;       // water depth per cell (m) for bathymetry maps, else empty
  std::string source;              // file it came from (messages)

  std::size_t size() const { return rows * cols; }
  std::size_t index(std::size_t i, std::size_t j) const { return i * cols + j; }
  /// Grid coordinates: cell (i, j) has its centre at (u, v) = (i, j).
  double u(double x) const { return (x - x0) / cell - 0.5; }
  double v(double y) const { return (y - y0) / cell - 0.5; }
  double x_of(double u_) const { return x0 + (u_ + 0.5) * cell; }
  double y_of(double v_) const { return y0 + (v_ + 0.5) * cell; }
  bool contains(const Point& p) const;
  /// The cell holding p (contains(p) must hold).
  std::size_t cell_of(const Point& p) const;
  bool is_free(const Point& p) const { return contains(p) && free[cell_of(p)] != 0; }
};

/// A greyscale / colour image (PNG, ...) read with OpenCV: pixels darker than `threshold`
/// (0..255, on the grey value) are obstacles. resolution = metres per pixel.
GridMap load_image_map(const std::string& path, double resolution, int threshold = 128);

struct Extent {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  // m
};

struct BathymetryMapOptions {
  double draft = 0;                   // T (m), required
  double ukc_min = 0;                 // minimum under-keel clearance as a fraction of T
  double squat = 0;                   // sinkage allowance at the planning speed (m)
  std::optional<double> water_level;  // constant level above datum (m); default: the file's
  double time = 0;                    // time for a water-level series of a scenario (s)
  std::optional<double> cell;         // planning cell (m); default: the grid's, or a canal's
                                      // bottom width / 12
  std::optional<Extent> extent;       // default: the bathymetry's own extent
};

/// Squat allowance by Barrass (2004) for open water, s = C_B V^2 / 100 (s in m, V in knots):
/// the "squat at the planning speed" of the navigability rule when no better value is known.
double barrass_open_water_squat(double block_coefficient, double speed_ms);

/// Rasterise a depth field: a cell is navigable where bed + water level >= T (1 + UKC_min) +
/// squat at its centre and the centre lies inside the field's domain.
GridMap bathymetry_map(const DepthField& field, double water_level, const Extent& extent,
                       double cell, const BathymetryMapOptions& opt, const std::string& name);

/// Read a bathymetry file (by its contents / extension: ESRI ASCII `.asc`, scattered points
/// `.xyz`/`.txt`/`.csv` (needs opt.cell), a canal-section XML, or a scenario XML whose
/// <environment> holds the bathymetry and water level) and rasterise it.
GridMap load_bathymetry_map(const std::string& path, const BathymetryMapOptions& opt);

}  // namespace ftsim::planning
