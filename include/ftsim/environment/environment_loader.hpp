#pragma once
// Building the Environment of a run from a scenario's <environment> section (or from the
// scenario's top-level depth/current/wind fields). Relative file names resolve against base_dir.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ftsim/environment/environment.hpp"
#include "ftsim/io/xml_dialect.hpp"

namespace ftsim {

/// Fields understood (all optional; docs/environment.md): depth [m] (or ukc [%] with the ship
/// draft) or a <bathymetry type="grid|points|canal"> section, water_level [m] or a
/// <water_level> series, current_speed + current_direction_to (flowing TOWARDS) or a
/// <current type="uniform|series|grid"> section, wind_speed + wind_from (COMING FROM), rho.
/// Formerly: depth, current_speed,
/// current_direction_to, wind_speed, wind_from, rho. Extended by the environment module
/// (bathymetry grids, canal sections, banks, current fields, water level series).
std::unique_ptr<Environment> make_environment(const io::XmlSection& sec,
                                              const std::string& base_dir, const Particulars& ship);

/// What a run adds to its environment: the absolute start time (UTC s since 1970; required by
/// the time-dependent mesh and tide-gauge fields, which are read at start_time + t) and a water
/// level offset (m, added everywhere; a study's sweep axis).
struct EnvironmentOptions {
  std::optional<double> start_time;
  double water_level_offset = 0.0;
};
/// Same with the run's options. Also understood (docs/environment.md, "Meshes"):
/// <bathymetry type="mesh" file= ...>, <current type="mesh" file= ...>, <water_level
/// type="mesh" file= ...> and <water_level type="gauge" file="x.noos|x.csv" ...>.
std::unique_ptr<Environment> make_environment(const io::XmlSection& sec,
                                              const std::string& base_dir, const Particulars& ship,
                                              const EnvironmentOptions& opt);

/// Plan-view outline of the waterway of an <environment> section, for plots: for a canal section
/// the bank toes (bed edges) and the waterline edges on both sides as polylines of (x north,
/// y east) points; empty when the environment has no canal.
std::vector<std::vector<std::pair<double, double>>> waterway_outline(const io::XmlSection& sec,
                                                                     const std::string& base_dir);

}  // namespace ftsim
