#pragma once
// The environment of a run as a typed spec, read once from a scenario's <environment> section
// (docs/environment.md) or built in code (the manoeuvre commands, calibration, sweeps). Sweeps
// change one field of it and nothing else; make_environment() builds the Environment from it.
#include <optional>
#include <string>
#include <vector>

#include "ftsim/core/error.hpp"
#include "ftsim/environment/depth_field.hpp"
#include "ftsim/environment/mesh_data.hpp"
#include "ftsim/environment/raster_grid.hpp"
#include "ftsim/environment/series.hpp"

namespace ftsim {

/// A mesh file and how to read it (type="mesh" sections; docs/environment.md, "Meshes").
struct MeshSourceSpec {
  std::string file;  // resolved
  MeshReadOptions options;
};

/// <bathymetry type="grid|raster|points|canal|mesh">; file names already resolved.
struct BathymetrySpec {
  std::string type;     // grid, raster, points, canal, mesh
  std::string file;     // grid / raster / points
  MeshSourceSpec mesh;  // mesh
  GridReadOptions grid;
  RasterReadOptions raster;
  double cellsize = 0, radius = 0;  // points
  CanalSectionSpec canal;           // canal
  SourceLocation where;
};

/// <current type="uniform|series|grid|mesh">, or the uniform current_speed / current_direction_to.
struct CurrentSpec {
  std::string type;                    // uniform, series, grid, mesh
  MeshSourceSpec mesh;                 // mesh
  double speed = 0, direction_to = 0;  // uniform: m/s, rad (flowing TOWARDS, from north)
  TimeSeries series;                   // series: time -> (north, east) m/s
  std::string north_file, east_file;   // grid
  GridReadOptions grid;                // grid
  std::optional<TimeSeries> factor;    // grid: time -> factor
  SourceLocation where;
};

/// <water_level type="mesh|gauge">: a water level in space and absolute time.
struct WaterLevelFieldSpec {
  std::string type;                        // mesh, gauge
  MeshSourceSpec mesh;                     // mesh
  std::string file;                        // gauge: NOOS or CSV, resolved
  double celerity = 0;                     // gauge: m/s of the tidal wave (0 = no lag)
  double max_gap = 3600;                   // gauge: s
  std::optional<GeoPoint> gauge_position;  // gauge: overrides the NOOS header's
  /// gauge, celerity > 0: the lag's distance "channel" (along channel_axis, the default) or
  /// "straight" (the straight line to the gauge; only when asked for).
  std::string lag_rule = "channel";
  std::vector<double> axis_x, axis_y;  // the channel axis (local frame, m)
  std::string axis_source;             // where it came from (for the summary)
  SourceLocation where;
};

struct EnvironmentSpec {
  /// Uniform water: depth (m) or ukc (fraction of the draft: h = T (1 + ukc)); neither = deep.
  std::optional<double> depth;
  std::optional<double> ukc;
  std::optional<BathymetrySpec> bathymetry;  // exclusive with depth / ukc
  double water_level = 0;                    // m above the chart datum
  std::optional<TimeSeries> water_level_series;
  std::optional<WaterLevelFieldSpec> water_level_field;  // mesh or tide gauge (needs start_time)
  /// Absolute time (UTC s since 1970) of simulation time 0: set from the scenario's start_time;
  /// required by the mesh and gauge fields.
  std::optional<double> start_time;
  double water_level_offset = 0;  // m, added to every water level (a study's sweep axis)
  std::optional<CurrentSpec> current;
  double wind_speed = 0, wind_from = 0;  // m/s, rad (COMING FROM, from north)
  std::optional<double> rho;             // kg/m3; nullopt = the ship's design density
  SourceLocation where;                  // the <environment> section (or "command line")

  /// A uniform depth (m) or a uniform UKC (% of the draft), replacing only those fields. A spec
  /// with a bathymetry cannot take either (InputError naming `what`, e.g. "--ukc"): its depth
  /// varies in space, and a uniform depth would silently drop the waterway.
  void set_uniform_depth(std::optional<double> depth_m, std::optional<double> ukc_pct,
                         const std::string& what);
};

}  // namespace ftsim
