#pragma once
// Path planners of thesis 4.2.3 on a GridMap (docs/path_planning.md):
//   FMM   (Table 4.1)  speed 1 on water, 0 on obstacles; arrival time from the start;
//   FMS   (Table 4.2)  safety potential = distance from every obstacle cell (and from the map's
//                      edge), scaled to [0, 1], used as the speed (Gomez et al. 2013);
//   TFMS  (Table 4.3)  the safety potential saturated, eq. (4.10):
//                      V_s = rescale(min(scale(V), sat)) = min(D / D_max, sat) / sat,
//                      sat in [0, 1]; sat = 0 is FMM, sat = 1 is FMS;
//   ATFMS (Table 4.4)  TFMS plus the guidance range of Fig. 4.10: inside the disc of radius d
//                      around the start, every cell whose bearing from the start is more than
//                      theta_A off the initial heading Psi gets speed 0, so the front (and so the
//                      path) leaves the start inside the cone Psi +- theta_A (theta_A = r_max dt,
//                      eq. 4.11). The cone does not enter the safety potential: its edges are
//                      not obstacles to keep clear of.
// The path is found by gradient descent on the arrival time from the goal back to the start
// (sub-cell steps along the bilinearly interpolated gradient), then reduced to waypoints by
// Douglas-Peucker with a stated tolerance.
#include <string>
#include <vector>

#include "ftsim/core/error.hpp"
#include "ftsim/planning/fast_marching.hpp"
#include "ftsim/planning/grid_map.hpp"

namespace ftsim::planning {

enum class Method { fmm, fms, tfms, atfms };
std::string method_name(Method m);
/// "fmm" | "fms" | "tfms" | "atfms" (case-insensitive); InputError with "did you mean" else.
Method parse_method(const std::string& name);

/// Thesis Fig. 4.10: the guidance range (ATFMS).
struct GuidanceRange {
  double heading = 0;        // Psi (rad, from north, clockwise)
  double turning_angle = 0;  // theta_A (rad), half-angle of the cone
  double range = 0;          // d (m), radius of the cone
};

/// How the FMS safety potential (the distance from the obstacles) is computed: by fast marching
/// from every obstacle cell with unit speed (thesis Table 4.2, "FMM(M)"), or as OpenCV's exact
/// Euclidean distance transform of the map (the same quantity without the scheme's ~1 % error,
/// and some 40 times faster on a large map; the default).
enum class SafetyDistance { edt, fmm };

struct PlanOptions {
  Method method = Method::tfms;
  SafetyDistance safety = SafetyDistance::edt;
  double saturation = 0.8;  // TFMS / ATFMS, in [0, 1]
  GuidanceRange guidance;   // ATFMS
  FmmOptions fmm;           // order and stencil of both marches
  double step = 0.25;       // gradient-descent step (cells)
  double tolerance = -1;    // Douglas-Peucker tolerance (m); < 0 = one cell
  bool bend_radii = false;  // fill the waypoints' bend radii
};

/// The named planning failures (InputError: the request cannot be planned as given).
class PlanningError : public InputError {
 public:
  enum class Kind {
    start_off_map,
    goal_off_map,
    start_on_obstacle,
    goal_on_obstacle,
    unreachable_goal
  };
  PlanningError(Kind kind, const std::string& message);
  Kind kind() const { return kind_; }
  static std::string name(Kind k);

 private:
  Kind kind_;
};

struct Waypoint {
  double x = 0, y = 0;
  double radius = 0;  // bend radius (m), 0 = none
};

struct PlanResult {
  Method method = Method::tfms;
  std::vector<double> safety;   // scale(V) = D / D_max in [0, 1] (FMS family), else empty
  std::vector<double> speed;    // the speed map of the final march
  std::vector<double> arrival;  // arrival time T from the start (m / unit speed)
  std::vector<Point> path;      // dense gradient-descent path, start -> goal
  std::vector<Waypoint> waypoints;
  double tolerance = 0;           // Douglas-Peucker tolerance used (m)
  double path_length = 0;         // m
  double length = 0;              // waypoint track length (m)
  double path_min_clearance = 0;  // m to the nearest obstacle cell (inf = no obstacle)
  double min_clearance = 0;       // the same along the waypoint track
};

/// Distance (m) from every cell centre to the nearest obstacle cell centre (0 on obstacles), the
/// FMS safety potential before scaling: by fast marching from all obstacle cells with unit speed
/// or by the exact Euclidean distance transform. The map's edge counts as an obstacle one cell
/// beyond the edge cells (a path keeps off the edge of the known world, as off a wall).
std::vector<double> obstacle_distance(const GridMap& map, const FmmOptions& opt,
                                      SafetyDistance how = SafetyDistance::fmm);

/// The speed map of a method (before the guidance range) from the map and its obstacle distance.
std::vector<double> method_speed(const GridMap& map, Method m, double saturation,
                                 const std::vector<double>& distance,
                                 std::vector<double>* safety = nullptr);

/// Apply the guidance range of Fig. 4.10 to a speed map (speed 0 outside the cone, within d).
void apply_guidance_range(const GridMap& map, const Point& start, const GuidanceRange& g,
                          std::vector<double>& speed);

/// Gradient descent on T from the goal to the start; the result runs start -> goal.
std::vector<Point> descend(const GridMap& map, const std::vector<double>& arrival,
                           const Point& start, const Point& goal, double step_cells);

/// Douglas-Peucker reduction of a polyline: every dropped point lies within `tolerance` of the
/// kept segment it falls on. The end points are kept.
std::vector<Point> douglas_peucker(const std::vector<Point>& pts, double tolerance);

/// Bend radii for waypoints: the arc tangent to both legs at half the shorter leg from the
/// vertex, R = a / tan(delta / 2); 0 at the ends and where the track is straight.
void fill_bend_radii(std::vector<Waypoint>& w);

/// Minimum clearance (m) of a polyline from the obstacle cells (Euclidean distance transform
/// of the map, sampled every quarter cell): distance to the nearest obstacle cell's edge,
/// within half a cell. +inf if the map has no obstacle.
double min_clearance(const GridMap& map, const std::vector<Point>& polyline);

double polyline_length(const std::vector<Point>& pts);

/// Plan a path from start to goal. PlanningError if the start or the goal is off the map or on
/// an obstacle, or the goal cannot be reached; InputError for bad options.
PlanResult plan(const GridMap& map, const Point& start, const Point& goal, const PlanOptions& opt);

}  // namespace ftsim::planning
