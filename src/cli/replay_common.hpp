#pragma once
// Shared by `ftsim replay` and `ftsim regression --records`: the column-mapping options, the
// environment of a replay and the JSON of its errors.
#include <array>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>

#include "ftsim/analysis/replay.hpp"
#include "ftsim/environment/environment.hpp"
#include "ftsim/model/ship_model.hpp"

namespace ftsim::cli {

/// (mapping key, option, help) of the column options.
inline const std::array<std::tuple<std::string, std::string, std::string>, 11> kMappingOptions = {{
    {"time", "--time", "time column NAME[:s]"},
    {"x", "--x", "north position column NAME[:m] (midship, earth frame)"},
    {"y", "--y", "east position column NAME[:m]"},
    {"heading", "--heading", "heading column NAME[:rad|deg] (from north, clockwise)"},
    {"u", "--u", "surge speed column NAME[:m/s|kn] (body, over ground)"},
    {"v", "--v", "sway speed column NAME[:m/s|kn] (body, to starboard)"},
    {"r", "--r", "yaw rate column NAME[:rad/s|deg/s] (clockwise)"},
    {"rudder", "--rudder", "rudder angle column NAME[:rad|deg] (the actual angle)"},
    {"rps", "--rps", "propeller rate column NAME[:rps|rpm]"},
    {"wind_speed", "--wind-speed", "optional true wind speed column NAME[:m/s|kn]"},
    {"wind_from", "--wind-from",
     "optional true wind direction column NAME[:rad|deg] (COMING FROM)"},
}};

/// Deep water at the ship's density, or the <environment> file given.
std::unique_ptr<Environment> replay_environment(const std::string& file, const ShipModel& ship);

/// summary.json of a replay: the whole-record errors at the top level, "window" for --from/--to.
nlohmann::json replay_json(const analysis::ReplayResult& r, const std::string& record,
                           const std::string& ship);
nlohmann::json errors_json(const analysis::ReplayErrors& e);

}  // namespace ftsim::cli
