#include "ftsim/environment/confined_environment.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace ftsim {

double ConfinedEnvironment::level(double t) const {
  return level_offset + (water_level_series.empty() ? water_level : water_level_series.value(t));
}

namespace {

// The canal's lateral bed profile at e +- offsets (ascending) as CanalSection::profile_at gives
// it, but only as far as the water depths max(0, bed + wl) can be non-zero: beyond the profile's
// outermost vertex on a side where the bed falls away outward (or ends in a vertical wall: land)
// the bed only falls, so once a point there is dry every point further out is dry. Returns how
// many points were evaluated; dry_port / dry_stbd = the first index from which the side is dry
// (n if none). Falls back to the whole profile where that does not settle it.
std::size_t canal_profile(const CanalSection& c, double e, double wl, const double* offsets,
                          std::size_t n, double* port, double* stbd, std::size_t& dry_port,
                          std::size_t& dry_stbd) {
  const CanalSectionSpec& s = c.spec();
  double left = 0, right = 0;
  bool falls_left = true, falls_right = true;
  if (s.profile_e.empty()) {  // the trapezoid: land beyond both top edges
    left = -0.5 * s.bottom_width - s.slope_port * s.depth;
    right = 0.5 * s.bottom_width + s.slope_starboard * s.depth;
  } else {
    const auto& pe = s.profile_e;
    const auto& pb = s.profile_bed;
    const std::size_t m = pe.size();
    left = pe.front();
    right = pe.back();
    falls_left = pe[1] == pe[0] || pb[0] <= pb[1];
    falls_right = pe[m - 1] == pe[m - 2] || pb[m - 1] <= pb[m - 2];
  }
  // Points up to and including the first beyond the outermost vertex on each side.
  std::size_t need = 0;
  bool beyond_s = false, beyond_p = false;
  for (; need < n && !(beyond_s && beyond_p); ++need) {
    beyond_s = beyond_s || e + offsets[need] > right;
    beyond_p = beyond_p || e - offsets[need] < left;
  }
  c.profile_at(e, offsets, need, port, stbd);
  dry_port = dry_stbd = n;
  for (std::size_t i = 0; i < need; ++i) {
    if (dry_stbd == n && falls_right && e + offsets[i] > right && !(stbd[i] + wl > 0.0))
      dry_stbd = i;
    if (dry_port == n && falls_left && e - offsets[i] < left && !(port[i] + wl > 0.0)) dry_port = i;
  }
  if (need == n || (dry_stbd < n && dry_port < n)) return need;
  c.profile_at(e, offsets, n, port, stbd);  // not settled: the whole profile
  dry_port = dry_stbd = n;
  return n;
}

}  // namespace

