#pragma once
// One point of a mesh file sampled as `ftsim mesh --at` and `ftsim.Environment.sample` report it
// (docs/environment.md, "ftsim mesh"): the point placed in the local frame, its cell, the bed
// depth, water level, water depth, dry flag and current with the method that gave it.
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "ftsim/core/error.hpp"
#include "ftsim/environment/mesh_data.hpp"

namespace ftsim {

/// A point as given: x, y in `crs` (GIS order: x east or lon, y north or lat; "" = the file's
/// CRS, "local" = the local frame's metres, x east, y north); `t` an absolute time (UTC s since
/// 1970), or for an undated file the file's seconds; none = the first frame.
struct MeshPoint {
  double x = 0, y = 0;
  std::optional<double> t;
  std::string crs;
};

/// What sample_mesh_point found. The optionals are empty where the file has no such data, the
/// point is outside the mesh, or (levels, currents) the frames are undated.
struct MeshPointSample {
  std::string crs, crs_operation;  // the point's CRS and the operation that placed it
  double north = 0, east = 0;      // local frame (m)
  bool inside = false;
  int cell = -1, cell_nodes = 0;
  std::string rule;            // the cell's interpolation rule
  std::optional<double> time;  // the frame time sampled (absolute, or undated seconds)
  bool undated = false;        // MeshData::undated
  std::optional<double> bed_depth, water_level, water_depth;  // m (bed below datum, > 0 down)
  std::optional<bool> dry;                                    // water depth <= 0
  std::optional<double> current_north, current_east;          // m/s, flowing towards
  std::string bed_rule, current_method, note;
};

/// The vertical rule of a point query's current (`ftsim mesh --current-depth`): `given`, or
/// without one "draft" when a draft is given, else "depth_mean"; InputError at `where` for
/// another value.
std::string point_current_depth(const std::string& given, double draft,
                                const SourceLocation& where);

/// A TIME of the file: UTC text ("2024-05-23T03:00:00Z"), or seconds for an undated file.
/// InputError at `where` for anything else.
double parse_mesh_time(const MeshData& d, const std::string& text, const SourceLocation& where);

/// Sample `p` in `d`. InputError at `where`: a CRS PROJ cannot resolve or a point it cannot
/// transform, a geographic point against a local mesh; at `time_where`: a time outside the
/// file's frames. A point outside the mesh (or on a cell without data) is inside = false, not an
/// error.
MeshPointSample sample_mesh_point(const std::shared_ptr<const MeshData>& d, const MeshPoint& p,
                                  const SourceLocation& where, const SourceLocation& time_where);
MeshPointSample sample_mesh_point(const std::shared_ptr<const MeshData>& d, const MeshPoint& p,
                                  const SourceLocation& where);

/// The sample in the keys of `ftsim mesh --json` (its "points"): *_m, *_ms, SI; absent keys for
/// empty optionals; the time as UTC text (seconds when undated).
nlohmann::json to_json(const MeshPointSample& s);

}  // namespace ftsim
