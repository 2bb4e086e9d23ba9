// Wind on the Esso Osaka model (config/ships/esso_osaka_model: the windage of Blendermann (1994)
// for a loaded tanker with the projected areas of the data README, tools/esso_osaka_model.py,
// docs/esso_osaka.md). The force at the records' MEASURED relative wind is the closed form
// 1/2 rho_a V^2 A C by hand; a replay of a record feels the wind (with and without the record's
// wind columns) by about the quasi-steady amount; the wind's share of the forces on a record.
// Data: ../shared/data/esso_osaka (FRT-DS-ESSO; Wakita et al. 2022, Miyauchi et al. 2022;
// CC BY-NC-SA 4.0). The zigzag tests of the campaign are not used.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "ftsim/analysis/replay.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/shipfile/ship_loader.hpp"

using namespace ftsim;
using namespace ftsim::analysis;

namespace {

const std::string kShip = "config/ships/esso_osaka_model";
const std::string kData = "../shared/data/esso_osaka/";

// The data README's projected areas, L_pp, and Blendermann's (1994) "tanker, loaded" set
// (Fossen 2021, section 10.1): CD_t, CD_l,AF at head and stern wind, delta.
constexpr double kAF = 0.135, kAL = 0.520, kL = 3.0, kRhoAir = 1.225;
constexpr double kCdt = 0.70, kCdlBow = 0.90, kCdlStern = 0.55, kDelta = 0.40;

struct Coeffs {
  double cx, cy, cn;
};

/// Blendermann's coefficients at the apparent wind angle g (coming FROM, 0..pi from
/// starboard) in ftsim's signs (Y starboard, N bow to starboard): written out from the
/// formula, independent of the ship file's table.
Coeffs blendermann(double g) {
  const double cdl_af = g <= 0.5 * std::numbers::pi ? kCdlBow : kCdlStern;
  const double cdl = cdl_af * kAF / kAL;
  const double s2 = std::sin(2 * g);
  const double den = 1 - 0.5 * kDelta * (1 - cdl / kCdt) * s2 * s2;
  const double cy = -kCdt * std::sin(g) / den;
  return {-cdl_af * std::cos(g) / den, cy, -0.18 * (g - 0.5 * std::numbers::pi) * cy};
}

/// Wind force by hand from the measured relative wind (speed, direction coming from relative
/// to the bow, positive from starboard).
Vec6 by_hand(double v_rel, double g_rel) {
  const double g = std::remainder(g_rel, 2 * std::numbers::pi);
  const double sg = g < 0 ? -1.0 : 1.0;
  const Coeffs c = blendermann(std::abs(g));
  const double q = 0.5 * kRhoAir * v_rel * v_rel;
  Vec6 f = Vec6::Zero();
  f[kSurge] = q * kAF * c.cx;
  f[kSway] = q * kAL * sg * c.cy;
  f[kYaw] = q * kAL * kL * sg * c.cn;
  return f;
}

struct Sample {
  Vec6 eta = Vec6::Zero(), nu = Vec6::Zero();
  double wind_speed = 0, wind_from = 0, v_rel = 0, g_rel = 0, rudder = 0, rps = 0;
};

std::vector<Sample> read_samples(const std::string& file) {
  const io::CsvTable t = io::read_csv(kData + file);
  std::vector<Sample> out;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    Sample s;
    s.eta[kYaw] = t.number(i, "psi_hat [rad]");
    s.nu[kSurge] = t.number(i, "u_velo [m/s]");
    s.nu[kSway] = t.number(i, "vm_velo [m/s]");
    s.nu[kYaw] = t.number(i, "r_angvelo [rad/s]");
    s.wind_speed = t.number(i, "wind_velo_true [m/s]");
    s.wind_from = t.number(i, "wind_dir_true [rad]");
    s.v_rel = t.number(i, "wind_velo_relative_mid [m/s]");
    s.g_rel = t.number(i, "wind_dir_relative_mid [rad]");
    s.rudder = t.number(i, "delta_rudder [rad]");
    s.rps = t.number(i, "n_prop [rps]");
    out.push_back(s);
  }
  return out;
}

Vec6 wind_on(const ShipModel& ship, const Sample& s) {
  EnvironmentSample env;
  env.wind_speed = s.wind_speed;
  env.wind_from = s.wind_from;
  ForceInput in;
  in.eta = s.eta;
  in.nu = s.nu;
  in.nu_r = s.nu;
  in.env = &env;
  ForceScratch scratch;
  return ship.find_component("wind")->forces(in, scratch);
}

