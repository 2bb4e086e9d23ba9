#pragma once
// The autopilot file (thesis appendix 10.2) as a typed struct, SI units and radians.
//
// Resolved once at load: a typo in a code, a missing required field, a value of the wrong type,
// or AANTAL_THRUSTERS / AANTAL_ROEREN not matching their rows is an InputError naming the field
// and line. Fields that other pilots (standard manoeuvres) use are left alone: the reader only
// reads the fields of this list.
//
// Rudder angles: the file's `roerstand` is "positief naar BB" (positive to PORT); inside ftsim
// delta > 0 is starboard helm, so delta = -roerstand (docs/conventions.md).
#include <optional>
#include <string>
#include <vector>

#include "ftsim/core/error.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/model/ship_model.hpp"
#include "ftsim/pilotfile/spec_fields.hpp"

namespace ftsim::autopilot {

/// One `toeren` row (thesis 10.2.2.2).
struct ThrusterSetting {
  int nr = 0;
  double rps = 0;   // 1/s: the toeren cell converted by its column unit (a fixed-pitch propeller)
  double cell = 0;  // the toeren cell as written: a CPP's telegraph position (thruster_orders)
  int kind = 0;     // type code: 0 main, 1 port, 2 starboard, 3 bow, 4 stern (thesis 10.2.2.2)
  SourceLocation where;  // the row's toeren cell
};

/// One rudder row (thesis 10.2.2.3).
struct RudderSetting {
  int nr = 0;
  double delta = 0;  // rad, INTERNAL convention (starboard helm > 0) = -roerstand
  int status = 2;    // 0 steering gear defect, 1 half rate, 2 normal
};

/// One row of the speed table (thesis 10.2.4): desired speed from a position along the track on.
struct SpeedPoint {
  double position = 0;  // m along the track
  double speed = 0;     // m/s
};

/// Heading controller codes (thesis 10.2.2.5); 40 is an ftsim extension (backstepping, 5.7).
enum class ControllerCode {
  Pid = 0,
  AdaptivePid = 10,
  FuzzyPid = 20,
  Fuzzy = 30,
  Backstepping = 40
};
/// Filter strategies (thesis 10.2.2.5, 5.8).
enum class FilterCode {
  None = 0,
  InputSin = 10,
  InputAtan = 11,
  InputTanh = 12,
  OutputSin = 20,
  OutputAtan = 21,
  OutputTanh = 22
};
/// Fuzzy membership families (thesis 10.2.3.3).
enum class Membership { Triangular = 1, Trapezoidal = 2, Gaussian = 3 };

struct FuzzySettings {
  Membership membership = Membership::Triangular;
  double max_main_error = 0;     // rad      -> K_e = 3 / MaxMainError (10.10)
  double max_derived_error = 0;  // rad/s    -> K_c = 3 / MaxDerivedError (10.11)
  double max_p_variation = 0;    // per step -> K_up = MaxPvariation / 3 (10.12)
  double max_i_variation = 0;    // 1/s per step (10.13)
  double max_d_variation = 0;    // s per step (10.14)
};

/// Nonlinear Nomoto model for the backstepping controller (thesis 5.30-5.49), ftsim extension.
struct BacksteppingSettings {
  double K = 0;           // 1/s, Nomoto gain (internal rudder convention: K > 0)
  double T = 0;           // s
  double alpha = 0;       // s^2 (T r_dot + r + alpha r^3 = K delta)
  double k1 = 0, k2 = 0;  // design parameters (1/s)
  double omega = 1.0;     // weight of z2 in V2 = z1^2/2 + z2^2/(2 omega^2) (1/s); 1 = thesis
};

struct SpeedSettings {
  bool enabled = false;           // SpeedControl 0/1
  double kp = 0;                  // Psnelheid, (1/s) per (m/s) = 1/m
  double ki = 0;                  // Isnelheid, 1/m/s
  double alpha = 0;               // Zelfpropulsie: u = alpha n (m/s per rps = m)
  double trigger = 0;             // Vtrigger (m/s)
  double limiter_high = 1.1;      // Nlimiter (x n_expected)
  double limiter_low = 0.9;       // Nlimiterlow (x n_expected)
  std::vector<SpeedPoint> table;  // auto_positie / auto_snelheid
  SourceLocation where;           // the SpeedControl field
};

/// Prescience model based track controller (VOLG_BAAN, thesis 7.2.1). Field names are ftsim's
/// (the thesis does not print the PMTC's own file fields); see docs/autopilot.md. Defaults: the
/// settings of thesis Table 7.8.
struct PmtcSettings {
  int setting = 0;  // PMTC_Setting 1..3 (Table 7.8 weights), 0 = weights given
  double c_fore = 1, c_mid = 0.5, c_aft = 0;  // c_F, c_M, c_A of (7.1)
  double horizon = 90;                        // fixed prediction horizon dt (s), Table 7.8
  double look_ahead = 0;                      // xi (m): if > 0 the horizon is dt = xi / u instead
  double rudder_step = 0.0349065850398866;    // delta step between candidates (rad), 2 deg
  double rudder_period = 2;                   // dt_delta (s)
  double propeller_period = 60;               // dt_n (s)
  bool propeller_search = true;   // PMTC_Propeller 1: telegraph candidates; 0: hold / PI
  std::vector<double> telegraph;  // telegraaf_toeren override (1/s); empty = the ship's
  // Extensions (NOT in the thesis; off by default):
  double speed_weight = 0;       // PMTC_SpeedWeight c_u (s^2): + c_u (u(dt) - u_ref)^2
  bool integrated_cost = false;  // PMTC_IntegratedCost: mean of (7.1) over the horizon
  // Prediction (ftsim):
  double prediction_step = 20;                // PMTC_PredictionStep (s): largest integration step
  std::string prediction_integrator = "rk4";  // PMTC_PredictionIntegrator (registry name)
  bool prediction_full_6dof = false;          // PMTC_PredictionModel "full" (else "horizontal")
  bool exhaustive = false;                    // PMTC_Search "exhaustive" (else "pruned")
};

struct AutopilotConfig {
  std::string file;
  std::string type_auto;  // upper case
  SourceLocation type_where;

