#pragma once
#include "ftsim/core/error.hpp"

namespace ftsim {

/// An approach speed the ship's propellers cannot hold (no self-propulsion rate or pitch within
/// its limits, sim/steady_state.hpp): an input error (exit 2), which the calibration's optimiser,
/// exploring ships where it happens, catches by its type.
class UnreachableSpeedError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace ftsim
