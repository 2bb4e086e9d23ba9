#include "ftsim/autopilot/controllers/tuning.hpp"

#include <cmath>

#include "ftsim/core/error.hpp"

namespace ftsim::autopilot {

TunedPid fossen_pid(double K, double T, double zeta, double wb) {
  if (!(K != 0) || !(T > 0) || !(zeta > 0))
    throw InputError("fossen_pid needs K != 0, T > 0, zeta > 0");
  if (!(wb > 0)) wb = 1.0 / T;  // (5.8)
  const double z2 = zeta * zeta;
  return fossen_pid_wn(
      K, T, zeta,
      wb / std::sqrt(1.0 - 2.0 * z2 + std::sqrt(4.0 * z2 * z2 - 4.0 * z2 + 2.0)));  // (5.9)
}

TunedPid fossen_pid_wn(double K, double T, double zeta, double wn) {
  if (!(K != 0) || !(T > 0) || !(zeta > 0) || !(wn > 0))
    throw InputError("fossen_pid needs K != 0, T > 0, zeta > 0, omega_n > 0");
  TunedPid p;
  p.wn = wn;
  p.kp = p.wn * p.wn * T / K;                  // (5.10)
  p.ki = p.wn * p.wn * p.wn * T / (10.0 * K);  // (5.11)
  p.kd = (2.0 * zeta * p.wn * T - 1.0) / K;    // (5.12)
  return p;
}

TunedPid imc_pid(double K, double T, double bc) {
  if (!(K != 0) || !(T > 0) || !(bc > 0))
    throw InputError("imc_pid needs K != 0, T > 0, beta_c > 0");
  const double den = 3.0 * bc * bc * K;
  TunedPid p;
  p.kp = ((8.0 / 3.0) * bc + T) / den;                          // (5.20)
  p.ki = 1.0 / den;                                             // (5.21)
  p.kd = ((8.0 / 3.0) * bc * T - (8.0 / 9.0) * bc * bc) / den;  // (5.22)
  return p;
}

double beta_c_full_scale(double bc_model, double lambda) { return std::sqrt(lambda) * bc_model; }

TunedPid adaptive_coefficients(const TunedPid& g, double n) {
  if (!(n > 0)) throw InputError("adaptive_coefficients needs n > 0");
  TunedPid a = g;
  a.ki = g.ki / n;
  a.kd = g.kd * n;
  return a;
}

}  // namespace ftsim::autopilot
