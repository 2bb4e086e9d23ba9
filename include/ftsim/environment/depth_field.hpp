#pragma once
// Bathymetry: the bed depth below the chart datum as a function of earth position (x north,
// y east, m). Water depth = bed depth + water level. Implementations: a constant depth, a
// regular grid (ESRI ASCII .asc, or scattered x/y/depth points gridded by inverse-distance
// weighting), and a trapezoidal canal section swept along a centreline polyline.
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ftsim/core/error.hpp"

namespace ftsim {

struct BedQuery {
  bool inside = true;                                      // position inside the grid / waterway
  double depth = std::numeric_limits<double>::infinity();  // bed below datum (m); < 0 = land
};

/// Keel-level bank lines and toes found laterally from a point (distances > 0, infinity = none).
struct LateralBanks {
  double line_port = std::numeric_limits<double>::infinity();
  double line_starboard = std::numeric_limits<double>::infinity();
  double toe_port = std::numeric_limits<double>::infinity();
  double toe_starboard = std::numeric_limits<double>::infinity();
  double slope_port = 0.0, slope_starboard = 0.0;  // cot of the slope angle, 0 = vertical/unknown
};

class CanalSection;

class DepthField {
 public:
  virtual ~DepthField() = default;
  virtual BedQuery bed(double x, double y) const = 0;
  /// Heading (rad from north, clockwise) of the waterway axis near (x, y), if the field has one.
  virtual std::optional<double> axis_heading(double, double) const { return std::nullopt; }
  /// Whether the field has banks at all (a constant depth has none).
  virtual bool has_banks() const { return true; }
  /// Bed depths at lateral offsets `offsets` (m, > 0) to port and starboard of (x, y) along the
  /// direction perpendicular to `heading` (the axis heading or the ship's). Default: point queries;
  /// a point beyond the field's edge counts as open water (no bank; depth +inf).
  virtual void lateral_profile(double x, double y, double heading, const double* offsets,
                               std::size_t n, double* port, double* starboard) const;
  /// Where the bed depth first drops below `bed_threshold` (keel-level line) going laterally from
  /// (x, y), and where it first rises above the fairway (toe). Default: search with step `step` up
  /// to `range`, refined by bisection.
  virtual LateralBanks banks(double x, double y, double heading, double bed_threshold, double step,
                             double range) const;
  /// Whether banks() would find any line or toe (on either side): the same search without the
  /// bisections, stopping at the first crossing (an RK4 stage asks only whether a bank is there).
  virtual bool bank_within(double x, double y, double heading, double bed_threshold, double step,
                           double range) const;
  /// The canal section this field is, if it is one (its closed-form geometry serves a sample).
  virtual const CanalSection* canal() const { return nullptr; }
};

class ConstantDepth : public DepthField {
 public:
  explicit ConstantDepth(double depth) : depth_(depth) {}
  BedQuery bed(double, double) const override { return {true, depth_}; }
  bool has_banks() const override { return false; }

 private:
  double depth_;
};

/// Regular grid of bed depths. Node (i, j) is at north = north0 + i * cell, east = east0 + j *
/// cell (cell centres of an ESRI grid). Bilinear between nodes; the domain is the rectangle of
/// the nodes extended by half a cell (values clamped to the edge there). NODATA nodes are land
/// (bed at the datum, depth 0) so a ship sailing onto them grounds.
class DepthGrid : public DepthField {
 public:
  DepthGrid(double north0, double east0, double cell, std::size_t nrows, std::size_t ncols,
            std::vector<double> depth /* row-major, row i = north0 + i*cell */,
            const SourceLocation& where);
  BedQuery bed(double x, double y) const override;
  /// Bilinear value and its gradient (d/dx north, d/dy east) at (x, y).
  BedQuery value_gradient(double x, double y, double& d_dx, double& d_dy) const;
  double cell() const { return cell_; }
  std::size_t rows() const { return nrows_; }
  std::size_t cols() const { return ncols_; }
  /// The domain: the nodes' rectangle extended by half a cell (an ESRI grid's cell rectangles).
  double north_min() const { return north0_ - 0.5 * cell_; }
  double north_max() const { return north0_ + (static_cast<double>(nrows_) - 0.5) * cell_; }
  double east_min() const { return east0_ - 0.5 * cell_; }
  double east_max() const { return east0_ + (static_cast<double>(ncols_) - 0.5) * cell_; }

