#pragma once
// Replay of a free-running record (sea trial, pond test, logged manoeuvre): the recorded rudder
// angle and propeller rate drive the ship from the record's measured initial state, and the
// simulated motion is compared with the measured one (`ftsim replay`, docs/replay.md).
//
// The record is a CSV time series; its columns are named by a mapping (`--x 'x_position_mid
// [m]'`, `--heading 'psi_hat [rad]:rad'`, ...): each entry is NAME or NAME:UNIT, SI when no unit
// is given. Earth frame x north, y east, heading from north clockwise, body u forward, v
// starboard, r clockwise (docs/conventions.md); rudder positive = starboard helm unless the
// mapping says the record's sign is the other one (rudder_positive_port).
//
// The recorded rudder angle is the ACTUAL angle, not an order: at every control tick t the pilot
// orders the angle recorded at t + dt + (the gear's dead time), so the steering gear, which moves
// linearly within a tick, reaches the recorded angle at t + dt. The gear's rate limit and clamp
// stay in force: where the record's rudder moves faster than the ship's max_rate (or beyond
// max_angle) the simulated rudder lags, and the result carries a warning with the number of
// such ticks (the simulated rudder is in the output beside the recorded one). The propeller rate
// is applied the same way (the engine's rate limit, if the ship file has one, likewise).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ftsim/core/error.hpp"
#include "ftsim/environment/environment.hpp"
#include "ftsim/model/ship_model.hpp"
#include "ftsim/record/record.hpp"

namespace ftsim::analysis {

/// What a mapped column measures (sets the units it may be given in).
enum class Quantity { Time, Length, Angle, AngularRate, Speed, Rate };

/// A column of the record: its header name and the factor to SI.
struct ColumnRef {
  std::string name;
  std::string unit;    // as given ("" = SI)
  double to_si = 1;    // value_SI = value * to_si
  std::string option;  // the mapping entry it came from ("--heading"), for messages
};

/// "NAME" or "NAME:UNIT" (split at the last ':'). Units: rad, deg (angles), rad/s, deg/s (rates
/// of turn), m/s, kn (speeds), rps, rpm (propeller rates), m (lengths), s (time). InputError
/// naming `option` for an empty name or a unit that is unknown or of another quantity.
ColumnRef parse_column_ref(const std::string& text, const std::string& option, Quantity q);

struct RecordMapping {
  ColumnRef time, x, y, heading, u, v, r, rudder, rps;
  /// Optional true wind: speed and the direction it COMES FROM (earth frame, from north,
  /// clockwise). Both or neither; when given, the run's wind follows the record.
  std::optional<ColumnRef> wind_speed, wind_from;
  bool rudder_positive_port = false;
};

/// Mapping entries by key: time, x, y, heading, u, v, r, rudder, rps (required), wind_speed,
/// wind_from (optional), rudder_positive_port (true | false).
struct MappingEntries {
  std::map<std::string, std::string> columns;
  std::map<std::string, SourceLocation> where;  // file:line of each entry read from a file
  bool rudder_positive_port = false;
};

/// A mapping file: one `key = value` a line ('#' comments, blank lines), keys as above, e.g.
/// `heading = psi_hat [rad]:rad`. InputError (file:line) for an unknown key (did you mean), a
/// line without '=', a repeated key, a rudder_positive_port that is not true/false.
MappingEntries read_mapping_file(const std::string& path);

/// The typed mapping; InputError naming the option (--x ...) for a missing required column.
RecordMapping make_mapping(const MappingEntries& e);

/// The mapping for the FRT-DS-ESSO files (../shared/data/esso_osaka, columns as they are).
RecordMapping esso_osaka_mapping();

/// A record read through a mapping, in SI and ftsim's signs.
struct MeasuredRecord {
  std::string file;
  std::vector<double> t, x, y, heading, u, v, r, rudder, rps;
  std::vector<double> wind_speed, wind_from;  // empty without wind columns
};

/// Read a record. InputError (file:line) for a missing column (with "did you mean"), a cell that
/// is not a finite number, time that does not increase strictly, fewer than 2 rows.
MeasuredRecord read_record(const std::string& csv_path, const RecordMapping& m);

struct ReplayOptions {
  std::optional<double> dt;  // integration tick (s); default: the record's median step divided
                             // into whole ticks no longer than default_dt(ship)
  /// The analysis window (record time, s): errors are also given over [from, to].
  std::optional<double> from, to;
};

/// Errors of the simulated motion against the measured one, over record samples.
struct ReplayErrors {
  double t_from = 0, t_to = 0;
  int samples = 0;
  double rmse_u_m_s = 0, rmse_v_m_s = 0, rmse_r_deg_s = 0, rmse_heading_deg = 0;
  double max_position_error_m = 0, end_position_error_m = 0;
};

struct ReplayResult {
  /// One row per record sample the run reached: time, measured and simulated x, y, heading, u,
  /// v, r, rudder, rps and the position error (columns with units).
  Trajectory comparison;
  ReplayErrors errors;                 // over the whole record
  std::optional<ReplayErrors> window;  // over --from/--to
  std::vector<std::string> warnings;
  std::string end_reason, failure;
  double dt = 0;
};

/// Replay `rec` through `ship` in `env` (its wind replaced by the record's when the record has
/// wind). InputError for a window outside the record or with from >= to.
ReplayResult replay(const ShipModel& ship, const Environment& env, const MeasuredRecord& rec,
                    const ReplayOptions& opt = {});

/// The errors over record samples in [from, to] of a comparison table made by replay().
ReplayErrors replay_errors(const Trajectory& comparison, double from, double to);

}  // namespace ftsim::analysis