/// A part of a record (samples [i0, i1)) as its own record: the replay starts from the
/// measured state at i0, as a fit segment does (docs/fit.md).
MeasuredRecord cut(const MeasuredRecord& r, std::size_t i0, std::size_t i1) {
  MeasuredRecord s;
  s.file = r.file;
  auto part = [&](const std::vector<double>& v) {
    return v.empty() ? v : std::vector<double>(v.begin() + i0, v.begin() + i1);
  };
  s.t = part(r.t), s.x = part(r.x), s.y = part(r.y), s.heading = part(r.heading);
  s.u = part(r.u), s.v = part(r.v), s.r = part(r.r), s.rudder = part(r.rudder);
  s.rps = part(r.rps), s.wind_speed = part(r.wind_speed), s.wind_from = part(r.wind_from);
  return s;
}

std::size_t column(const Trajectory& t, const std::string& name) {
  for (std::size_t k = 0; k < t.columns.size(); ++k)
    if (t.columns[k].name == name) return k;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

}  // namespace

TEST(EssoWind, ComponentAtATableAngleIsTheClosedForm) {
  const auto ship = load_ship(kShip);
  // At rest, heading north, 5 m/s FROM the east (beam wind from starboard, a table row):
  // Y = 1/2 rho_a V^2 A_L (-CD_t), no X, no N (centroid at midship).
  Sample s;
  s.wind_speed = 5.0;
  s.wind_from = 0.5 * std::numbers::pi;
  const Vec6 f = wind_on(*ship, s);
  EXPECT_NEAR(f[kSway], -0.5 * 1.225 * 25 * 0.520 * 0.70, 1e-9);  // -5.573 N
  EXPECT_NEAR(f[kSurge], 0.0, 1e-9);
  EXPECT_NEAR(f[kYaw], 0.0, 1e-9);
  // Head wind 4 m/s, ship at 0.5 m/s: V_a = 4.5 m/s, X = q A_F (-CD_l,AF bow).
  s.wind_speed = 4.0;
  s.wind_from = 0;
  s.nu[kSurge] = 0.5;
  EXPECT_NEAR(wind_on(*ship, s)[kSurge], -0.5 * 1.225 * 4.5 * 4.5 * 0.135 * 0.90, 1e-9);
}

TEST(EssoWind, ForceAtTheMeasuredRelativeWindIsWhatTheCoefficientsGiveByHand) {
  // The component forms the apparent wind from the record's TRUE wind and the measured
  // velocity; the record's own relative-wind columns must give the same force by the formula
  // (coming-from convention of both columns; table vs formula within 0.002 of a coefficient).
  const auto ship = load_ship(kShip);
  const auto samples = read_samples("turning/turn_14-Oct-2020_15_06_53.csv");
  int checked = 0;
  double worst_y = 0;
  for (std::size_t i = 0; i < samples.size(); i += 10) {
    const Sample& s = samples[i];
    if (s.v_rel < 0.5) continue;
    const Vec6 f = wind_on(*ship, s), h = by_hand(s.v_rel, s.g_rel);
    const double q = 0.5 * kRhoAir * s.v_rel * s.v_rel;
    EXPECT_NEAR(f[kSurge], h[kSurge], q * kAF * 0.0025 + 1e-4) << "t sample " << i;
    EXPECT_NEAR(f[kSway], h[kSway], q * kAL * 0.0025 + 1e-4) << "t sample " << i;
    EXPECT_NEAR(f[kYaw], h[kYaw], q * kAL * kL * 0.0025 + 1e-4) << "t sample " << i;
    worst_y = std::max(worst_y, std::abs(f[kSway]));
    ++checked;
  }
  EXPECT_GT(checked, 100);
  EXPECT_GT(worst_y, 2.0);  // the record's gusts reach 5.5 m/s: several N of side force
}

