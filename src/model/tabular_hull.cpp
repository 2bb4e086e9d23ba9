#include "ftsim/model/tabular_hull.hpp"

#include <algorithm>
#include <cmath>

#include "ftsim/core/units.hpp"
#include "ftsim/model/ship_loader.hpp"

namespace ftsim {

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

void TabularHull::bind(const ShipModel& m) {
  lpp_ = m.particulars.lpp;
  draft_ = m.particulars.draft;
  volume_ = m.particulars.volume;
  lpp3_ = std::pow(lpp_, 3);
  for (int k = 0; k < 3; ++k) {
    angle_ref_[k] = -1;
    for (int d = 0; d < 6; ++d) {
      const auto& t = tables[d][k];
      if (t.empty()) continue;
      if (angle_ref_[k] < 0) angle_ref_[k] = d;
      if (th_ref_dof_ < 0) th_ref_dof_ = d, th_ref_angle_ = k;
      shares_angle_[d][k] =
          math::same_axis(t.table().x_axis(), tables[angle_ref_[k]][k].table().x_axis());
      shares_th_[d][k] =
          math::same_axis(t.table().y_axis(), tables[th_ref_dof_][th_ref_angle_].table().y_axis());
    }
  }
  am_ref_ = -1;
  for (std::size_t i = 0; i < added_mass.size(); ++i) {
    if (added_mass[i].empty()) continue;
    if (am_ref_ < 0) am_ref_ = static_cast<int>(i);
    am_shares_[i] =
        math::same_axis(added_mass[i].axis(), added_mass[static_cast<std::size_t>(am_ref_)].axis());
  }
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
}

double TabularHull::max_t_over_h() const {
  double m = std::numeric_limits<double>::infinity();
  for (const auto& dof : tables)
    for (const auto& t : dof) m = std::min(m, t.max_t_over_h());
  return m;
}

Vec6 TabularHull::forces(const ForceInput& in, ForceScratch&) const {
  const auto& env = *in.env;
  // Roll, heave and pitch damping and restoring come from the hydrostatics component.
  const double u = in.nu_r[kSurge], v = in.nu_r[kSway], r = in.nu_r[kYaw];
  const double L = lpp_, T = draft_, rho = env.rho;
  const double th = t_over_h(env);
  const HydroAngles ang = hydrodynamic_angles(u, v, r, L);
  const double rl = 0.5 * r * L;
  const double wgt[3] = {u * u + v * v, u * u + rl * rl, v * v + rl * rl};
  const double arg[3] = {ang.beta, ang.gamma, ang.chi};
  // Locate each angle and T/h once for all tables (bind()); a table with other breakpoints
  // locates for itself.
  math::Bracket b_arg[3], b_th;
  for (int k = 0; k < 3; ++k)
    if (angle_ref_[k] >= 0) b_arg[k] = tables[angle_ref_[k]][k].table().bracket_x(arg[k]);
  if (th_ref_dof_ >= 0) b_th = tables[th_ref_dof_][th_ref_angle_].table().bracket_y(th);
  auto value = [&](int dof, int k) {
    const DepthTable& t = tables[dof][k];
    if (t.empty()) return 0.0;
    const math::Table2D& tab = t.table();
    return tab.at(shares_angle_[dof][k] ? b_arg[k] : tab.bracket_x(arg[k]),
                  shares_th_[dof][k] ? b_th : tab.bracket_y(th));
  };
  auto sum = [&](int dof, int first_angle) {
    double s = 0.0;
    for (int k = first_angle; k < 3; ++k) s += wgt[k] * value(dof, k);
    return s;
  };
  const double q_lt = 0.5 * rho * L * T;
  Vec6 f;
  f[kSurge] = q_lt * sum(kSurge, 0);    // thesis (3.57)
  f[kSway] = q_lt * sum(kSway, 0);      // thesis (3.58)
  f[kYaw] = q_lt * L * sum(kYaw, 0);    // thesis (3.62)
  f[kRoll] = q_lt * T * sum(kRoll, 0);  // thesis (3.60)
  // Heave and pitch: the beta term scales with the displacement and the Tuck parameter (squat),
  // thesis (3.59), (3.61).
  const double delta = rho * env.g * volume_;
  const double tuh = tuck_parameter(std::hypot(u, v), env.depth, env.g);
  f[kHeave] = delta * tuh * value(kHeave, kBeta) + q_lt * sum(kHeave, 1);
  f[kPitch] = delta * L * tuh * value(kPitch, kBeta) + q_lt * T * sum(kPitch, 1);
  return f;
}

std::unique_ptr<TabularHull> read_tabular_hull(const io::XmlSection& sec, const ShipModel&) {
  auto h = std::make_unique<TabularHull>();
  static const char* dof_names[6] = {"X", "Y", "Z", "K", "M", "N"};
  static const char* angle_names[3] = {"beta", "gamma", "chi"};
  int found = 0;
  for (int d = 0; d < 6; ++d)
    for (int a = 0; a < 3; ++a) {
      h->tables[d][a] = read_depth_table(sec, std::string(dof_names[d]) + "_" + angle_names[a]);
      found += h->tables[d][a].empty() ? 0 : 1;
    }
  if (found == 0) throw InputError(sec.where(), "tabular hull has no coefficient tables");
  for (const auto& t : sec.tables) {
    bool known = t.name == "added_mass";
    for (int d = 0; d < 6 && !known; ++d)
      for (int a = 0; a < 3; ++a)
        if (t.name == std::string(dof_names[d]) + "_" + angle_names[a]) known = true;
    if (!known) throw InputError(t.where(), "unknown table '" + t.name + "' in tabular hull");
  }
  if (const io::XmlTable* am = sec.find_table("added_mass")) {
    math::Axis th;
    th.name = "added_mass:T/h";
    th.breakpoints = am->column("T/h", "-");
    for (std::size_t i = 0; i < TabularHull::kAddedMassNames.size(); ++i) {
      const std::string n(TabularHull::kAddedMassNames[i]);
      if (!am->find_col(n)) continue;
      h->added_mass[i] = math::Table1D(th, am->column(n, "-"), am->where());
    }
  }
  return h;
}

namespace {
const ComponentRegistrar kReg("tabular_hull", [](const io::XmlSection& s, const ShipModel& m) {
  return std::unique_ptr<ForceComponent>(read_tabular_hull(s, m));
});
}  // namespace

}  // namespace ftsim
