#pragma once
// An environment spec against the ship that sails it (docs/bad_inputs.md, "Plausibility at
// load"): what make_environment() cannot see from the particulars alone.
#include "ftsim/environment/environment_spec.hpp"
#include "ftsim/model/ship_model.hpp"

namespace ftsim {

/// InputError at the <environment> section: a current or wind beyond any the models cover
/// (also checked by make_environment), or a wind_speed on a ship without a wind component (the
/// wind would be dropped).
void check_environment_for_ship(const EnvironmentSpec& spec, const ShipModel& ship);

}  // namespace ftsim
