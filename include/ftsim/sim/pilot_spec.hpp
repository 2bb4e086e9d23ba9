#pragma once
// Pilots are made from typed specs (PilotSpec). An autopilot file is read into one by the readers
// of pilotfile/pilot_registry.hpp; code that needs a pilot without a file (the manoeuvre
// commands, calibration, gain sweeps) builds the spec directly. No file format here: sim/ reads
// nothing (docs/architecture.md).
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ftsim/core/error.hpp"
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

class PilotSpec;
using PilotSpecPtr = std::shared_ptr<const PilotSpec>;

/// The control rate an autopilot file asks for (RunFreq, thesis Table 7.8) and where.
struct RunFrequency {
  double hz = 0;
  SourceLocation where;
  std::string written;  // the value as the file wrote it (for messages)
};

/// A typed autopilot specification (one kind per type_auto). Immutable once built; one spec can
/// make the pilots of many runs (batches, studies), each with its own context. A study or
/// autotune axis edits a copy (with_field); the file it came from is read once, at load.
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
  /// The spec as it reads on this ship: what a file's values mean only on a ship (a
  /// controllable-pitch propeller's toeren cell is a telegraph position) resolved, and the
  /// checks against the ship made with the file's line numbers. nullptr: the spec as it is.
  virtual PilotSpecPtr for_ship(const ShipModel&) const { return nullptr; }
  /// RunFreq of the file (the control rate), if it gives one.
  virtual std::optional<RunFrequency> run_frequency() const { return std::nullopt; }
  /// The editable scalar fields, by their names in the autopilot file (docs/autopilot.md).
  virtual std::vector<std::string> field_names() const { return {}; }
  /// A copy with field `name` (as in the file, case-insensitive) set to `value` given in `unit`
  /// ("" = the unit the file dialect assumes for that field), validated as the reader validates
  /// it. InputError (with a "did you mean") for a name the spec does not have.
  virtual PilotSpecPtr with_field(const std::string& name, double value,
                                  const std::string& unit = "") const;
};

}  // namespace ftsim
