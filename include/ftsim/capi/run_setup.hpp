#pragma once
// What the C interface needs of an autopilot file without running it: the environment of a
// scenario (the PMTC's predictions), the control period `ftsim run` gives the file, and the edit
// of its speed table. A ship model opened from a scenario is prepared by scenario/run_plan.hpp
// prepare(), as `ftsim run` prepares it.
#include <memory>

#include "ftsim/environment/environment.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/model/ship_model.hpp"
#include "ftsim/scenario/scenario.hpp"

namespace ftsim::capi {

/// The scenario's environment (with its start time and water-level offset).
std::unique_ptr<Environment> scenario_environment(const Scenario& s, const ShipModel& m);

/// The control period `ftsim run` gives this autopilot on this ship when the scenario sets
/// neither dt nor control_period: dt * control_every from RunFreq (or the default tick).
double autopilot_period(const PilotSpec& autopilot, const ShipModel& m);

/// Replace the autopilot's speed table (auto_positie / auto_snelheid) by one constant speed
/// (m/s). InputError if the autopilot has no speed control that reads it.
void set_constant_speed(io::XmlSection& autopilot, double speed);

}  // namespace ftsim::capi
