#pragma once
// Steady straight running: the self-propulsion propeller rate for a speed and water depth, and
// the initial condition of a manoeuvre (steady approach: u given, v = r = 0, heave and pitch in
// equilibrium = squat, propellers at the self-propulsion rate unless given). Thesis 6.6.1/6.6.2.
#include <optional>

#include "ftsim/environment/environment.hpp"
#include "ftsim/model/ship_model.hpp"
#include "ftsim/sim/simulation.hpp"

namespace ftsim {

/// Surge acceleration of the ship at speed u (straight, v = r = 0) with all main propellers at
/// rps (a ship with controllable-pitch propellers: at their shaft rate and pitch ratio `rps`).
double surge_acceleration(const ShipModel& m, const Environment& env, const RigidState& s,
                          double rps);

/// The propeller rate (all propellers equal, 1/s) at which the ship holds speed u (through the
/// water) straight ahead. SimulationError if no rate up to max_rps reaches u; InputError for a
/// ship with controllable-pitch propellers (see self_propulsion_pitch).
double self_propulsion_rps(const ShipModel& m, const Environment& env, double u,
                           double heading = 0.0, double x0 = 0.0, double y0 = 0.0);

/// A ship with controllable-pitch main propellers at their shaft rate: the pitch ratio P/D (all
/// equal, searched between min(0, the smallest telegraph pitch) and the largest telegraph pitch)
/// at which it holds speed u straight ahead. A CPP can hold any pitch in that range: the
/// approach is at this pitch, not at a telegraph position.
double self_propulsion_pitch(const ShipModel& m, const Environment& env, double u,
                             double heading = 0.0, double x0 = 0.0, double y0 = 0.0);

struct SteadyApproach {
  InitialCondition init;
  double rps = 0;                     // propeller rate used (a CPP ship: the shaft rate)
  std::optional<double> pitch_ratio;  // a CPP ship: the self-propulsion pitch ratio
  double sinkage = 0;                 // z at equilibrium (m)
  double trim_angle = 0;              // theta at equilibrium (rad)
};

/// Steady approach at speed u (m/s through the water) on heading psi at (x0, y0).
/// rps: given rate, or nullopt to use the self-propulsion rate. A ship with controllable-pitch
/// propellers starts at its self-propulsion pitch (a given rate is an InputError).
SteadyApproach steady_approach(const ShipModel& m, const Environment& env, double u,
                               std::optional<double> rps = std::nullopt, double heading = 0.0,
                               double x0 = 0.0, double y0 = 0.0);

}  // namespace ftsim