void ConfinedEnvironment::sample_into(double t, const Vec6& eta, const Vec6& nu,
                                      const Particulars& ship, const SampleNeeds& needs,
                                      EnvironmentSample& s) const {
  s.reset();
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
  const CanalSection* canal = depth->canal();
  CanalSection::Station st[3];
  double d[3], wls[3];
  bool inside = true, station_inside[3];
  // Without the station depths (given by the caller with held banks) only the water level at
  // midship: the stations serve nothing else then.
  const int stations = needs.station_depths || !needs.held_banks ? 3 : 0;
  if (stations == 0)
    wls[0] = level_field ? level_field->at(epoch + t, x, y).level + level_offset : level(t);
  for (int k = 0; k < stations; ++k) {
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
  if (stations > 0) {
    s.depth = d[0];
    s.depth_bow = d[1];
    s.depth_stern = d[2];
    s.outside_domain = !inside;
  }

  if (current) {
    const CurrentQuery q = current->at(t, x, y);
    s.current = q.velocity;
    // Velocity over ground in the earth frame (horizontal), thesis (3.17).
    const Vec3 xdot(nu[0] * c - nu[1] * sn, nu[0] * sn + nu[1] * c, 0.0);
    s.current_rate = q.dvdt + q.gradient * xdot;  // material rate seen by the ship
  }

  if (needs.held_banks) {
    // (the caller's own sample.bank: its profile is already in place, see SampleNeeds)
    if (needs.held_banks != &s.bank) s.bank = *needs.held_banks;
    return;
  }
  if (!depth->has_banks() || !(ship.beam > 0)) return;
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
  double line_port = b.dist_port, line_stbd = b.dist_starboard;  // (infinity)
  for (int k = 0; k < 3; ++k) {
    // A station beyond the field's edge sees no bank there (the edge of the data is not a
    // bank): the run reports outside_domain instead.
    if (!station_inside[k]) continue;
    // (toes and slopes are the midship station's: the bow and stern give only their lines)
    // Without the lines only `present` is asked for: any finite line or toe, found without
    // bisecting (bank_within: the same offsets searched, the same answer).
    LateralBanks lb;
    if (canal)
      lb = canal->banks_at(st[k].lateral, bed_threshold, range, k == 0);
    else if (needs.bank_lines)
      lb = depth->banks(px[k], py[k], lat_heading, bed_threshold, step, range);
    else if (depth->bank_within(px[k], py[k], lat_heading, bed_threshold, step, range))
      lb.line_starboard = 0.0;  // (finite: a bank is there; the value is not kept)
    line_port = std::min(line_port, lb.line_port);
    line_stbd = std::min(line_stbd, lb.line_starboard);
    if (k == 0) {
      b.toe_port = lb.toe_port;
      b.toe_starboard = lb.toe_starboard;
      b.slope_port = lb.slope_port;
      b.slope_starboard = lb.slope_starboard;
    }
    // Without the lines only `present` is asked for: once a line or toe is found it is known.
    if (!needs.bank_lines && (std::isfinite(line_port) || std::isfinite(line_stbd) ||
                              std::isfinite(b.toe_port) || std::isfinite(b.toe_starboard)))
      break;
  }
  b.present = std::isfinite(line_port) || std::isfinite(line_stbd) || std::isfinite(b.toe_port) ||
              std::isfinite(b.toe_starboard);
  // The field's port/starboard are relative to its lateral direction (the waterway axis);
  // the sample's are the ship's: swap when the ship sails against the axis.
  const bool against = std::cos(rel) < 0.0;
  if (needs.bank_lines) {
    b.dist_port = line_port;
    b.dist_starboard = line_stbd;
    if (against) {
      std::swap(b.dist_port, b.dist_starboard);
      std::swap(b.toe_port, b.toe_starboard);
      std::swap(b.slope_port, b.slope_starboard);
    }
  } else {
    const BankGeometry unknown;  // lines, toes and slopes not asked for
    b.toe_port = unknown.toe_port;
    b.toe_starboard = unknown.toe_starboard;
    b.slope_port = unknown.slope_port;
    b.slope_starboard = unknown.slope_starboard;
  }
  if (!bank_profile || !needs.bank_profile || !b.present) return;
  constexpr int n = BankSample::kProfilePoints;
  b.profile_start = 0.5 * ship.beam;
  b.profile_step = (range - b.profile_start) / n;
  std::array<double, n> offsets, port, stbd;
  for (int k = 0; k < n; ++k)
    offsets[static_cast<std::size_t>(k)] = b.profile_start + (k + 0.5) * b.profile_step;
  std::size_t computed = n;  // points of the bed profile evaluated (the rest is dry, see below)
  std::size_t dry_port = n, dry_stbd = n;  // from here on the water depth is 0
  if (canal) {
    computed = canal_profile(*canal, st[0].lateral, wl, offsets.data(), n, port.data(), stbd.data(),
                             dry_port, dry_stbd);
  } else {
    depth->lateral_profile(x, y, lat_heading, offsets.data(), n, port.data(), stbd.data());
  }
  auto& to_port = against ? b.depth_starboard : b.depth_port;
  auto& to_stbd = against ? b.depth_port : b.depth_starboard;
  // Wet up to the first dry point (or the points evaluated), 0 beyond.
  const std::size_t lim_port = std::min(dry_port, computed),
                    lim_stbd = std::min(dry_stbd, computed);
  for (std::size_t k = 0; k < lim_port; ++k) to_port[k] = std::max(0.0, port[k] + wl);
  std::fill(to_port.begin() + static_cast<std::ptrdiff_t>(lim_port), to_port.end(), 0.0);
  for (std::size_t k = 0; k < lim_stbd; ++k) to_stbd[k] = std::max(0.0, stbd[k] + wl);
  std::fill(to_stbd.begin() + static_cast<std::ptrdiff_t>(lim_stbd), to_stbd.end(), 0.0);
  auto wet = [](const std::array<double, n>& v, std::size_t w) {  // the last wet point + 1
    while (w > 0 && v[w - 1] == 0.0) --w;  // (from the limit: everything beyond it is 0)
    return w;
  };
  const std::size_t wet_to_port = wet(to_port, lim_port), wet_to_stbd = wet(to_stbd, lim_stbd);
  b.profile_wet_port = against ? wet_to_stbd : wet_to_port;       // (to_port is the starboard side
  b.profile_wet_starboard = against ? wet_to_port : wet_to_stbd;  // when heading against)
}

}  // namespace ftsim
