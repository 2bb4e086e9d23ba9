#pragma once
// PID tuning from the Nomoto model T r_dot + r = K delta (thesis 5.2.3, 5.3, Tables 10.2-10.4).
namespace ftsim::autopilot {

struct TunedPid {
  double kp = 0, ki = 0, kd = 0;
  double wn = 0;  // natural frequency (Fossen), rad/s
};

/// Fossen (1994/2011) method, thesis (5.8)-(5.12) / Table 10.2:
///   w_n = w_b / sqrt(1 - 2 z^2 + sqrt(4 z^4 - 4 z^2 + 2)),  Kp = w_n^2 T / K,
///   Ki = w_n^3 T / (10 K),  Kd = (2 z w_n T - 1) / K.
/// Defaults: zeta = 1, w_b = 1/T (5.8). K in 1/s (internal rudder convention), T in s.
TunedPid fossen_pid(double K, double T, double zeta = 1.0, double wb = 0.0);
/// (5.10)-(5.12) with the natural frequency w_n given directly (Table 10.2 steps 4-6).
TunedPid fossen_pid_wn(double K, double T, double zeta, double wn);

/// IMC (thesis 5.20-5.22): Kp = ((8/3) bc + T) / (3 bc^2 K), Ki = 1 / (3 bc^2 K),
/// Kd = ((8/3) bc T - (8/9) bc^2) / (3 bc^2 K); gamma = bc / 3 (5.23) is not used by ftsim's PID.
TunedPid imc_pid(double K, double T, double beta_c);

/// (10.3): beta_c on full scale from the model-scale value: bc_F = sqrt(lambda) bc_M.
double beta_c_full_scale(double beta_c_model, double lambda);

/// Adaptive coefficients (5.24)-(5.26) from gains tuned at propeller rate n:
/// Kpn = Kp, Kin = Ki / n, Kdn = Kd n.
TunedPid adaptive_coefficients(const TunedPid& at_n, double n);

}  // namespace ftsim::autopilot
