#include "ftsim/sim/pilot_spec.hpp"

namespace ftsim {

PilotSpecPtr PilotSpec::with_field(const std::string& name, double, const std::string&) const {
  throw InputError("a " + type() + " autopilot has no editable field '" + name + "'");
}

}  // namespace ftsim
