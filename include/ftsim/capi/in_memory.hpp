#pragma once
// The C interface's handles (include/ftsim/c/ftsim.h) opened from what a C++ caller already has
// in memory: a scenario read or built (a manoeuvre, a dict) and a ship model edited in memory
// (tables scaled, shipfile/ship_loader.hpp's load_ship with a reader). The Python module's
// ftsim.Simulation and ftsim.Controller (python/src/native.cpp) open their handles here, so they
// run the very code of the C interface. Not part of the C ABI (C++ types; not exported by
// libftsim.so.0, src/capi/ftsim.map).
#include <memory>
#include <string>

#include "ftsim/c/ftsim.h"
#include "ftsim/model/ship_model.hpp"
#include "ftsim/scenario/scenario.hpp"

namespace ftsim::capi {

/// ftsim_ship_open_scenario for a scenario already read; `ship` (may be null) is the model of the
/// scenario's ship folder instead of the one loaded from it. On an error *out is null and
/// `message` says why.
ftsim_status ship_open(const Scenario& s, std::shared_ptr<const ShipModel> ship, ftsim_ship** out,
                       std::string& message);

/// ftsim_controller_open with the controller's ship model given (loaded, or edited in memory)
/// instead of a ship folder.
ftsim_status controller_open(const std::string& autopilot_file,
                             std::shared_ptr<const ShipModel> ship,
                             const ftsim_controller_options* options, ftsim_controller** out,
                             std::string& message);

/// Why the ship handle's run ended ("" while it goes on): grounding, bank contact, ...
std::string ship_end_reason(const ftsim_ship* h);

}  // namespace ftsim::capi
