#pragma once
// The heading-controller tuning workflow of `ftsim tune --method imc|fossen` and of the Python
// package's ftsim.tune (one implementation for both): gains from a first-order Nomoto model by
// IMC (thesis 5.3, Table 10.3, eq. 10.3 for a model-scale beta_c) or Fossen's pole placement
// (5.2.3, Table 10.2), and the propeller-adaptive coefficients (5.4, Table 10.4).
#include <map>
#include <optional>
#include <string>

namespace ftsim::analysis {

/// What to tune. Optional values are "not given"; the errors name each value as the CLI's
/// option (`--zeta must be > 0`; the Python package says `zeta`).
struct PidTuningRequest {
  std::string method = "imc";              // imc | fossen
  double K = 0;                            // Nomoto gain (1/s)
  double T = 0;                            // Nomoto time constant (s)
  std::optional<double> beta;              // IMC closed-loop time constant beta_c (s)
  std::optional<double> scale;             // beta given for a 1/scale model (10.3)
  double zeta = 1;                         // Fossen: relative damping
  std::optional<double> omega_n, omega_b;  // Fossen: natural or bandwidth frequency (rad/s)
  std::optional<double> n;                 // propeller rate (rps): the adaptive coefficients
};

struct PidTuning {
  /// The report of `ftsim tune --json` (numbers only; the method is the request's): K_per_s, T_s,
  /// Kp, Ki, Kd and, as the method asks, beta_c_s, beta_c_model_s, scale, zeta, omega_n_rad_s,
  /// omega_b_rad_s, n_rps, Kpn, Kin, Kdn.
  std::map<std::string, double> values;
  /// The gains an autopilot file takes (COURSECONTROL_P/I/D): Kp/Ki/Kd, or Kpn/Kin/Kdn with n.
  std::map<std::string, double> autopilot_fields;
};

/// InputError on a value outside its domain (non-finite, K or T <= 0, ...) or an unknown method.
PidTuning tune_heading_pid(const PidTuningRequest& q);

}  // namespace ftsim::analysis
