#include "ftsim/model/tabular_propeller.hpp"

#include <algorithm>
#include <cmath>

#include "ftsim/core/units.hpp"
#include "ftsim/model/tabular_hull.hpp"

namespace ftsim {

void TabularPropeller::bind(const ShipModel& m) {
  spec_ = m.propellers.at(static_cast<std::size_t>(index));
  name_ = "propeller" + std::to_string(spec_.id);
  lpp_ = m.particulars.lpp;
  draft_ = m.particulars.draft;
  const bool all = !ct_star.empty() && !thrust_deduction.empty() && !wake.empty();
  const auto& ct = ct_star.table();
  wake_shares_th_ = all && math::same_axis(wake.table().y_axis(), ct.y_axis());
  td_shares_th_ = all && math::same_axis(thrust_deduction.table().y_axis(), ct.y_axis());
  td_shares_eps_ = all && math::same_axis(thrust_deduction.table().x_axis(), ct.x_axis());
  wake_beta_axis_ = ct_eps_axis_ = ct_th_axis_ = {};
  if (all) {
    wake_beta_axis_ = m.axis_ref(wake.table().x_axis(), wake.table().x_index());
    ct_eps_axis_ = m.axis_ref(ct.x_axis(), ct.x_index());
    ct_th_axis_ = m.axis_ref(ct.y_axis(), ct.y_index());
  }
  induced_ = has_induced();
  induced_mass_ = false;
  for (const auto& t : induced_added_mass) induced_mass_ = induced_mass_ || !t.empty();
  phi_design_ = blade_pitch_angle(spec_.design_pitch_ratio);
}

double blade_pitch_angle(double pitch_ratio) { return std::atan(pitch_ratio / (0.7 * units::pi)); }

double cpp_equivalent_advance_angle(double eps, double design_pitch_ratio, double pitch_ratio) {
  return units::wrap_pi(eps + blade_pitch_angle(design_pitch_ratio) -
                        blade_pitch_angle(pitch_ratio));
}

double TabularPropeller::thrust(double u_p, double n, double th, double rho, double* eps,
                                double pitch_ratio) const {
  const double D = spec_.diameter;
  const double vt = 0.7 * units::pi * n * D;  // blade section speed at 0.7 R
  double e = std::atan2(u_p, vt);             // eps* in (-pi, pi]
  if (spec_.is_cpp() && !std::isnan(pitch_ratio))
    e = cpp_equivalent_advance_angle(e, spec_.design_pitch_ratio, pitch_ratio);
  if (eps) *eps = e;
  const double vr2 = u_p * u_p + vt * vt;
  return ct_star(e, th) * 0.5 * rho * vr2 * 0.25 * units::pi * D * D;
}

double TabularPropeller::max_t_over_h() const {
  // A constant `w` holds at every depth.
  double m =
      std::min({ct_star.max_t_over_h(), thrust_deduction.max_t_over_h(),
                wake_constant ? std::numeric_limits<double>::infinity() : wake.max_t_over_h()});
  for (const auto& d : induced)
    for (const auto& t : d) m = std::min(m, t.max_t_over_h());
  return m;
}

Vec6 TabularPropeller::forces(const ForceInput& in, ForceScratch& scratch) const {
  const auto& env = *in.env;
  const double th = std::isfinite(env.depth) && env.depth > 0 ? draft_ / env.depth : 0.0;
  const double u = in.nu_r[kSurge], v = in.nu_r[kSway], r = in.nu_r[kYaw];
  const std::size_t i = static_cast<std::size_t>(index);
  const double n = in.act->rps[i];
  // A controllable-pitch propeller reads its design-pitch tables at the equivalent advance angle
  // (docs/tabular_model.md, "Controllable pitch"): its blade angle at 0.7 R differs from the
  // design one by phi_design - phi(P/D), and the section's angle of attack is kept.
  double shift = 0.0;
  if (spec_.is_cpp()) {
    if (in.act->pitch.size() <= i)
      throw SimulationError(name_ +
                            " is controllable-pitch: the actuator state has no pitch ratio");
    shift = phi_design_ - blade_pitch_angle(in.act->pitch[i]);
  }
  const double beta_p = scratch.atan2(-(v + spec_.x * r), u);
  // (each table value as DepthTable::operator() gives it: at(bracket_x, bracket_y) is exact)
  const bool shared = wake_shares_th_ || td_shares_th_ || td_shares_eps_;
  const math::Bracket b_th = shared ? scratch.locate(ct_th_axis_, th) : math::Bracket{};
  const double w = wake_shares_th_ ? wake.table().at(scratch.locate(wake_beta_axis_, beta_p), b_th)
                                   : wake(beta_p, th);
  const double u_p = (u - spec_.y * r) * (1.0 - w);
  double eps = 0.0;
  math::Bracket b_eps;
  double T = 0.0;
  {  // thrust(), with the located brackets when the tables share axes
    const double D = spec_.diameter;
    const double vt7 = 0.7 * units::pi * n * D;
    eps = std::atan2(u_p, vt7);
    if (spec_.is_cpp()) eps = units::wrap_pi(eps + shift);
    const double vr2 = u_p * u_p + vt7 * vt7;
    double ct = 0.0;
    if (shared) {
      b_eps = scratch.locate(ct_eps_axis_, eps);
      ct = ct_star.table().at(b_eps, b_th);
    } else {
      ct = ct_star(eps, th);
    }
    T = ct * 0.5 * env.rho * vr2 * 0.25 * units::pi * D * D;
  }
  // Thrust deduction, thesis (3.69): quadrant of eps* (1: [0, 90), 2: [90, 180], 3, 4 negative).
  const double vt = std::abs(0.7 * units::pi * n * spec_.diameter);
  const double phi_star = scratch.atan2(std::abs(v), vt);  // (3.70)
  const math::Table2D& td = thrust_deduction.table();
  double t = td_shares_th_ || td_shares_eps_ ? td.at(td_shares_eps_ ? b_eps : td.bracket_x(eps),
                                                     td_shares_th_ ? b_th : td.bracket_y(th))
                                             : thrust_deduction(eps, th);
  const double deg90 = 0.5 * units::pi;
  if (eps >= 0 && eps < deg90)
    t += phi_star * xi1;
  else if (eps < -deg90)
    t += phi_star * xi3;
  else if (eps < 0)
    t += phi_star * xi4;
  const double X = (1.0 - t) * T;  // (3.68)
  scratch.thrust[i] = T;
  scratch.advance_angle[i] = eps;
  scratch.inflow_speed[i] = u_p;
  Vec6 f = Vec6::Zero();
  f[kSurge] = X;
  f[kPitch] = spec_.z * X;  // moment of the thrust about the origin: M = z_P X
  f[kYaw] = -spec_.y * X;   // off-centre thrust
  if (!induced_) return f;
  // Propeller-induced hull forces (3.72)-(3.76) (the acceleration terms are in add_mass).
  const HydroAngles ang = hydrodynamic_angles(u, v, r, lpp_);
  static constexpr int kDof[5] = {kSway, kHeave, kRoll, kPitch, kYaw};
  const double scale[5] = {k1, k3, draft_, lpp_, lpp_};
  const double osc_scale[5] = {1.0, 1.0, draft_, lpp_, lpp_};
  const bool osc = !oscillation[0].empty();
  const double omega = osc ? oscillation[0](eps) : 0.0;
  Vec6 hull = Vec6::Zero();
  for (int d = 0; d < 5; ++d) {
    double c = induced[d][0](ang.beta, eps, th) + induced[d][1](ang.gamma, eps, th);
    double val = scale[d] * T * c;
    if (osc && !oscillation[1 + d].empty()) {
      const double phase = oscillation[6 + d].empty() ? 0.0 : oscillation[6 + d](eps);
      val += k2 * osc_scale[d] * T * oscillation[1 + d](eps) * std::cos(omega * in.t + phase);
    }
    hull[kDof[d]] = val;
  }
  if (scratch.terms) {
    scratch.terms[0] = f;
    scratch.terms[1] = hull;
  }
  return f + hull;
}

bool TabularPropeller::has_induced() const {
  for (const auto& d : induced)
    for (const auto& t : d)
      if (!t.empty()) return true;
  if (!oscillation[0].empty()) return true;
  for (const auto& t : induced_added_mass)
    if (!t.empty()) return true;
  return false;
}

void TabularPropeller::add_mass(const ForceInput& in, Mat6& M) const {
  if (!induced_mass_) return;
  const auto& env = *in.env;
  const double th = std::isfinite(env.depth) && env.depth > 0 ? draft_ / env.depth : 0.0;
  const double n = in.act->rps[static_cast<std::size_t>(index)];
  const double load = std::abs(n / spec_.max_rps);
  const double l3 = 0.5 * env.rho * lpp_ * lpp_ * lpp_, l4 = l3 * lpp_, l5 = l4 * lpp_;
  auto a = [&](int i) {
    const auto& t = induced_added_mass[static_cast<std::size_t>(i)];
    return t.empty() ? 0.0 : load * t(th);
  };
  // |n/n_max| (Y_vdot_n v_dot + Y_rdot_n r_dot), ... of (3.72), (3.74), (3.76).
  M(kSway, kSway) -= a(0) * l3;
  M(kSway, kYaw) -= a(1) * l4;
  M(kRoll, kSway) -= a(2) * l4;
  M(kRoll, kYaw) -= a(3) * l5;
  M(kYaw, kSway) -= a(4) * l4;
  M(kYaw, kYaw) -= a(5) * l5;
}

}  // namespace ftsim
