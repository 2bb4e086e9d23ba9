#pragma once
// Gains against the propeller rate (thesis 5.4, Table 5.1, Fig. 5.7) and the speed-controller
// gains from an acceleration run (5.58)-(5.59).
#include <vector>

namespace ftsim::analysis {

struct LineFit {
  double slope = 0, intercept = 0;
  double r2 = 0;  // 1 - SSR / SST (SST about the mean of y)
};
/// y = slope x + intercept (ordinary least squares).
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);
/// y = slope x (through the origin, as the thesis's Ki = 0.0673 n and Kd = 122.99 / n).
LineFit fit_through_origin(const std::vector<double>& x, const std::vector<double>& y);

/// (5.24)-(5.26) from gains tuned at several propeller rates n (rps of the simulated scale):
/// Kp = Kpn n^0 (Kpn = the mean Kp; kp_line shows the slope is small), Ki = Kin n (through the
/// origin), Kd = Kdn n^-1 (through the origin in 1/n).
struct AdaptiveFit {
  double Kpn = 0, Kin = 0, Kdn = 0;
  LineFit kp_line, ki_fit, kd_fit;
};
AdaptiveFit fit_adaptive_gains(const std::vector<double>& n, const std::vector<double>& kp,
                               const std::vector<double>& ki, const std::vector<double>& kd);

/// (5.58)-(5.59): u = alpha n from steady (n, u) points (through the origin), Kpu = 1/alpha,
/// Kiu = Kpu / 10 (the thesis's "gives satisfactory results").
struct SpeedGains {
  double alpha = 0;  // m (m/s per rps)
  double kpu = 0;    // Psnelheid, rps per m/s
  double kiu = 0;    // Isnelheid
  double r2 = 0;
};
SpeedGains speed_controller_gains(const std::vector<double>& n, const std::vector<double>& u);

}  // namespace ftsim::analysis
