#pragma once
// Standard manoeuvres as typed specs, read from an autopilot file (thesis 10.2 dialect) whose
// type_auto is ZIGZAG, TURNINGCIRCLE, RUDDERSTEP, ACCELERATION or STOP. The file format is
// documented in docs/manoeuvres.md. All values are SI / radians here; the rudder angle is a
// magnitude and `side` says where it goes first (+1 starboard helm = internal delta > 0,
// -1 port). The thesis's signed `roerstand` (positive to PORT) is converted at this boundary.
// Each spec is a PilotSpec: the pilot and the KPI extractor are made from it, whether it was read
// from a file or built by code (`ftsim zigzag ...`, calibration), and to_xml() writes it back in
// the file dialect.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ftsim/core/units.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/model/ship_model.hpp"
#include "ftsim/pilotfile/pilot_registry.hpp"

namespace ftsim::manoeuvres {

/// What a file's rows and fields mean only on a ship, kept by a reader that had no ship (a
/// scenario is read before its ship is loaded): PilotSpec::for_ship resolves them (a
/// controllable-pitch propeller's toeren cell is a telegraph position) and checks them against
/// the ship with these lines. Empty for a spec built by code or read with the ship.
struct CommonSpecFromFile {
  bool toeren = false, roerstand = false;     // the tables are given
  std::vector<double> toeren_cells;           // each toeren cell as written
  std::vector<SourceLocation> toeren_where;   // ... and where
  SourceLocation toeren_table, rudder_table;  // the tables
  SourceLocation rudder_field;                // rudder_angle / roerstand (file empty: none)
  SourceLocation section;                     // the <autopilot> root
  std::optional<std::pair<double, SourceLocation>> rate;  // rps / rpm field: 1/s and where
  std::string rate_name;
};

/// Settings every manoeuvre file may carry (thesis 10.2.2.2 / 10.2.2.3 and the time limit).
struct CommonSpec {
  double start_time = 0.0;  // time of the rudder / engine order (s); straight approach before
  std::optional<double> duration;  // time limit (s): `duration`, or thesis `vaarlengte` x 0.1 s
  /// Propeller orders from the thesis `toeren` rows (1/s, one per propeller), if given.
  std::vector<double> rps;
  /// On a ship with controllable-pitch propellers (read with the ship) a CPP row's toeren cell is
  /// a telegraph position (thesis 10.2.2.2): per row the position (0 on a fixed-pitch row) and
  /// the pitch ratio P/D it orders (a fixed-pitch row: its design value, not read); `rps` holds
  /// the CPP's shaft rate there. Both empty when no row is a CPP's.
  std::vector<int> telegraph;
  std::vector<double> pitch;
  /// Initial rudder angles (internal convention, rad) and steering-gear status from the thesis
  /// rudder rows (nr_roer; roerstand; status), if given.
  std::vector<double> initial_rudder;
  std::vector<int> rudder_status;