 private:
  double north0_, east0_, cell_;
  std::size_t nrows_, ncols_;
  std::vector<double> d_;
};

/// Options for reading grids.
struct GridReadOptions {
  double origin_north = 0.0;  // subtracted from the file's northing (yllcorner)
  double origin_east = 0.0;   // subtracted from the file's easting (xllcorner)
  bool elevation = false;     // file holds bed elevations (negative below datum): negate
};

/// ESRI ASCII grid: header ncols, nrows, xllcorner|xllcenter, yllcorner|yllcenter, cellsize,
/// [NODATA_value], then nrows rows of ncols values, the first row the NORTHERNMOST. The file's
/// x (easting) becomes ftsim y (east), its y (northing) ftsim x (north).
std::unique_ptr<DepthGrid> load_esri_ascii(const std::string& path,
                                           const GridReadOptions& opt = {});
/// Same from text (name used in messages).
std::unique_ptr<DepthGrid> parse_esri_ascii(const std::string& text, const std::string& name,
                                            const GridReadOptions& opt = {});

/// Scattered points, one per line "x y depth" (x north, y east, depth below datum, metres,
/// separated by spaces, tabs, commas or semicolons; '#' starts a comment). Gridded with cell size
/// `cell` over the points' bounding box by inverse-distance weighting (power 2) of the points
/// within `radius` of each node; a node with no point within the radius is NODATA (land).
std::unique_ptr<DepthGrid> load_xyz_points(const std::string& path, double cell, double radius);
std::unique_ptr<DepthGrid> grid_points(const std::vector<double>& x, const std::vector<double>& y,
                                       const std::vector<double>& depth, double cell, double radius,
                                       const SourceLocation& where);

/// A canal cross-section swept along a centreline polyline (x north, y east). Port/starboard are
/// as seen sailing from the first centreline point towards the last; e = lateral offset from the
/// axis, > 0 to starboard. The section is either trapezoidal (flat bed at `depth` over
/// |e| <= bottom_width/2, rising with slope 1 : slope_* = horizontal run per unit rise, 0 = a
/// vertical wall, continuing above the datum as land) or a general piecewise-linear profile of
/// (e, bed depth) points with non-decreasing e (equal e = a vertical step; beyond the ends: the end
/// segment extended if sloped, land if vertical). Outside the domain before the first / after the
/// last station.
struct CanalSectionSpec {
  std::vector<double> x, y;  // centreline polyline (>= 2 points)
  double bottom_width = 0;   // m (trapezoid)
  double depth = 0;          // bed depth below datum (m) (trapezoid)
  double slope_port = 0;     // run per rise (trapezoid)
  double slope_starboard = 0;
  std::vector<double> profile_e, profile_bed;  // general profile (used when not empty)
};

class CanalSection : public DepthField {
 public:
  CanalSection(CanalSectionSpec spec, const SourceLocation& where);
  BedQuery bed(double x, double y) const override;
  std::optional<double> axis_heading(double x, double y) const override;
  void lateral_profile(double x, double y, double heading, const double* offsets, std::size_t n,
                       double* port, double* starboard) const override;
  LateralBanks banks(double x, double y, double heading, double bed_threshold, double step,
                     double range) const override;
  bool bank_within(double x, double y, double heading, double bed_threshold, double step,
                   double range) const override;
  const CanalSection* canal() const override { return this; }
  const CanalSectionSpec& spec() const { return s_; }

  struct Station {
    bool inside = true;
    double along = 0;    // distance along the centreline (m)
    double lateral = 0;  // e, > 0 to starboard of the axis (m)
    double heading = 0;  // axis heading (rad)
  };
  Station project(double x, double y) const;
  /// Bed depth at lateral offset e from the axis.
  double bed_at_offset(double e) const;
  /// What banks() finds, in closed form for the piecewise-linear section: from lateral offset e
  /// outwards on each side, the first offset where the bed is shallower than `bed_threshold`
  /// (keel-level line), where it first rises from the bed at e (toe), and the slope between them;
  /// infinity beyond `range`.
  /// With toes = false only the bank lines (toes left at infinity, slopes at 0).
  LateralBanks banks_at(double e, double bed_threshold, double range, bool toes = true) const;
  /// Bed depths at e + offsets[k] (starboard) and e - offsets[k] (port) for ascending offsets,
  /// one walk over the profile per side (the values of bed_at_offset).
  void profile_at(double e, const double* offsets, std::size_t n, double* port,
                  double* starboard) const;
  double fairway_depth() const { return fairway_; }

 private:
  CanalSectionSpec s_;
  std::vector<double> pe_, pb_;                    // profile
  double fairway_ = 0;                             // deepest bed of the profile
  double bed_from(double e, std::size_t k) const;  // bed_at_offset given k = lower_bound(e)
  double first_below(double e0, int dir, double level, double range) const;
  std::vector<double> cum_;  // cumulative length at each vertex
  // Per centreline segment k: dx, dy, length (cum_[k + 1] - cum_[k]), its square, heading.
  struct Segment {
    double dx, dy, len, len2, heading;
  };
  std::vector<Segment> seg_;
  // Segment index for project(): a uniform grid over the centreline's bounding box (plus a
  // margin); each cell lists, in index order, the segments that can be the nearest one to a point
  // in the cell, so project() tests a few segments and still finds exactly the one a scan of all
  // would (points off the grid scan all).
  double gx0_ = 0, gy0_ = 0, gcell_ = 0;
  std::size_t gnx_ = 0, gny_ = 0;
  std::vector<std::uint32_t> gstart_, gseg_;
  void build_index();
};

}  // namespace ftsim
