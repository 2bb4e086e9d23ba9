#include "ftsim/model/bank_model.hpp"

#include <algorithm>
#include <cmath>

namespace ftsim {

double bank_influence_width(double beam, double speed, double depth, double g) {
  const double fr = std::isfinite(depth) && depth > 0 ? speed / std::sqrt(g * depth) : 0.0;
  return beam * (5.0 + 5.0 * fr);  // (B1), Lataire & Vantorre (2008)
}

double ukc_parameter_sway(double depth, double draft) {
  if (!std::isfinite(depth)) return 0.0;
  return draft / std::max(depth - draft, 0.05 * draft);  // T / (h - T), capped at UKC 5 %
}

double ukc_parameter_yaw(double depth, double draft) {
  if (!std::isfinite(depth) || !(depth > 0)) return 0.0;
  return std::min(1.0, draft / depth);  // T / h
}

double bank_inverse_distance(const BankSample& b, int side, double depth_ship, double y_infl) {
  if (!b.present || b.profile_step <= 0 || !(depth_ship > 0)) return 0.0;
  const auto& prof = side > 0 ? b.depth_starboard : b.depth_port;
  const std::size_t n = prof.size();
  const std::size_t wet = std::min(n, side > 0 ? b.profile_wet_starboard : b.profile_wet_port);
  auto lo_of = [&](std::size_t k) {
    return b.profile_start + static_cast<double>(k) * b.profile_step;
  };
  double sum = 0.0;
  // A run of dry strips (beta = 1) telescopes: sum of (1/lo - 1/hi) = 1/lo_first - 1/hi_last.
  double dry_from = 0.0;
  bool dry = false;
  double hi = 0.0;
  // The strips next to the ship as deep as under it add nothing (and no run of dry strips has
  // begun): skip them in a tight loop.
  std::size_t k = 0;
  while (k < wet && prof[k] >= depth_ship && lo_of(k) < y_infl) ++k;
  for (; k < wet; ++k) {
    const double lo = lo_of(k);
    if (lo >= y_infl) break;
    hi = std::min(lo + b.profile_step, y_infl);
    if (prof[k] <= 0.0) {  // dry land blocks fully
      if (!dry) dry_from = lo, dry = true;
      continue;
    }
    if (dry) sum += 1.0 / dry_from - 1.0 / lo, dry = false;
    if (prof[k] >= depth_ship) continue;  // as deep as at the ship: no blockage (beta = 0)
    const double beta = std::clamp(1.0 - prof[k] / depth_ship, 0.0, 1.0);  // (B2) blockage
    sum += beta * (1.0 / lo - 1.0 / hi);  // exact integral of 1/eta^2 over the strip
  }
  if (k == wet && wet < n && lo_of(wet) < y_infl) {
    // Beyond the wet part every strip is dry: one run up to the last strip below y_infl, as the
    // loop above would have gone on.
    std::size_t m = wet;
    const double g = std::floor((y_infl - b.profile_start) / b.profile_step);
    if (g > static_cast<double>(wet))
      m = static_cast<std::size_t>(std::min(static_cast<double>(n - 1), g));
    while (m + 1 < n && lo_of(m + 1) < y_infl) ++m;
    while (m > wet && !(lo_of(m) < y_infl)) --m;
    if (!dry) dry_from = lo_of(wet), dry = true;
    hi = std::min(lo_of(m) + b.profile_step, y_infl);
  }
  if (dry) sum += 1.0 / dry_from - 1.0 / hi;
  return sum;
}

double bank_proximity(const EnvironmentSample& env, double beam, double speed) {
  if (!env.bank.present) return 0.0;
  const double y_infl = bank_influence_width(beam, speed, env.depth, env.g);
  const double s = bank_inverse_distance(env.bank, +1, env.depth, y_infl);
  const double p = bank_inverse_distance(env.bank, -1, env.depth, y_infl);
  return beam * (s - p);  // (B3)
}

BankForce bank_force(const BankCoefficients& c, const EnvironmentSample& env, double lpp,
                     double beam, double draft, double speed, double vt2) {
  BankForce f;
  const double y_infl = beam * (c.c_infl0 + c.c_infl1 * (std::isfinite(env.depth) && env.depth > 0
                                                             ? speed / std::sqrt(env.g * env.depth)
                                                             : 0.0));
  if (!env.bank.present) return f;
  f.chi = beam * (bank_inverse_distance(env.bank, +1, env.depth, y_infl) -
                  bank_inverse_distance(env.bank, -1, env.depth, y_infl));
  if (f.chi == 0.0) return f;
  const double u_y = ukc_parameter_sway(env.depth, draft);
  const double u_n = ukc_parameter_yaw(env.depth, draft);
  const double q = 0.5 * env.rho * lpp * draft;
  f.y = q * f.chi * (speed * speed * (c.a_y0 + c.a_y1 * u_y) + c.a_yT * vt2);        // (B4)
  f.n = q * lpp * f.chi * (speed * speed * (c.a_n0 + c.a_n1 * u_n) + c.a_nT * vt2);  // (B5)
  return f;
}

double channel_blockage(const EnvironmentSample& env, double beam, double draft) {
  const BankSample& b = env.bank;
  if (!b.present || b.profile_step <= 0 || !std::isfinite(env.depth)) return 0.0;
  // Wetted area of the section: the ship's own width plus both lateral profiles.
  double area = beam * std::max(0.0, env.depth);
  // The dry points beyond the last wet one add exact zeros: stop there (the sum is unchanged).
  const std::size_t wet =
      std::min(b.depth_port.size(), std::max(b.profile_wet_port, b.profile_wet_starboard));
  for (std::size_t k = 0; k < wet; ++k)
    area += b.profile_step * (b.depth_port[k] + b.depth_starboard[k]);
  if (!(area > 0)) return 0.0;
  // The profile reaches bank_range_beams * B to each side: wider water counts as open.
  const bool closed_port = b.depth_port.back() <= 0.0,
             closed_stbd = b.depth_starboard.back() <= 0.0;
  if (!(closed_port && closed_stbd)) return 0.0;
  return 0.98 * beam * draft / area;  // midship section coefficient ~0.98
}

Squat squat(const SquatCoefficients& c, const EnvironmentSample& env, double lpp, double beam,
            double draft, double volume, double speed) {
  Squat s;
  if (!std::isfinite(env.depth) || !(env.depth > 0) || !(lpp > 0)) return s;
  s.fr_h = std::min(c.fr_max, std::abs(speed) / std::sqrt(env.g * env.depth));
  s.tuck = s.fr_h * s.fr_h / std::sqrt(1.0 - s.fr_h * s.fr_h);  // thesis (3.66)-(3.67)
  if (c.channel_factor) {
    s.blockage = channel_blockage(env, beam, draft);
    s.k_s = s.blockage > 0.03 ? 7.45 * s.blockage + 0.76 : 1.0;  // Huuska (1976)
  }
  s.sinkage = c.c_sinkage * volume / (lpp * lpp) * s.tuck * s.k_s;
  s.trim = c.c_trim * volume / (lpp * lpp * lpp) * s.tuck * s.k_s;
  return s;
}

}  // namespace ftsim
