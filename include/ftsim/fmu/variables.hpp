#pragma once
// The variables of ftsim's FMI 2.0 co-simulation units (docs/embedding.md, "FMUs"): one table
// used both by `ftsim fmu` (it writes modelDescription.xml from it) and by the FMU's binary (it
// maps each value reference to a field of the C interface's structs), so the two cannot drift.
// The ship's outputs and the controller's inputs carry the same names (x_m, heading_rad, ...),
// and the controller's outputs the names of the ship's inputs (rudder_order_rad, ...): a master
// connects them by name. Only the standard library: the FMU's binary sees no other ftsim header.
#include <limits>
#include <string>
#include <vector>

#include "ftsim/c/ftsim.h"

namespace ftsim::fmu {

enum class Kind { ship, controller };
enum class Type { real, integer };
enum class Causality { input, output, parameter };

/// What a variable is in the C interface (with `index` for the per-rudder / per-propeller ones).
enum class Field {
  eta,           // ftsim_measurement::eta[index]
  nu,            // nu[index]
  nu_r,          // nu_r[index]
  rudder,        // rudder[index] (actual)
  rudder_limit,  // rudder_limit[index]
  rps,           // rps[index] (actual)
  pitch,         // pitch[index] (actual)
  depth,
  current_north,
  current_east,
  bank_port,
  bank_starboard,
  order_rudder,  // ftsim_orders::rudder[index]
  order_rps,     // rps[index]
  order_pitch,   // pitch[index]
  cross_track_error,
  heading_error,
  desired_heading,
  along_track,
  waypoint_index,
  finished,
  // parameters
  initial_eta,  // ship: eta[index] of the initial state
  initial_nu,   // ship: nu[index] of the initial state
  control_period,
  origin_x,
  origin_y,
};

struct Variable {
  std::string name;
  unsigned value_reference = 0;
  Type type = Type::real;
  Causality causality = Causality::output;
  Field field = Field::eta;
  int index = 0;
  std::string unit;  // "" for Integer variables
  std::string description;
  double start = 0;  // inputs and parameters
};

/// The sizes and start values a unit's table depends on.
struct Layout {
  int n_rudders = 1;
  int n_propellers = 1;
  bool has_pitch = false;
  // The ship's initial state (eta, nu, rudder, rps, pitch): the start values of the ship's
  // inputs and parameters and of the controller's inputs (zeros when unknown).
  double eta[6] = {0, 0, 0, 0, 0, 0};
  double nu[6] = {0, 0, 0, 0, 0, 0};
  double rudder[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  double rps[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  double pitch[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  // The environment at the ship (deep, still water, no banks when unknown).
  double depth = std::numeric_limits<double>::infinity(), current_north = 0, current_east = 0;
  double bank_port = std::numeric_limits<double>::infinity();
  double bank_starboard = std::numeric_limits<double>::infinity();
  double control_period = 0;  // controller: its parameter's start (0 = RunFreq)
};

/// The state and the environment sample of a measurement (the C interface's ship state) as the
/// layout's start values; sizes and control_period are left as they are.
void layout_from_state(const ftsim_measurement& m, Layout& l);

/// The unit's variables in the order of modelDescription.xml (value reference = position).
std::vector<Variable> variables(Kind kind, const Layout& layout);

/// The units of the tables (name, exponents of m, s, rad) for <UnitDefinitions>.
struct UnitDef {
  std::string name;
  int m = 0, s = 0, rad = 0;
};
std::vector<UnitDef> unit_definitions();

}  // namespace ftsim::fmu