TEST(EssoWind, ReplayFeelsTheWindByTheQuasiSteadyAmount) {
  // turn_14-Oct-2020_15_06_53 from 135 s, 30 s (the campaign's strongest cross wind while
  // under way, ~3.3 m/s RMS across the ship at 0.29 m/s): replayed from the measured state
  // with and without the record's wind columns. Hand estimate of the sway the wind adds: the
  // drift Y_wind / (1/2 rho L d U |Y'_v|) (Y'_v -0.40 of the ship file) through the sway lag
  // tau = (m + m_y) / (1/2 rho L d U |Y'_v|) (m 244.6 kg, m_y = m'_y 1/2 rho L^2 d = 226 kg),
  // from zero at the segment's start (both replays start from the same measured state).
  const auto ship = load_ship(kShip);
  const auto env = make_environment(EnvironmentSpec{}, ship->particulars);
  const std::string file = "turning/turn_14-Oct-2020_15_06_53.csv";
  const MeasuredRecord whole = read_record(kData + file, esso_osaka_mapping());
  const auto samples = read_samples(file);
  std::size_t i0 = 0;
  while (whole.t[i0] < 135.0 - 1e-9) ++i0;
  const std::size_t i1 = i0 + 301;
  const MeasuredRecord with = cut(whole, i0, i1);
  MeasuredRecord without = with;
  without.wind_speed.clear();
  without.wind_from.clear();
  ReplayOptions opt;
  opt.dt = 0.025;
  const ReplayResult a = replay(*ship, *env, with, opt), b = replay(*ship, *env, without, opt);
  ASSERT_EQ(a.comparison.rows.size(), b.comparison.rows.size());
  const std::size_t kv = column(a.comparison, "v_simulated"),
                    ku = column(a.comparison, "u_simulated");
  double dv2 = 0, du2 = 0, est2 = 0, ysum2 = 0, lagged = 0;
  const std::size_t n = a.comparison.rows.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double dv = a.comparison.rows[k][kv] - b.comparison.rows[k][kv];
    const double du = a.comparison.rows[k][ku] - b.comparison.rows[k][ku];
    dv2 += dv * dv;
    du2 += du * du;
    const Sample& s = samples[i0 + k];
    const double y = by_hand(s.v_rel, s.g_rel)[kSway];
    const double u = std::max(std::hypot(s.nu[kSurge], s.nu[kSway]), 0.1);
    const double damping = 0.5 * 1000 * 3.0 * 0.201 * u * 0.399893;  // N per m/s of sway
    const double tau = (244.6 + 226.1) / damping;
    if (k > 0) lagged += (y / damping - lagged) * (1 - std::exp(-0.1 / tau));  // 0.1 s samples
    est2 += lagged * lagged;
    ysum2 += y * y;
  }
  const double m = static_cast<double>(n);
  const double dv = std::sqrt(dv2 / m), du = std::sqrt(du2 / m), est = std::sqrt(est2 / m);
  std::cout << "30 s replay, wind vs no wind: RMS dv " << dv << " m/s, du " << du
            << " m/s; lagged quasi-steady estimate " << est << " m/s; RMS side force "
            << std::sqrt(ysum2 / m) << " N\n";
  // Within a factor 3 of the estimate: the estimate leaves out that the wind's yaw moment turns
  // the ship as well (and the yaw couples back into the sway).
  EXPECT_GT(dv, est / 3);
  EXPECT_LT(dv, 3 * est);
  EXPECT_GT(du, 1e-3);
}

TEST(EssoWind, WindShareOfTheForcesOnARecord) {
  // Every component at the measured states of random_31-Jul-2020_12_29_58 (mean true wind
  // 1.9 m/s, the records' typical 1.6), with the measured rudder and propeller rate: RMS of
  // the wind force against the sum of the hull, propeller and rudder forces, under way.
  const auto ship = load_ship(kShip);
  const auto env = make_environment(EnvironmentSpec{}, ship->particulars);
  const auto samples = read_samples("random/random_31-Jul-2020_12_29_58.csv");
  Vec6 w2 = Vec6::Zero(), o2 = Vec6::Zero();
  int n = 0;
  ForceScratch scratch;
  scratch.reserve_axes(ship->axis_count());
  for (const Sample& s : samples) {
    if (std::hypot(s.nu[kSurge], s.nu[kSway]) < 0.1) continue;
    EnvironmentSample es;
    env->sample_into(0, s.eta, s.nu, ship->particulars, SampleNeeds{}, es);
    es.wind_speed = s.wind_speed;
    es.wind_from = s.wind_from;
    Actuators act;
    act.rudder.assign(ship->rudders.size(), s.rudder);
    act.rps.assign(ship->propellers.size(), s.rps);
    ForceInput in;
    in.eta = s.eta;
    in.nu = s.nu;
    in.nu_r = s.nu;
    in.act = &act;
    in.env = &es;
    scratch.resize(ship->propellers.size());
    Vec6 wind = Vec6::Zero(), other = Vec6::Zero();
    for (const auto& c : ship->components()) {
      const Vec6 f = c->forces(in, scratch);
      (c->name() == "wind" ? wind : other) += f;
    }
    w2 += wind.cwiseProduct(wind);
    o2 += other.cwiseProduct(other);
    ++n;
  }
  ASSERT_GT(n, 1000);
  const Vec6 w = (w2 / n).cwiseSqrt(), o = (o2 / n).cwiseSqrt();
  std::cout << "RMS wind X " << w[kSurge] << " N, Y " << w[kSway] << " N, N " << w[kYaw]
            << " N m; RMS hull + propeller + rudder X " << o[kSurge] << " N, Y " << o[kSway]
            << " N, N " << o[kYaw] << " N m\n";
  // The estimate of docs/esso_osaka.md: ~0.6 N of side force at 1.6 m/s against ~2 N of hull
  // side force. Not zero, not the larger part.
  for (int k : {kSurge, kSway, kYaw}) {
    EXPECT_GT(w[k], 0.05 * o[k]) << k;
    EXPECT_LT(w[k], 1.0 * o[k]) << k;
  }
}
