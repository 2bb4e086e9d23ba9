#pragma once
// The standard manoeuvres as scenarios built in memory: what `ftsim zigzag | turn | step | accel |
// stop` and the Python functions ftsim.zigzag() ... run (one implementation for both). Each
// builds the manoeuvre's typed spec (manoeuvres/manoeuvre_spec.hpp), checked like a file's when
// the pilot is made; autopilot_xml() writes it in the thesis dialect (docs/manoeuvres.md). Messages
// name the values by their command-line options (--rudder, ...), so the CLI and Python report a bad
// value in the same words.
#include <optional>
#include <string>
#include <vector>

#include "ftsim/scenario/scenario.hpp"

namespace ftsim {

struct ManoeuvreRequest {
  std::string kind;  // zigzag | turn | step | accel | stop
  std::string ship;  // ship folder, as given
  double speed_kn = 0;
  /// zigzag, turn, step: approach propeller rate (default self-propulsion); accel: the ordered
  /// rate (required); stop: the ordered rate (default 0, < 0 astern). One of the two at most.
  std::optional<double> rps, rpm;
  std::optional<double> depth, ukc;  // m, % of the draft (h = T (1 + UKC/100)); default deep
  double initial_heading_deg = 0;
  std::string integrator = "rk4";
  std::optional<double> dt, output_period, duration;  // s
  std::optional<double> rudder;    // deg: zigzag a (required), turn (35), step (10)
  std::optional<double> heading;   // deg: zigzag b (required)
  std::string side = "starboard";  // first rudder side (zigzag --first, turn / step --side)
  int executes = 5;                // zigzag: reversals before the run ends
  double end_heading = 540;        // turn: heading change that ends the run (deg)
  double end_speed = 0.1;          // stop: speed (m/s) at which the ship counts as stopped
};

/// The manoeuvre kinds: zigzag, turn, step, accel, stop.
const std::vector<std::string>& manoeuvre_kinds();

/// The scenario of a request (InputError for a bad value). Its autopilot_file is
/// `autopilot_file`, where the caller keeps the generated file (autopilot_xml()).
Scenario manoeuvre_scenario(const ManoeuvreRequest& r, const std::string& autopilot_file);

/// The scenario's pilot as an autopilot file of the thesis dialect (its spec's to_xml(), or the
/// autopilot section it was read from).
std::string autopilot_xml(const Scenario& s);

}  // namespace ftsim
