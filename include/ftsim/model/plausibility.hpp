#pragma once
// Plausibility of a loaded ship (docs/bad_inputs.md, "Plausibility at load"): C_B, L/B, radii
// of gyration, KG, xG, GM, Aw and the rudders' steering gear against physical ranges. The loader
// (load_ship) refuses a ship that fails one unless its <particulars> accepts the check by name
// (accept_implausible).
#include <string>
#include <vector>

#include "ftsim/model/ship_model.hpp"

namespace ftsim {

/// The checks the loaded ship fails: each one its file accepted (a ship failing another does not
/// load). Listed in every run's summary warnings.
std::vector<std::string> implausible_values(const ShipModel& m);

}  // namespace ftsim
