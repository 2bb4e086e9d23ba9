#include "ftsim/model/tabular_rudder.hpp"

#include <algorithm>
#include <cmath>

#include "ftsim/core/units.hpp"

namespace ftsim {

void TabularRudder::bind(const ShipModel& m) {
  spec_ = m.rudders.at(static_cast<std::size_t>(index));
  name_ = "rudder" + std::to_string(spec_.id);
  lpp_ = m.particulars.lpp;
  draft_ = m.particulars.draft;
  diameter_ = propeller >= 0 ? m.propellers.at(static_cast<std::size_t>(propeller)).diameter : 0.0;
  // Locate alpha and T/h once for the tables on the same axes (at(bracket) is exact).
  const math::Table2D& n = c_n.table();
  const bool one_arg = !n.empty() && c_n.second().empty();
  cd_shares_ = one_arg && !c_d.empty() && c_d.second().empty() &&
               math::same_axis(c_d.table().x_axis(), n.x_axis()) &&
               math::same_axis(c_d.table().y_axis(), n.y_axis());
  ah_shares_th_ = one_arg && !a_h.empty() && math::same_axis(a_h.axis(), n.y_axis());
  xh_shares_th_ = one_arg && !x_h.empty() && math::same_axis(x_h.axis(), n.y_axis());
  cn_one_arg_ = one_arg;
  alpha_axis_ = th_axis_ = {};
  if (one_arg) {
    alpha_axis_ = m.axis_ref(n.x_axis(), n.x_index());
    th_axis_ = m.axis_ref(n.y_axis(), n.y_index());
  }
}

double TabularRudder::max_t_over_h() const {
  return std::min(c_n.max_t_over_h(), c_d.max_t_over_h());
}

Vec6 TabularRudder::forces(const ForceInput& in, ForceScratch& scratch) const {
  const auto& env = *in.env;
  const double th = std::isfinite(env.depth) && env.depth > 0 ? draft_ / env.depth : 0.0;
  const double u = in.nu_r[kSurge], v = in.nu_r[kSway], r = in.nu_r[kYaw];
  const double delta = in.act->rudder[static_cast<std::size_t>(index)];
  const double rho = env.rho;
  // Axial inflow: hull wake and propeller slipstream.
  double u_r = 0.0;
  if (propeller >= 0) {
    const std::size_t k = static_cast<std::size_t>(propeller);
    const double u_p = scratch.inflow_speed[k];
    const double T = scratch.thrust[k];
    const double eta = std::min(1.0, diameter_ / spec_.span);
    const double a_disc = 0.25 * units::pi * diameter_ * diameter_;
    // Slipstream only where the propeller accelerates the flow aft-wards (u_P >= 0, T > 0).
    const double ui2 = u_p * u_p + 2.0 * std::max(T, 0.0) / (rho * a_disc);
    const double u_inf = u_p >= 0 ? std::sqrt(ui2) : u_p;
    const double u_mix = u_p + kappa * (u_inf - u_p);
    const double s = eta * u_mix * u_mix + (1.0 - eta) * u_p * u_p;
    u_r = eps_r * std::copysign(std::sqrt(s), u_mix);
  } else {
    u_r = eps_r * (u - spec_.y * r);
  }
  const double v_raw = v + l_r * lpp_ * r;
  // beta_R > 0 <=> v + l_R r < 0
  const double v_r = -(v_raw < 0 ? gamma_plus : gamma_minus) * v_raw;
  const double alpha = delta - std::atan2(v_r, std::abs(u_r));
  const double ur2 = u_r * u_r + v_r * v_r;
  const double q = 0.5 * rho * spec_.area * ur2;
  math::Bracket b_alpha, b_th;
  double cn = 0.0;
  if (cn_one_arg_) {
    b_alpha = scratch.locate(alpha_axis_, alpha);
    b_th = scratch.locate(th_axis_, th);
    cn = c_n.table().at(b_alpha, b_th);
  } else {
    cn = c_n(alpha, th);
  }
  const double fn = q * cn;
  const double ah = a_h.empty() ? 0.0 : ah_shares_th_ ? a_h.at(b_th) : a_h(th);
  const double xh = (x_h.empty() ? 0.0 : xh_shares_th_ ? x_h.at(b_th) : x_h(th)) * lpp_;
  // The rudder's own force (F_X, F_Y) on the hull, thesis (3.77)-(3.82).
  auto on_hull = [&](double fx, double fy) {
    Vec6 f = Vec6::Zero();
    f[kSurge] = fx;                                     // (3.77)
    f[kSway] = (1.0 + ah) * fy;                         // (3.78)
    f[kRoll] = -(spec_.z + ah * z_h) * fy;              // (3.80)
    f[kPitch] = z_hx * fx;                              // (3.81)
    f[kYaw] = (spec_.x + ah * xh) * fy - spec_.y * fx;  // (3.82) and the off-centre F_X
    return f;
  };
  // Normal force: F_X = -F_N sin(delta) (times 1 - t_R only where the ship file gives t_R, the
  // MMG form), F_Y = -F_N cos(delta).
  const Vec6 lift = on_hull(-(1.0 - t_r) * fn * std::sin(delta), -fn * std::cos(delta));
  Vec6 f = lift;
  if (!c_d.empty()) {
    // Drag along the inflow: the rudder moves through the water at (u_R, v_R).
    const double ur = std::sqrt(ur2);
    const double d = q * (cd_shares_ ? c_d.table().at(b_alpha, b_th) : c_d(alpha, th));
    const Vec6 drag = ur > 0 ? on_hull(-d * u_r / ur, -d * v_r / ur) : Vec6::Zero();
    f += drag;
    if (scratch.terms) {
      scratch.terms[0] = lift;
      scratch.terms[1] = drag;
    }
  }
  return f;
}

}  // namespace ftsim
