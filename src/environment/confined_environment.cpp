#include "ftsim/environment/confined_environment.hpp"

#include <cmath>
#include <algorithm>
#include <array>
#include <numbers>
#include <vector>

namespace ftsim {

double ConfinedEnvironment::level(double t) const {
  return level_offset + (water_level_series.empty() ? water_level : water_level_series.value(t));
}

EnvironmentSample ConfinedEnvironment::sample(double t, const Vec6& eta, const Vec6& nu,
                                              const Particulars& ship) const {
  EnvironmentSample s;
  fill(t, eta, nu, ship, nullptr, s);
  return s;
}

EnvironmentSample ConfinedEnvironment::sample_holding_banks(double t, const Vec6& eta,
                                                            const Vec6& nu, const Particulars& ship,
                                                            const BankSample& banks) const {
  EnvironmentSample s;
  fill(t, eta, nu, ship, &banks, s);
  return s;
}

void ConfinedEnvironment::fill(double t, const Vec6& eta, const Vec6& nu, const Particulars& ship,
                               const BankSample* held, EnvironmentSample& s) const {
  s.rho = rho;
  s.wind_speed = wind_speed;
  s.wind_from = wind_from;
  const double x = eta[0], y = eta[1], psi = eta[kYaw];
  const double c = std::cos(psi), sn = std::sin(psi);
  const double half_l = 0.5 * ship.lpp;
  const double px[3] = {x, x + half_l * c, x - half_l * c};  // midship, bow, stern
  const double py[3] = {y, y + half_l * sn, y - half_l * sn};
  // A canal section: one projection per station serves its depth, the axis heading, its banks
  // (closed form) and the lateral profile (docs/environment.md).
  const auto* canal = dynamic_cast<const CanalSection*>(depth.get());
  CanalSection::Station st[3];
  double d[3], wls[3];
  bool inside = true, station_inside[3];
  for (int k = 0; k < 3; ++k) {
    if (level_field) {
      const LevelQuery lq = level_field->at(epoch + t, px[k], py[k]);
      inside = inside && lq.inside;
      wls[k] = lq.level + level_offset;
    } else {
      wls[k] = k == 0 ? level(t) : wls[0];
    }
    if (canal) {
      st[k] = canal->project(px[k], py[k]);
      station_inside[k] = st[k].inside;
      d[k] = canal->bed_at_offset(st[k].lateral) + wls[k];
    } else {
      const BedQuery q = depth->bed(px[k], py[k]);
      station_inside[k] = q.inside;
      d[k] = q.depth + wls[k];
    }
    inside = inside && station_inside[k];
  }
  const double wl = wls[0];
  s.water_level = wl;
  s.depth = d[0];
  s.depth_bow = d[1];
  s.depth_stern = d[2];
  s.outside_domain = !inside;

  if (current) {
    const CurrentQuery q = current->at(t, x, y);
    s.current = q.velocity;
    // Velocity over ground in the earth frame (horizontal), thesis (3.17).
    const Vec3 xdot(nu[0] * c - nu[1] * sn, nu[0] * sn + nu[1] * c, 0.0);
    s.current_rate = q.dvdt + q.gradient * xdot;  // material rate seen by the ship
  }

  if (held) {
    s.bank = *held;
  } else if (depth->has_banks() && ship.beam > 0) {
    BankSample& b = s.bank;
    const double range = bank_range_beams * ship.beam;
    const double step = 0.25 * ship.beam;
    const double bed_threshold = ship.draft - wl;  // bed depth at which the keel touches
    const std::optional<double> axis =
        canal ? std::optional<double>(st[0].heading) : depth->axis_heading(x, y);
    const double lat_heading = axis ? *axis : psi;
    double rel = psi - lat_heading;
    rel = std::remainder(rel, 2.0 * std::numbers::pi);
    b.heading_rel = axis ? rel : 0.0;
    for (int k = 0; k < 3; ++k) {
      // A station beyond the field's edge sees no bank there (the edge of the data is not a
      // bank): the run reports outside_domain instead.
      if (!station_inside[k]) continue;
      const LateralBanks lb =
          canal ? canal->banks_at(st[k].lateral, bed_threshold, range)
                : depth->banks(px[k], py[k], lat_heading, bed_threshold, step, range);
      b.dist_port = std::min(b.dist_port, lb.line_port);
      b.dist_starboard = std::min(b.dist_starboard, lb.line_starboard);
      if (k == 0) {
        b.toe_port = lb.toe_port;
        b.toe_starboard = lb.toe_starboard;
        b.slope_port = lb.slope_port;
        b.slope_starboard = lb.slope_starboard;
      }
    }
    // The field's port/starboard are relative to its lateral direction (the waterway axis);
    // the sample's are the ship's: swap when the ship sails against the axis.
    const bool against = std::cos(rel) < 0.0;
    if (against) {
      std::swap(b.dist_port, b.dist_starboard);
      std::swap(b.toe_port, b.toe_starboard);
      std::swap(b.slope_port, b.slope_starboard);
    }
    b.present = std::isfinite(b.dist_port) || std::isfinite(b.dist_starboard) ||
                std::isfinite(b.toe_port) || std::isfinite(b.toe_starboard);
    if (bank_profile && b.present) {
      constexpr int n = BankSample::kProfilePoints;
      b.profile_start = 0.5 * ship.beam;
      b.profile_step = (range - b.profile_start) / n;
      std::array<double, n> offsets, port, stbd;
      for (int k = 0; k < n; ++k)
        offsets[static_cast<std::size_t>(k)] = b.profile_start + (k + 0.5) * b.profile_step;
      if (canal) {
        canal->profile_at(st[0].lateral, offsets.data(), n, port.data(), stbd.data());
      } else {
        // (generic fields take vectors; reused per thread, overwritten at every call)
        thread_local std::vector<double> o, pv, sv;
        o.assign(offsets.begin(), offsets.end());
        depth->lateral_profile(x, y, lat_heading, o, pv, sv);
        std::copy(pv.begin(), pv.end(), port.begin());
        std::copy(sv.begin(), sv.end(), stbd.begin());
      }
      for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k) {
        const double dp = std::max(0.0, port[k] + wl), ds = std::max(0.0, stbd[k] + wl);
        b.depth_port[k] = against ? ds : dp;
        b.depth_starboard[k] = against ? dp : ds;
      }
    }
  }
}

}  // namespace ftsim
