#pragma once
// Pilots are made from typed specs. An autopilot file (thesis 10.2) is read once, by the reader
// registered for its `type_auto` (thesis 10.2.2.1: standard manoeuvres ZIGZAG, TURNINGCIRCLE,
// RUDDERSTEP, ACCELERATION, STOP; COURSECONTROL, TRACKCONTROL and VOLG_BAAN), into a PilotSpec;
// code that needs a pilot without a file (the manoeuvre commands, calibration, gain sweeps)
// builds the spec directly. Each module registers its readers with a PilotRegistrar; the key is
// the upper-case type_auto value.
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

/// A typed autopilot specification (one kind per type_auto). Immutable once built; one spec can
/// make the pilots of many runs (batches, studies), each with its own context.
class PilotSpec {
 public:
  virtual ~PilotSpec() = default;
  /// The upper-case type_auto.
  virtual std::string type() const = 0;
  /// The pilot for one run. Checks what needs the ship (rudder limits, numbers of propellers
  /// and rudders) against ctx.model first.
  virtual std::unique_ptr<Pilot> make(const PilotContext& ctx) const = 0;
  /// The spec in the autopilot-file dialect, for specs built by code (written beside the
  /// results so the run can be repeated with `ftsim run`); empty when the spec came from a file.
  virtual std::string to_xml() const { return {}; }
};
using PilotSpecPtr = std::shared_ptr<const PilotSpec>;

/// Reads an autopilot file of one type_auto into its spec. ctx.model (if set) validates
/// against the ship with the file's line numbers; ctx.base_dir resolves relative paths.
using PilotReader =
    std::function<PilotSpecPtr(const io::XmlSection& file, const PilotContext& ctx)>;
using PilotRegistry = Registry<PilotReader>;
using PilotRegistrar = Registrar<PilotReader>;

/// Read an autopilot file into its typed spec (by its type_auto). Strict: a field no reader
/// consumed is an InputError naming it (io::reading).
PilotSpecPtr read_pilot_spec(const io::XmlSection& file, const PilotContext& ctx);

/// read_pilot_spec(file, ctx)->make(ctx).
std::unique_ptr<Pilot> make_pilot(const io::XmlSection& file, const PilotContext& ctx);

}  // namespace ftsim
