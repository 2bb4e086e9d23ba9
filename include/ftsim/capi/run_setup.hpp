#pragma once
// What the C interface needs of a scenario or an autopilot file without running it: the run's
// settings, environment and steady approach as `ftsim run` makes them (scenario/scenario.cpp
// run_scenario; to be replaced by its prepare() step once that exists, issue 21), the control
// period of an autopilot file, and the edit of its speed table.
#include <memory>

#include "ftsim/environment/environment.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/model/ship_model.hpp"
#include "ftsim/scenario/scenario.hpp"
#include "ftsim/sim/simulation.hpp"
#include "ftsim/sim/steady_state.hpp"

namespace ftsim::capi {

struct RunSetup {
  SimConfig config;
  std::unique_ptr<Environment> environment;
  SteadyApproach approach;
};

/// The scenario's environment (with its start time and water-level offset).
std::unique_ptr<Environment> scenario_environment(const Scenario& s, const ShipModel& m);

/// The settings, environment and initial condition of run_scenario(s), with its checks.
RunSetup prepare_run(const Scenario& s, const ShipModel& m);

/// The control period `ftsim run` gives this autopilot on this ship when the scenario sets
/// neither dt nor control_period: dt * control_every from RunFreq (or the default tick).
double autopilot_period(const io::XmlSection& autopilot, const ShipModel& m);

/// Replace the autopilot's speed table (auto_positie / auto_snelheid) by one constant speed
/// (m/s). InputError if the autopilot has no speed control that reads it.
void set_constant_speed(io::XmlSection& autopilot, double speed);

}  // namespace ftsim::capi
