#pragma once
// Force components without a class of their own in a header: made from their typed
// coefficients (the ship-file readers in shipfile/ build those; docs/ship_file.md).
#include <cstddef>
#include <memory>

#include "ftsim/math/table.hpp"
#include "ftsim/model/bank_model.hpp"
#include "ftsim/model/ship_model.hpp"

namespace ftsim {

/// Ship-bank interaction, (B1)-(B5) of model/bank_model.hpp (bank_component.cpp).
std::unique_ptr<ForceComponent> make_bank_component(const BankCoefficients& c, const ShipModel& m);

/// Squat as a heave force and pitch moment (squat_component.cpp); `restoring` adds the
/// hydrostatic restoring, `damping_ratio` its heave/pitch damping (fraction of critical).
std::unique_ptr<ForceComponent> make_squat_component(const SquatCoefficients& c, bool restoring,
                                                     double damping_ratio, const ShipModel& m);

/// Windage (wind_component.cpp): areas (m2), the moment's length (m), and C_X, C_Y, C_N over
/// the apparent wind angle 0..pi (rad, coming from, relative to the bow).
struct WindageCoefficients {
  double frontal_area = 0, lateral_area = 0, length = 0;
  math::Table1D cx, cy, cn;
};
std::unique_ptr<ForceComponent> make_wind_component(WindageCoefficients c);

/// A bow / stern tunnel thruster (lateral_thruster.cpp) on the ship's propeller entry
/// `propeller` (0-based, kind bow or stern).
struct LateralThrusterCoefficients {
  std::size_t propeller = 0;
  double bollard_thrust = 0;   // N at max_rps
  math::Table1D speed_factor;  // effectiveness over U / u_jet (empty: 1)
};
std::unique_ptr<ForceComponent> make_lateral_thruster(LateralThrusterCoefficients c);

}  // namespace ftsim
