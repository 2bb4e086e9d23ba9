#pragma once
// Building the Environment of a run: read_environment() turns a scenario's <environment> section
// into a typed EnvironmentSpec (strict: every field must be known, docs/environment.md), and
// make_environment() builds the Environment from the spec. Relative file names resolve against
// base_dir when the spec is read.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ftsim/environment/environment.hpp"
#include "ftsim/environment/environment_data.hpp"
#include "ftsim/environment/environment_spec.hpp"
#include "ftsim/io/xml_dialect.hpp"

namespace ftsim {

/// Fields understood (all optional): depth [m] (or ukc [%] with the ship draft) or a
/// <bathymetry type="grid|points|canal"> section, water_level [m] or a <water_level> series,
/// current_speed + current_direction_to (flowing TOWARDS) or a <current type="uniform|series|
/// grid"> section, wind_speed + wind_from (COMING FROM), rho. Unknown fields are InputErrors.
EnvironmentSpec read_environment(const io::XmlSection& sec, const std::string& base_dir);

/// Builds the environment of a spec; its meshes, grids and gauge records come from `data`
/// (scenario/resources.hpp shares them between runs). Without `data` every file is read anew.
std::unique_ptr<Environment> make_environment(const EnvironmentSpec& spec, const Particulars& ship,
                                              EnvironmentData& data);
std::unique_ptr<Environment> make_environment(const EnvironmentSpec& spec, const Particulars& ship);
/// Shorthand: make_environment(read_environment(sec, base_dir), ship).
std::unique_ptr<Environment> make_environment(const io::XmlSection& sec,
                                              const std::string& base_dir, const Particulars& ship);

/// Plan-view outline of the waterway, for plots: for a canal section the bank toes (bed edges)
/// and the waterline edges on both sides as polylines of (x north, y east) points; empty when the
/// environment has no canal.
std::vector<std::vector<std::pair<double, double>>> waterway_outline(const EnvironmentSpec& spec);

}  // namespace ftsim
