#pragma once
// Pilots are created from the autopilot file's `type_auto` (thesis 10.2.2.1): standard
// manoeuvres (ZIGZAG, TURNINGCIRCLE, RUDDERSTEP, ACCELERATION, STOP, ...), COURSECONTROL,
// TRACKCONTROL and VOLG_BAAN. Each module registers its types with a PilotRegistrar; the key
// is the upper-case type_auto value.
#include <functional>
#include <memory>
#include <string>

#include "ftsim/core/registry.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/model/ship_model.hpp"
#include "ftsim/sim/pilot.hpp"

namespace ftsim {

class Environment;

struct PilotContext {
  const ShipModel* model = nullptr;
  const Environment* environment = nullptr;  // the run's environment (model-based pilots)
  int jobs = 1;          // threads a pilot may use for its own work (PMTC candidates); 1 = serial
  std::string base_dir;  // folder of the autopilot file (relative paths resolve here)
  double approach_speed = 0.0;   // m/s through the water at the start of the run
  double approach_rps = 0.0;     // self-propulsion (or given) rate at the start (1/s)
  double initial_heading = 0.0;  // rad
};

using PilotFactory =
    std::function<std::unique_ptr<Pilot>(const io::XmlSection& file, const PilotContext& ctx)>;
using PilotRegistry = Registry<PilotFactory>;
using PilotRegistrar = Registrar<PilotFactory>;

/// Create the pilot an autopilot file describes (by its type_auto).
std::unique_ptr<Pilot> make_pilot(const io::XmlSection& file, const PilotContext& ctx);

}  // namespace ftsim
