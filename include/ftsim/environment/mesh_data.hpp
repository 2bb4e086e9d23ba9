#pragma once
// Hydrodynamic model output on an unstructured mesh, in ftsim's local frame: the mesh, the bed
// depth at the nodes, and per time frame the water level and the depth-averaged current at the
// nodes. Read from UGRID-1.0 NetCDF (D-Flow FM map files included), the D-Flow FM network file,
// FVCOM NetCDF and TELEMAC SELAFIN (mesh_readers.cpp). docs/environment.md ("Meshes").
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ftsim/core/error.hpp"
#include "ftsim/environment/geo_frame.hpp"
#include "ftsim/environment/mesh.hpp"

namespace ftsim {

/// A mesh as a file gives it, before projection: coordinates in the file's CRS (GIS order),
/// cells 0-based, node (or face) values with NaN where the file has none (fill values, dry).
/// A field on faces (UGRID location = "face", a D-Flow FM bed at cell centres) holds one value
/// per cell, constant over the cell (the finite-volume cell value, a "tile"); a field on nodes is
/// interpolated in each cell by the cell's rule (mesh.hpp).
struct RawMesh {
  std::string format;  // "dflowfm_net", "ugrid", "fvcom", "selafin"
  std::string crs;     // from the file ("" = unknown)
  std::vector<double> x, y;
  std::vector<std::int32_t> cell_nodes, cell_offsets;
  std::vector<double> bed;    // depth below datum, positive DOWN (m); empty = none
  std::vector<double> times;  // frames read, s since 1970-01-01 UTC
  /// The file's first and last frame when a time window left frames out (MeshData::record_*).
  std::optional<std::pair<double, double>> record;
  std::vector<std::vector<double>> level;            // [frame][node] above datum (m)
  std::vector<std::vector<double>> u_east, v_north;  // [frame][node] m/s, flowing towards
  bool bed_on_faces = false, level_on_faces = false, current_on_faces = false;
  /// Frames whose times are relative to an unknown date (a SELAFIN file without a date record
  /// and no reference_date): the times are seconds from 0, and levels and currents refuse them.
  bool undated = false;
  std::string current_method;  // MeshData::current_method
  SourceLocation where;
};

struct MeshReadOptions {
  std::string format = "auto";     // auto | dflowfm_net | ugrid | fvcom | selafin
  std::string crs;                 // overrides the file's CRS; required when the file has none
  std::optional<GeoPoint> origin;  // frame origin; default: the nodes' centroid
  // UGRID variable names (defaults: the D-Flow FM map names when present).
  std::string bed_variable;    // bed level or depth at nodes
  std::string bed_positive;    // "up" (a level, negated) | "down" (a depth); default from file
  std::string level_variable;  // water level at nodes or faces
  std::string total_depth_variable;    // total water depth (level = depth - bed depth)
  std::string u_variable, v_variable;  // east / north velocity at nodes or faces
  // Or the current as a speed and a direction (D-Flow FM mesh2d_ucmag, mesh2d_ucdir), the
  // direction's convention "to" (where the flow goes) or "from", clockwise from north; default
  // from its standard_name (sea_water_velocity_to_direction / _from_direction), else refused.
  std::string speed_variable, direction_variable, direction_convention;
  // D-Flow FM's BedlevType (the .mdu's, 0 = not given): 1 the bed at cell centres (a face
  // variable, tiles); 3, 4, 5 tiles of the mean, min, max of the cell's node values; 6 the node
  // values interpolated in each cell. Not given: by the bed variable's location (node:
  // interpolated, face: tiles). docs/environment.md ("Cells").
  int bedlevtype = 0;
  // SELAFIN: the date of time 0 when the file has none (UTC s since 1970; NaN = not given).
  double reference_time = std::numeric_limits<double>::quiet_NaN();
  // The current's vertical rule for a layered file (FVCOM sigma layers; issue 23): "depth_mean"
  // (thickness-weighted over the water column), "surface" (the top layer) or "draft" (the mean
  // over 0..draft below the free surface, needs `draft`). A 2-D file has one value for all three.
  // The environment file's default is "draft" with the ship's draft (environment_loader.cpp).
  std::string current_depth = "depth_mean";
  double draft = std::numeric_limits<double>::quiet_NaN();  // m, for current_depth = "draft"
  // The time a caller will sample (absolute UTC s, [window_from, window_to]; issue 23 item 6):
  // only the frames that bracket it are read, i.e. from the last frame at or before window_from
  // to the first at or after window_to (a model output of days, read for a transit of hours).
  // Unbounded by default: every frame. Frames are read one at a time (a layered current is
  // reduced to its vertical rule frame by frame), so memory grows with the frames kept only.
  double window_from = -std::numeric_limits<double>::infinity();
  double window_to = std::numeric_limits<double>::infinity();
  bool windowed() const { return std::isfinite(window_from) || std::isfinite(window_to); }
};

/// The frames [first, last) of an increasing time axis that the window [from, to] needs: from
/// the last frame at or before `from` (else the first) to the first at or after `to` (else the
/// last). Every frame for an unbounded window.
struct FrameRange {
  std::size_t first = 0, last = 0;
  std::size_t size() const { return last - first; }
};
FrameRange frames_in_window(const std::vector<double>& times, double from, double to);

/// The values of MeshReadOptions::current_depth; InputError (with did-you-mean) for another.
void check_current_depth(const std::string& rule, const SourceLocation& where);

struct MeshData {
  std::shared_ptr<const TriMesh> mesh;
  LocalFrame frame;
  std::string crs, format, file;
  /// The PROJ operations that placed the nodes in the frame (LocalFrame::to_local), or "none"
  /// for crs="local".
  std::string crs_operation;
  /// Things a user must know about the data (e.g. frames too far apart for the tide): into the
  /// run's summary warnings and `ftsim mesh`'s output.
  std::vector<std::string> warnings;
  std::vector<double> bed;    // per node, depth below datum (m), finite on active cells
  std::vector<double> times;  // the frames read (MeshReadOptions::window_from/_to)
  /// The file's whole time axis (first, last frame; equal to times' ends without a window).
  double record_first = 0, record_last = 0;
  std::vector<std::vector<double>> level, u_north, v_east;  // [frame][node or cell]
  bool bed_on_faces = false, level_on_faces = false, current_on_faces = false;
  bool undated = false;  // RawMesh::undated
  /// What the current is (e.g. the depth mean of the sigma layers) for output descriptions.
  std::string current_method;
  /// How the bed is defined in a cell (for `ftsim mesh`, summary.json).
  std::string bed_rule;
  bool has_bed() const { return !bed.empty(); }
  bool has_level() const { return !level.empty(); }
  bool has_current() const { return !u_north.empty(); }
  /// Frame bracket for absolute time t: frames k, k+1 and the weight of k+1. SimulationError
  /// naming the record when t lies outside the time axis (a single frame is steady).
  void bracket(double t, std::size_t& k, double& w) const;
};

/// Read a mesh file (format detected from the content when "auto").
RawMesh read_raw_mesh(const std::string& path, const MeshReadOptions& opt);
/// Project to the local frame and build the index. Cells with any node lacking a bed value (or,
/// without a bed, a level) are left out of the index (dry / no data: outside the domain).
std::shared_ptr<const MeshData> build_mesh_data(RawMesh raw, const MeshReadOptions& opt,
                                                const std::string& file);
/// read + build (every call reads the file: scenario/resources.hpp keeps one copy per path and
/// options for the runs of a program).
std::shared_ptr<const MeshData> load_mesh(const std::string& path, const MeshReadOptions& opt);

}  // namespace ftsim