  std::optional<double> heading;           // rad (COURSECONTROL)
  std::optional<double> vaarlengte;        // raw value: m along track (TRACKCONTROL/VOLG_BAAN),
                                           // else a number of 0.1 s time steps
  std::vector<ThrusterSetting> thrusters;  // empty = keep the approach rate
  std::vector<RudderSetting> rudders;      // empty = all rudders start at 0, status 2
  SourceLocation thrusters_where, rudders_where;  // AANTAL_THRUSTERS / AANTAL_ROEREN fields

  double c_look_ahead = 1.5;            // cLookAhead (4.15)
  double waypoint_select = 0.5;         // WaypointSelect omega_los: R_k = omega_los L (4.3.3)
  std::optional<double> run_frequency;  // RunFreq (Hz): the control rate (thesis Table 7.8)
  SourceLocation run_frequency_where;   // the RunFreq field
  std::string run_frequency_written;    // its value as written

  ControllerCode controller = ControllerCode::Pid;
  FilterCode strategy = FilterCode::None;
  double tuning_parameter = 1.0;  // TuningParameter c of (5.51)-(5.56)
  double kp = 0, ki = 0, kd = 0;  // COURSECONTROL_P (-), _I (1/s), _D (s); Kpn/Kin/Kdn for 10
  double adaptive_min_rps = 0;    // derivative limit of 5.4.2 (1/s); 0 = from the ship's scale
  bool limit_feedback = true;     // LimitFeedback (ftsim): gear limit flags stop the integrators
  FuzzySettings fuzzy;
  BacksteppingSettings backstepping;
  SpeedSettings speed;
  PmtcSettings pmtc;

  std::vector<std::string> warnings;  // fields read but not modelled (thruster type codes)

  std::string track_file;  // resolved against the autopilot file's folder; empty if none
  SourceLocation track_where;
  std::string track_written;  // the track field as written (relative to the file's folder)

  /// Run length in seconds for a time-limited run (vaarlengte x 0.1 s), or nullopt.
  std::optional<double> duration() const;
  /// True for the track types whose vaarlengte is a distance along the track.
  bool is_track_type() const { return type_auto == "TRACKCONTROL" || type_auto == "VOLG_BAAN"; }
};

/// Read the autopilot fields of an autopilot file (parsed by io::load_xml / parse_xml).
/// base_dir: folder relative track paths resolve against ("" = the file's own folder).
AutopilotConfig read_autopilot_config(const io::XmlSection& file, const std::string& base_dir = "");

/// The editable scalar fields (names as in the file: Heading, vaarlengte, cLookAhead, RunFreq,
/// ControllerType, COURSECONTROL_P, ..., PMTC_Horizon, ...), each with the reader's unit and
/// range rule. After an edit, check_config applies the rules between fields.
const SpecFields<AutopilotConfig>& autopilot_fields();

/// The rules between fields the reader applies (a controller code's settings must be > 0, the
/// speed limiter's order, the PMTC weights), for a config edited by code; errors at `where`.
void check_config(const AutopilotConfig& cfg, const SourceLocation& where);

/// A copy of `cfg` with field `name` set (autopilot_fields) and check_config passed.
AutopilotConfig with_field(const AutopilotConfig& cfg, const std::string& name, double value,
                           const std::string& unit);

/// Check the settings against the ship: rows must name existing rudders/propellers, counts must
/// match. InputError naming the field otherwise.
void check_against_ship(const AutopilotConfig& cfg, const ShipModel& ship);

/// The orders of the toeren rows on this ship (after check_against_ship), one per propeller:
/// a fixed-pitch propeller's rate; a controllable-pitch propeller's shaft rate and the pitch
/// ratio of the telegraph position its cell gives (thesis 10.2.2.2; an InputError at the cell
/// listing the valid positions). Empty vectors without rows; `pitch` is empty on a ship without
/// controllable-pitch propellers.
struct ThrusterOrders {
  std::vector<double> rps, pitch;
};
ThrusterOrders thruster_orders(const AutopilotConfig& cfg, const ShipModel& ship);

}  // namespace ftsim::autopilot