  /// What a file's rows and fields mean only on a ship (CommonSpecFromFile, above).
  using FromFile = CommonSpecFromFile;
  std::optional<FromFile> file;
};

struct ZigzagSpec final : PilotSpec {
  CommonSpec common;
  double rudder = 0;          // a (rad, magnitude)
  double heading_change = 0;  // b (rad, magnitude)
  int side = +1;              // first rudder order: +1 starboard, -1 port
  int executes = 5;           // rudder reversals before the run ends
  std::string type() const override { return "ZIGZAG"; }
  std::unique_ptr<Pilot> make(const PilotContext& ctx) const override;
  std::string to_xml() const override;
  PilotSpecPtr for_ship(const ShipModel& ship) const override;
  std::vector<std::string> field_names() const override;
  PilotSpecPtr with_field(const std::string& name, double value,
                          const std::string& unit = "") const override;
};

struct TurningCircleSpec final : PilotSpec {
  CommonSpec common;
  double rudder = 0;  // rad, magnitude
  int side = +1;
  double end_heading_change = units::deg(540.0);  // the run ends at this heading change (rad)
  std::string type() const override { return "TURNINGCIRCLE"; }
  std::unique_ptr<Pilot> make(const PilotContext& ctx) const override;
  std::string to_xml() const override;
  PilotSpecPtr for_ship(const ShipModel& ship) const override;
  std::vector<std::string> field_names() const override;
  PilotSpecPtr with_field(const std::string& name, double value,
                          const std::string& unit = "") const override;
};

struct RudderStepSpec final : PilotSpec {
  CommonSpec common;
  double rudder = 0;  // rad, magnitude
  int side = +1;
  std::string type() const override { return "RUDDERSTEP"; }
  std::unique_ptr<Pilot> make(const PilotContext& ctx) const override;
  std::string to_xml() const override;
  PilotSpecPtr for_ship(const ShipModel& ship) const override;
  std::vector<std::string> field_names() const override;
  PilotSpecPtr with_field(const std::string& name, double value,
                          const std::string& unit = "") const override;
};

/// ACCELERATION: from the approach, set the propellers to `target_rps` and run to steady speed.
/// STOP: the same with target 0 (or astern, < 0), ending when the speed has dropped to end_speed.
/// On a ship with controllable-pitch propellers both need the toeren rows (a telegraph position:
/// the pitch ordered) and take no rate.
struct SpeedChangeSpec final : PilotSpec {
  CommonSpec common;
  bool stop = false;      // STOP (else ACCELERATION)
  double target_rps = 0;  // 1/s (negative = astern)
  /// A ship with controllable-pitch propellers: the pitch ratio ordered (from the toeren rows'
  /// telegraph position, thesis 10.2.2.2); target_rps is then the shaft rate.
  std::optional<double> target_pitch_ratio;
  double end_speed = 0.1;       // STOP: run ends when the speed through the water is below this
  double steady_accel = 1e-4;   // ACCELERATION: run ends when |du/dt| stays below this (m/s2)
  double steady_window = 60.0;  // ... for this long (s)
  std::string type() const override { return stop ? "STOP" : "ACCELERATION"; }
  std::unique_ptr<Pilot> make(const PilotContext& ctx) const override;
  std::string to_xml() const override;
  PilotSpecPtr for_ship(const ShipModel& ship) const override;
  std::vector<std::string> field_names() const override;
  PilotSpecPtr with_field(const std::string& name, double value,
                          const std::string& unit = "") const override;
};

/// The type_auto of a file, upper-case.
std::string manoeuvre_type(const io::XmlSection& file);

/// Readers: every field is validated (ranges, units, the rudder against the ship's limit);
/// unknown field names are errors naming the field and the known ones. Without a ship (the
/// registered readers, at a scenario's load) what needs the ship is kept in `common.file` and
/// resolved by for_ship; with a ship it is resolved at once.
ZigzagSpec read_zigzag(const io::XmlSection& file, const ShipModel* ship = nullptr);
TurningCircleSpec read_turning_circle(const io::XmlSection& file, const ShipModel* ship = nullptr);
RudderStepSpec read_rudder_step(const io::XmlSection& file, const ShipModel* ship = nullptr);
SpeedChangeSpec read_acceleration(const io::XmlSection& file, const ShipModel* ship = nullptr);
SpeedChangeSpec read_stop(const io::XmlSection& file, const ShipModel* ship = nullptr);

/// A standard manoeuvre file read without the ship, what needs the ship kept for for_ship (the
/// registered readers: a scenario's load).
PilotSpecPtr read_manoeuvre_for_later(const io::XmlSection& file);
/// A spec so read, resolved as a reader without a ship resolves it (nullptr: nothing kept).
PilotSpecPtr as_read_without_ship(const PilotSpec& spec);

/// The checks of a spec that need the ship (numbers of propeller orders and initial rudder angles,
/// the rudder magnitude against every rudder's limit, a propeller rate against the main propellers'
/// max_rps), for specs built by code; the readers make the same checks with the file's line
/// numbers.
void check_against_ship(const CommonSpec& c, std::optional<double> rudder,
                        std::optional<double> rps, const ShipModel& ship,
                        const SourceLocation& where);

/// The readers' range checks (rudder magnitude > 0, 0 < b < 180 deg, ...), for specs built by code.
void check_ranges(const ZigzagSpec& s, const SourceLocation& where);
void check_ranges(const TurningCircleSpec& s, const SourceLocation& where);
void check_ranges(const RudderStepSpec& s, const SourceLocation& where);
void check_ranges(const SpeedChangeSpec& s, const SourceLocation& where);
void check_rudder_magnitude(double rudder, const SourceLocation& where);

/// The spec of a standard manoeuvre behind a PilotSpec (nullptr if it is another kind).
template <class Spec>
const Spec* as(const PilotSpec& spec) {
  return dynamic_cast<const Spec*>(&spec);
}

/// Parse a side name: starboard/sb/stuurboord/stbd -> +1, port/bb/bakboord -> -1.
int parse_side(const std::string& text, const SourceLocation& where);

}  // namespace ftsim::manoeuvres
