#include "ftsim/analysis/gain_schedule.hpp"

#include <cmath>

#include "ftsim/core/error.hpp"

namespace ftsim::analysis {
namespace {
void check(const std::vector<double>& x, const std::vector<double>& y, std::size_t min) {
  if (x.size() != y.size() || x.size() < min)
    throw InputError("a regression needs at least " + std::to_string(min) +
                     " points of equal length");
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw InputError("a regression point is not finite");
}
double r_squared(const std::vector<double>& x, const std::vector<double>& y, double a, double b) {
  double my = 0;
  for (double v : y) my += v;
  my /= static_cast<double>(y.size());
  double ssr = 0, sst = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    ssr += (y[i] - a * x[i] - b) * (y[i] - a * x[i] - b);
    sst += (y[i] - my) * (y[i] - my);
  }
  return sst > 0 ? 1.0 - ssr / sst : 1.0;
}
}  // namespace

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  check(x, y, 2);
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  const double den = n * sxx - sx * sx;
  if (!(std::abs(den) > 0)) throw InputError("a line fit needs two different x values");
  LineFit f;
  f.slope = (n * sxy - sx * sy) / den;
  f.intercept = (sy - f.slope * sx) / n;
  f.r2 = r_squared(x, y, f.slope, f.intercept);
  return f;
}

LineFit fit_through_origin(const std::vector<double>& x, const std::vector<double>& y) {
  check(x, y, 1);
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  if (!(sxx > 0)) throw InputError("a fit through the origin needs an x value other than 0");
  LineFit f;
  f.slope = sxy / sxx;
  f.r2 = r_squared(x, y, f.slope, 0.0);
  return f;
}

AdaptiveFit fit_adaptive_gains(const std::vector<double>& n, const std::vector<double>& kp,
                               const std::vector<double>& ki, const std::vector<double>& kd) {
  for (double v : n)
    if (!(v > 0)) throw InputError("propeller rates must be positive");
  AdaptiveFit a;
  a.kp_line = fit_line(n, kp);
  double s = 0;
  for (double v : kp) s += v;
  a.Kpn = s / static_cast<double>(kp.size());  // (5.24): Kp independent of n
  a.ki_fit = fit_through_origin(n, ki);        // (5.25)
  a.Kin = a.ki_fit.slope;
  std::vector<double> inv(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) inv[i] = 1.0 / n[i];
  a.kd_fit = fit_through_origin(inv, kd);  // (5.26)
  a.Kdn = a.kd_fit.slope;
  return a;
}

SpeedGains speed_controller_gains(const std::vector<double>& n, const std::vector<double>& u) {
  const LineFit f = fit_through_origin(n, u);  // (5.58)
  if (!(f.slope > 0)) throw InputError("u = alpha n: alpha must come out positive");
  SpeedGains g;
  g.alpha = f.slope;
  g.kpu = 1.0 / g.alpha;  // (5.59)
  g.kiu = g.kpu / 10.0;
  g.r2 = f.r2;
  return g;
}

}  // namespace ftsim::analysis
