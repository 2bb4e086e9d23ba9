#pragma once
// What the ship "sees" of its environment at one instant: the result of sampling the
// Environment (depth field, banks, current, wind) at the ship's position. Force components read
// only this struct, so they do not depend on how the environment is represented.
#include <array>
#include <cstddef>
#include <limits>

#include "ftsim/core/types.hpp"

namespace ftsim {

/// The scalar part of a BankSample (everything but the lateral profile's values).
struct BankGeometry {
  static constexpr int kProfilePoints = 96;
  bool present = false;
  // Lateral distances (m) from the ship's centreline to the KEEL-LEVEL bank line on each side
  // (the line where the bed rises to the ship's draft, i.e. where the hull side would touch),
  // measured perpendicular to the waterway axis (canal) or to the ship's heading (depth grid).
  // The minimum over the bow, midship and stern stations, so a yawed ship's corner counts: the
  // run loop reports bank contact when a distance <= B/2. Infinity where there is no bank.
  double dist_port = std::numeric_limits<double>::infinity();
  double dist_starboard = std::numeric_limits<double>::infinity();
  // Lateral distances (m) from the centreline at midship to the bank toe (where the bed starts
  // to rise from the fairway depth); infinity where unknown.
  double toe_port = std::numeric_limits<double>::infinity();
  double toe_starboard = std::numeric_limits<double>::infinity();
  double slope_port = 0.0;  // bank slope cot(angle) (horizontal / vertical), 0 = vertical
  double slope_starboard = 0.0;
  double heading_rel = 0.0;   // ship heading relative to the waterway axis (rad)
  double width_bottom = 0.0;  // waterway bottom width (m), 0 if unknown
  // Lateral depth profile for bank-force models: total water depth (m, 0 = dry) at the offsets
  // eta_k = profile_start + (k + 0.5) * profile_step from the midship centreline, k = 0..N-1, on
  // each side (BankSample::depth_port / depth_starboard). profile_step = 0 means no profile.
  double profile_start = 0.0;
  double profile_step = 0.0;
  // From these indices on the profile is dry (exactly 0) on each side: a bound for the loops over
  // it (kProfilePoints where the producer does not say).
  std::size_t profile_wet_port = kProfilePoints, profile_wet_starboard = kProfilePoints;
};

struct BankSample : BankGeometry {
  std::array<double, kProfilePoints> depth_port{};
  std::array<double, kProfilePoints> depth_starboard{};
};

/// The scalar part of an EnvironmentSample (everything but the bank sample).
struct EnvironmentValues {
  double rho = 1025.0;                                     // water density (kg/m3)
  double g = 9.80665;                                      // gravity (m/s2)
  double depth = std::numeric_limits<double>::infinity();  // water depth at midship (m)
  double depth_bow = std::numeric_limits<double>::infinity();
  double depth_stern = std::numeric_limits<double>::infinity();
  double water_level = 0.0;  // above the depth datum (m), already included in depth*
  /// Current velocity over ground in the earth frame (north, east, down) in m/s: the direction
  /// the water flows TOWARDS.
  Vec3 current = Vec3::Zero();
  /// Time derivative of the current as the ship sees it, earth frame: dVc/dt + (grad Vc) . x_dot.
  Vec3 current_rate = Vec3::Zero();
  double wind_speed = 0.0;  // true wind speed (m/s) at 10 m
  double wind_from = 0.0;   // true wind direction, COMING FROM, clockwise from north (rad)
  double rho_air = 1.225;
  bool outside_domain = false;  // position outside the bathymetry grid / waterway
};

struct EnvironmentSample : EnvironmentValues {
  BankSample bank;
  /// Back to the defaults except the profile's values (stale, marked absent by profile_step 0),
  /// so a sample reused for every evaluation is not rebuilt (1.6 KB) each time.
  void reset() {
    static_cast<EnvironmentValues&>(*this) = EnvironmentValues{};
    static_cast<BankGeometry&>(bank) = BankGeometry{};
  }
  /// A copy of `o` without its stale profile values: the profile only when o has one.
  void assign(const EnvironmentSample& o) {
    static_cast<EnvironmentValues&>(*this) = o;
    static_cast<BankGeometry&>(bank) = o.bank;
    if (o.bank.profile_step > 0) {
      bank.depth_port = o.bank.depth_port;
      bank.depth_starboard = o.bank.depth_starboard;
    }
  }
};

/// What an evaluation needs of the banks (docs/environment.md, "What is sampled"). The force
/// components read only BankSample::present and the lateral profile; the bank lines, toes and
/// slopes serve the run's bank-contact events and the output, once per tick.
struct SampleNeeds {
  /// Bank lines, toes and slopes. Without them the sample still tells whether there is a bank
  /// (present) but leaves the distances at infinity and the slopes at 0.
  bool bank_lines = true;
  /// The lateral depth profile (bank-force and channel-blockage models; ShipModel says whether
  /// any of its components reads it).
  bool bank_profile = true;
  /// Bank geometry given instead of sampled (held or extrapolated over the stages of a tick):
  /// copied as it is, or, when it is the output sample's own bank, left in place (its profile;
  /// the scalars are reset like the rest of the sample, the caller sets them after the call).
  const BankSample* held_banks = nullptr;
  /// The depths under the bow, midship and stern stations (false: not sampled, left at infinity
  /// and inside the domain; the caller sets them, e.g. extrapolated with the held banks).
  bool station_depths = true;
};

}  // namespace ftsim
