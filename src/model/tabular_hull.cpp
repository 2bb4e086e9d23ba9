#include "ftsim/model/tabular_hull.hpp"

#include <algorithm>
#include <cmath>

#include "ftsim/core/text.hpp"
#include "ftsim/core/units.hpp"

namespace ftsim {

namespace {
constexpr const char* kTermNames[5] = {"beta", "gamma", "chi", "damping", "retardation"};

double at_depth(const math::Table1D& t, double th) { return t.empty() ? 0.0 : t(th); }
}  // namespace

HydroAngles hydrodynamic_angles(double u, double v, double r, double lpp) {
  const double rl = 0.5 * r * lpp;
  // atan2(0, 0) = 0: at rest every angle is 0 and every weight below is 0 as well.
  return {std::atan2(-v, u), std::atan2(rl, u), std::atan2(rl, v)};
}

double tuck_parameter(double speed, double depth, double g) {
  if (!std::isfinite(depth) || depth <= 0) return 0.0;
  const double frh = std::min(std::abs(speed) / std::sqrt(g * depth), 0.95);
  return frh * frh / std::sqrt(1.0 - frh * frh);
}

double depth_froude(double speed, double depth, double g) {
  if (!std::isfinite(depth) || depth <= 0) return 0.0;
  return std::abs(speed) / std::sqrt(g * depth);
}

double mean_advance_angle(const ForceScratch& scratch, const std::vector<int>& props) {
  double s = 0.0, c = 0.0;
  for (int i : props) {
    const double e = scratch.advance_angle[static_cast<std::size_t>(i)];
    s += std::sin(e), c += std::cos(e);
  }
  return props.empty() ? 0.0 : std::atan2(s, c);
}

void TabularHull::bind(const ShipModel& m) {
  lpp_ = m.particulars.lpp;
  draft_ = m.particulars.draft;
  volume_ = m.particulars.volume;
  lpp3_ = std::pow(lpp_, 3);
  uses_eps_ = false;
  main_props_.clear();
  for (std::size_t i = 0; i < m.propellers.size(); ++i)
    if (m.propellers[i].is_main()) main_props_.push_back(static_cast<int>(i));
  th_ref_dof_ = th_ref_angle_ = -1;
  for (int k = 0; k < 3; ++k) {
    angle_ref_[k] = -1;
    for (int d = 0; d < 6; ++d) {
      const auto& t = tables[d][k];
      shares_angle_[d][k] = shares_th_[d][k] = false;
      if (t.second() == "eps") uses_eps_ = true;
      if (t.empty() || !t.second().empty()) continue;  // two-argument tables locate themselves
      if (angle_ref_[k] < 0) angle_ref_[k] = d;
      if (th_ref_dof_ < 0) th_ref_dof_ = d, th_ref_angle_ = k;
      shares_angle_[d][k] =
          math::same_axis(t.table().x_axis(), tables[angle_ref_[k]][k].table().x_axis());
      shares_th_[d][k] =
          math::same_axis(t.table().y_axis(), tables[th_ref_dof_][th_ref_angle_].table().y_axis());
    }
  }
  sf_ref_dof_ = sf_ref_angle_ = -1;
  for (int d = 0; d < 6; ++d)
    for (int k = 0; k < 3; ++k) {
      const DepthTable& sf = speed_factor[d][k];
      sf_shares_[d][k] = false;
      if (sf.empty() || !sf.second().empty() || sf.table().empty()) continue;
      if (sf_ref_dof_ < 0) sf_ref_dof_ = d, sf_ref_angle_ = k;
      const math::Table2D& ref = speed_factor[sf_ref_dof_][sf_ref_angle_].table();
      sf_shares_[d][k] = math::same_axis(sf.table().x_axis(), ref.x_axis()) &&
                         math::same_axis(sf.table().y_axis(), ref.y_axis());
    }
  for (int k = 0; k < 3; ++k) {
    angle_axis_[k] = {};
    if (angle_ref_[k] >= 0) {
      const math::Table2D& t = tables[angle_ref_[k]][k].table();
      angle_axis_[k] = m.axis_ref(t.x_axis(), t.x_index());
    }
  }
  th_axis_ = sf_fn_axis_ = sf_th_axis_ = {};
  if (th_ref_dof_ >= 0) {
    const math::Table2D& t = tables[th_ref_dof_][th_ref_angle_].table();
    th_axis_ = m.axis_ref(t.y_axis(), t.y_index());
  }
  if (sf_ref_dof_ >= 0) {
    const math::Table2D& t = speed_factor[sf_ref_dof_][sf_ref_angle_].table();
    sf_fn_axis_ = m.axis_ref(t.x_axis(), t.x_index());
    sf_th_axis_ = m.axis_ref(t.y_axis(), t.y_index());
  }
  am_ref_ = -1;
  for (std::size_t i = 0; i < added_mass.size(); ++i) {
    if (added_mass[i].empty()) continue;
    if (am_ref_ < 0) am_ref_ = static_cast<int>(i);
    am_shares_[i] =
        math::same_axis(added_mass[i].axis(), added_mass[static_cast<std::size_t>(am_ref_)].axis());
  }
  // Output terms: listed when more than one is active.
  bool active[5] = {false, false, false, false, false};
  for (int k = 0; k < 3; ++k)
    for (int d = 0; d < 6; ++d) active[k] = active[k] || !tables[d][k].empty();
  for (const auto& t : damping) active[3] = active[3] || !t.empty();
  has_damping_ = active[3];
  for (const auto& t : retardation) active[4] = active[4] || !t.empty();
  int n = 0;
  for (bool a : active) n += a ? 1 : 0;
  int next = 0;
  for (int i = 0; i < 5; ++i) term_index_[i] = n > 1 && active[i] ? next++ : -1;
}

std::vector<std::string> TabularHull::term_names() const {
  std::vector<std::string> out;
  for (int i = 0; i < 5; ++i)
    if (term_index_[i] >= 0) out.push_back(kTermNames[i]);
  return out;
}

unsigned TabularHull::provides() const {
  unsigned bits = 0;
  if (!added_mass[10].empty()) bits |= kHeaveAddedMass;  // Z_wdot
  if (!added_mass[8].empty()) bits |= kRollAddedMass;    // K_pdot
  if (!added_mass[13].empty()) bits |= kPitchAddedMass;  // M_qdot
  if (!damping[2].empty()) bits |= kHeaveDamping;        // Z_w
  if (!damping[0].empty()) bits |= kRollDamping;         // K_p
  if (!damping[5].empty()) bits |= kPitchDamping;        // M_q
  return bits;
}

double TabularHull::t_over_h(const EnvironmentSample& env) const {
  return std::isfinite(env.depth) && env.depth > 0 ? draft_ / env.depth : 0.0;
}

void TabularHull::add_mass(const ForceInput& in, Mat6& M) const {
  const double th = t_over_h(*in.env);
  const double k3 = 0.5 * in.env->rho * lpp3_;
  const double k4 = k3 * lpp_, k5 = k4 * lpp_;
  // T/h located once for the tables on the same axis (at(bracket(x)) == operator()(x) exactly).
  const math::Bracket b =
      am_ref_ >= 0 ? added_mass[static_cast<std::size_t>(am_ref_)].bracket(th) : math::Bracket{};
  auto a = [&](int i) {
    const math::Table1D& t = added_mass[static_cast<std::size_t>(i)];
    return t.empty() ? 0.0 : t.at(am_shares_[static_cast<std::size_t>(i)] ? b : t.bracket(th));
  };
  // thesis (3.45)-(3.50): hydrodynamic inertia X_udot u_dot, ... moved to the left-hand side.
  M(kSurge, kSurge) -= a(0) * k3;
  M(kSway, kSway) -= a(1) * k3;
  M(kSway, kYaw) -= a(2) * k4;
  M(kSway, kRoll) -= a(3) * k4;
  M(kYaw, kSway) -= a(4) * k4;
  M(kYaw, kYaw) -= a(5) * k5;
  M(kYaw, kRoll) -= a(6) * k5;
  M(kRoll, kSway) -= a(7) * k4;
  M(kRoll, kRoll) -= a(8) * k5;
  M(kRoll, kYaw) -= a(9) * k5;
  M(kHeave, kHeave) -= a(10) * k3;
  M(kHeave, kPitch) -= a(11) * k4;
  M(kPitch, kHeave) -= a(12) * k4;
  M(kPitch, kPitch) -= a(13) * k5;
  M(kSurge, kPitch) -= a(14) * k4;  // X_qdot q_dot, (3.45)
  M(kPitch, kSurge) -= a(15) * k4;  // M_udot u_dot, (3.49)
}

double TabularHull::max_t_over_h() const {
  double m = std::numeric_limits<double>::infinity();
  for (const auto& dof : tables)
    for (const auto& t : dof) m = std::min(m, t.max_t_over_h());
  return m;
}

Vec6 TabularHull::forces(const ForceInput& in, ForceScratch& scratch) const {
  const auto& env = *in.env;
  const double u = in.nu_r[kSurge], v = in.nu_r[kSway], r = in.nu_r[kYaw];
  const double L = lpp_, T = draft_, rho = env.rho;
  const double th = t_over_h(env);
  const HydroAngles ang = hydrodynamic_angles(u, v, r, L);
  const double rl = 0.5 * r * L;
  const double wgt[3] = {u * u + v * v, u * u + rl * rl, v * v + rl * rl};
  const double arg[3] = {ang.beta, ang.gamma, ang.chi};
  const double speed = std::hypot(u, v);
  const double fnh = depth_froude(speed, env.depth, env.g);
  const double eps = uses_eps_ ? mean_advance_angle(scratch, main_props_) : 0.0;
  // Locate each angle and T/h once for all tables (bind()); a table with other breakpoints
  // locates for itself.
  math::Bracket b_arg[3], b_th, b_sf_fn, b_sf_th;
  for (int k = 0; k < 3; ++k)
    if (angle_ref_[k] >= 0) b_arg[k] = scratch.locate(angle_axis_[k], arg[k]);
  if (th_ref_dof_ >= 0) b_th = scratch.locate(th_axis_, th);
  if (sf_ref_dof_ >= 0) {
    b_sf_fn = scratch.locate(sf_fn_axis_, fnh);
    b_sf_th = scratch.locate(sf_th_axis_, th);
  }
  auto value = [&](int dof, int k) {
    const DepthTable& t = tables[dof][k];
    if (t.empty()) return 0.0;
    double c;
    if (!t.second().empty()) {
      c = t(arg[k], t.second() == "eps" ? eps : fnh, th);
    } else {
      const math::Table2D& tab = t.table();
      c = tab.at(shares_angle_[dof][k] ? b_arg[k] : tab.bracket_x(arg[k]),
                 shares_th_[dof][k] ? b_th : tab.bracket_y(th));
    }
    const DepthTable& sf = speed_factor[dof][k];
    if (sf.empty()) return c;
    return c * (sf_shares_[dof][k] ? sf.table().at(b_sf_fn, b_sf_th) : sf(fnh, th));
  };
  const double q_lt = 0.5 * rho * L * T;
  // Heave and pitch: the beta term scales with the displacement and the Tuck parameter (squat),
  // thesis (3.59), (3.61).
  const double delta = rho * env.g * volume_;
  const double tuh = tuck_parameter(speed, env.depth, env.g);
  Vec6 term[3];
  for (int k = 0; k < 3; ++k) {
    Vec6& f = term[k];
    f[kSurge] = q_lt * wgt[k] * value(kSurge, k);    // thesis (3.57)
    f[kSway] = q_lt * wgt[k] * value(kSway, k);      // thesis (3.58)
    f[kYaw] = q_lt * L * wgt[k] * value(kYaw, k);    // thesis (3.62)
    f[kRoll] = q_lt * T * wgt[k] * value(kRoll, k);  // thesis (3.60)
    f[kHeave] = k == kBeta ? delta * tuh * value(kHeave, k) : q_lt * wgt[k] * value(kHeave, k);
    f[kPitch] =
        k == kBeta ? delta * L * tuh * value(kPitch, k) : q_lt * T * wgt[k] * value(kPitch, k);
  }
  Vec6 f = term[0] + term[1] + term[2];
  // Linear damping and coupling, (3.59)-(3.61): primes on 1/2 rho L^n sqrt(g L) (K_up: L^4).
  Vec6 lin = Vec6::Zero();
  if (has_damping_) {
    const double w = in.nu_r[kHeave], p = in.nu_r[kRoll], q = in.nu_r[kPitch];
    const double h2 = 0.5 * rho * L * L, h3 = h2 * L, h4 = h3 * L;
    const double uref = std::sqrt(env.g * L);
    auto c = [&](int i) { return at_depth(damping[static_cast<std::size_t>(i)], th); };
    lin[kRoll] = h4 * (c(0) * uref + c(1) * u) * p;
    lin[kHeave] = uref * (h2 * c(2) * w + h3 * c(3) * q);
    lin[kPitch] = uref * (h3 * c(4) * w + h4 * c(5) * q);
    f += lin;
  }
  if (scratch.terms) {
    for (int k = 0; k < 3; ++k)
      if (term_index_[k] >= 0) scratch.terms[term_index_[k]] = term[k];
    if (term_index_[3] >= 0) scratch.terms[term_index_[3]] = lin;
    if (term_index_[4] >= 0) scratch.terms[term_index_[4]] = Vec6::Zero();  // set by dynamics
  }
  return f;
}

bool TabularHull::has_acceleration_forces() const {
  for (const auto& t : retardation)
    if (!t.empty()) return true;
  return false;
}

Vec6 TabularHull::acceleration_forces(const ForceInput& in, const Vec6& a) const {
  // Retardation (3.52)-(3.53), primes on 1/2 rho L^3 (Z_udot, Z_vdot), L^4 (Z_rdot, M_vdot),
  // L^5 (M_rdot).
  const double th = t_over_h(*in.env);
  const double k3 = 0.5 * in.env->rho * lpp3_, k4 = k3 * lpp_, k5 = k4 * lpp_;
  auto c = [&](int i) { return at_depth(retardation[static_cast<std::size_t>(i)], th); };
  Vec6 f = Vec6::Zero();
  f[kHeave] =
      k3 * c(0) * a[kSurge] + k3 * c(1) * std::abs(a[kSway]) + k4 * c(2) * std::abs(a[kYaw]);
  f[kPitch] = k4 * c(3) * std::abs(a[kSway]) + k5 * c(4) * std::abs(a[kYaw]);
  return f;
}

}  // namespace ftsim
