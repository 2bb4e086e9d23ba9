#include "ftsim/sim/dynamics.hpp"

#include <algorithm>
#include <cmath>

#include "ftsim/core/error.hpp"

namespace ftsim {

ShipDynamics::ShipDynamics(const ShipModel& model, const Environment& env)
    : model_(model), env_(env), m_rb_(model.rigid_body_mass()) {
  const auto& comps = model.components();
  accel_history_.resize(comps.size());
  scratch_.reserve_axes(model.axis_count());
  for (std::size_t k = 0; k < comps.size(); ++k) {
    term_count_.push_back(comps[k]->term_names().size());
    if (comps[k]->has_acceleration_forces()) accel_components_.push_back(k);
  }
}

Vec6 convolve_kernel(const math::Table1D& kernel,
                     const std::deque<std::pair<double, Vec6>>& history, double t,
                     const Vec6& now) {
  const double s_end = kernel.axis().breakpoints.back();
  Vec6 sum = Vec6::Zero();
  double s_prev = 0.0;
  Vec6 v_prev = now;
  for (auto it = history.rbegin(); it != history.rend(); ++it) {
    const double s = t - it->first;
    if (s <= s_prev) continue;  // not before t
    const Vec6& v = it->second;
    if (s >= s_end) {  // last segment, up to the end of the kernel
      const double f = (s_end - s_prev) / (s - s_prev);
      const Vec6 v_end = v_prev + f * (v - v_prev);
      sum += 0.5 * (kernel(s_prev) * v_prev + kernel(s_end) * v_end) * (s_end - s_prev);
      return sum;
    }
    sum += 0.5 * (kernel(s_prev) * v_prev + kernel(s) * v) * (s - s_prev);
    s_prev = s;
    v_prev = v;
  }
  return sum;
}

namespace {
// The extent of the extrapolated profile: dry beyond the wet part of both ends.
std::size_t wet_port(const BankSample& b1, const BankSample& b0) {
  return std::max(b1.profile_wet_port, b0.profile_wet_port);
}
std::size_t wet_starboard(const BankSample& b1, const BankSample& b0) {
  return std::max(b1.profile_wet_starboard, b0.profile_wet_starboard);
}
}  // namespace

void ShipDynamics::keep_banks(double t, const EnvironmentSample& e) const {
  const BankSample& b = e.bank;
  if (!b.present && bank_mode_ == BankSampling::extrapolate) {  // nothing to extrapolate from
    banks_kept_ = 0;
    return;
  }
  if (banks_kept_ > 0 && t < bank_t_[latest_]) return;  // out of order (a diagnosis): not kept
  if (banks_kept_ > 0 && t > bank_t_[latest_]) {
    latest_ ^= 1;
    banks_kept_ = 2;
  } else if (banks_kept_ == 0) {
    banks_kept_ = 1;
  }
  bank_hist_[latest_] = b;  // (a repeated time replaces)
  bank_t_[latest_] = t;
  depth_hist_[latest_] = {e.depth, e.depth_bow, e.depth_stern};
  inside_hist_[latest_] = !e.outside_domain;
}

const BankSample* ShipDynamics::stage_banks(double t, BankSample& out, double& s) const {
  if (banks_kept_ == 0) return nullptr;
  const BankSample& b1 = bank_hist_[latest_];
  if (bank_mode_ == BankSampling::tick) return &b1;
  // Extrapolate: only within one interval after the last kept time and with a profile at both
  // ends; otherwise sample exactly. The profile's depths are piecewise linear in the lateral
  // offset, so the line through the last two tick ends is exact while no point crosses a vertex
  // of the section (error O(dt^2) otherwise; the held value of BankSampling::tick lags dt / 2).
  const double t1 = bank_t_[latest_], t0 = bank_t_[latest_ ^ 1];
  if (banks_kept_ < 2 || !(t > t1)) return nullptr;
  const BankSample& b0 = bank_hist_[latest_ ^ 1];
  const double span = t1 - t0;
  if (!(span > 0) || t - t1 > span * (1 + 1e-9)) return nullptr;
  if (!b0.present || !b1.present || b0.profile_step != b1.profile_step ||
      b0.profile_start != b1.profile_start || !(b1.profile_step > 0) || !inside_hist_[latest_] ||
      !inside_hist_[latest_ ^ 1])
    return nullptr;
  s = (t - t1) / span;
  // Points dry at both ends stay dry (0): only up to the last one wet at either end.
  auto line = [s](const auto& v1, const auto& v0, std::size_t wet, auto& o) {
    wet = std::min(wet, v1.size());
    for (std::size_t k = 0; k < wet; ++k) o[k] = std::max(0.0, v1[k] + s * (v1[k] - v0[k]));
    std::fill(o.begin() + static_cast<std::ptrdiff_t>(wet), o.end(), 0.0);
  };
  line(b1.depth_port, b0.depth_port, wet_port(b1, b0), out.depth_port);
  line(b1.depth_starboard, b0.depth_starboard, wet_starboard(b1, b0), out.depth_starboard);
  return &out;
}

void ShipDynamics::derivative(double t, const StateVector& x, const Actuators& act,
                              StateVector& xdot, DynamicsBreakdown* bd) const {
  const Vec6 eta = x.head<6>();
  const Vec6 nu = x.tail<6>();
  const double phi = eta[kRoll], theta = eta[kPitch], psi = eta[kYaw];
  // rotation_body_to_earth and euler_rate_transform (core/types.cpp), the same expressions with
  // the sines and cosines taken once.
  const double cf = std::cos(phi), sf = std::sin(phi);
  const double ct = std::cos(theta), st = std::sin(theta), tt = std::tan(theta);
  const double cp = std::cos(psi), sp = std::sin(psi);
  Mat3 R, T;
  R << cp * ct, -sp * cf + cp * st * sf, sp * sf + cp * cf * st,  //
      sp * ct, cp * cf + sf * st * sp, -cp * sf + st * sp * cf,   //
      -st, ct * sf, ct * cf;
  T << 1, sf * tt, cf * tt,  //
      0, cf, -sf,            //
      0, sf / ct, cf / ct;

  // Kinematics over ground, thesis (3.32).
  xdot.head<3>() = R * nu.head<3>();
  xdot.segment<3>(3) = T * nu.tail<3>();

  SampleNeeds needs;
  needs.bank_lines = bd != nullptr;
  needs.bank_profile = model_.reads_bank_profile();
  EnvironmentSample& env = sample_;
  double s_ext = 0.0;  // extrapolation factor (stage_banks)
  if (!bd && bank_mode_ != BankSampling::stage) needs.held_banks = stage_banks(t, env.bank, s_ext);
  const bool extrapolated = needs.held_banks == &env.bank;
  // The bed under the stations is extrapolated with the profile (the same canal geometry).
  needs.station_depths = !extrapolated;
  env_.sample_into(t, eta, nu, model_.particulars, needs, env);
  if (extrapolated) {  // the profile is in place; the scalars of the last tick end (the lines
    static_cast<BankGeometry&>(env.bank) = bank_hist_[latest_];  // are not read by the forces)
    const BankSample &b1 = bank_hist_[latest_], &b0 = bank_hist_[latest_ ^ 1];
    env.bank.profile_wet_port = wet_port(b1, b0);
    env.bank.profile_wet_starboard = wet_starboard(b1, b0);
    const auto &d1 = depth_hist_[latest_], &d0 = depth_hist_[latest_ ^ 1];
    env.depth = d1[0] + s_ext * (d1[0] - d0[0]);
    env.depth_bow = d1[1] + s_ext * (d1[1] - d0[1]);
    env.depth_stern = d1[2] + s_ext * (d1[2] - d0[2]);
  }
  if (bd && bank_mode_ != BankSampling::stage) keep_banks(t, env);

  // Velocity relative to the water; current given in the earth frame (flowing towards).
  Vec6 nu_c = Vec6::Zero();
  nu_c.head<3>() = R.transpose() * env.current;
  Vec6 nu_c_dot = Vec6::Zero();
  // d/dt (R^T v_c) = -w x (R^T v_c) + R^T dv_c/dt (material rate along the path).
  nu_c_dot.head<3>() = -nu.tail<3>().cross(nu_c.head<3>()) + R.transpose() * env.current_rate;
  const Vec6 nu_r = nu - nu_c;

  ForceInput in;
  in.t = t;
  in.eta = eta;
  in.nu = nu;
  in.nu_r = nu_r;
  in.act = &act;
  in.env = &env;

  ForceScratch& scratch = scratch_;
  scratch.resize(model_.propellers.size());

  Mat6 m_a = Mat6::Zero();
  Vec6 tau = Vec6::Zero();
  const auto& comps = model_.components();
  if (bd) {
    bd->component_forces.clear();
    bd->term_forces.resize(comps.size());
  }
  for (std::size_t k = 0; k < comps.size(); ++k) {
    const auto& c = comps[k];
    c->add_mass(in, m_a);
    if (bd) {
      bd->term_forces[k].assign(term_count_[k], Vec6::Zero());
      scratch.terms = term_count_[k] ? bd->term_forces[k].data() : nullptr;
    }
    const Vec6 f = c->forces(in, scratch);
    scratch.terms = nullptr;
    tau += f;
    if (bd) bd->component_forces.push_back(f);
  }

  // Factorise only when the added mass changed (depth, T/h): compared element by element with
  // an early exit (the same test as m_a != m_a_last_, a NaN differs from everything).
  bool m_a_changed = false;
  for (int k = 0; k < 36 && !m_a_changed; ++k) m_a_changed = m_a.data()[k] != m_a_last_.data()[k];
  if (m_a_changed) {
    lu_.compute(m_rb_ + m_a);
    m_a_last_ = m_a;
  }
  const Vec6 rhs = tau - model_.rigid_body_coriolis(nu) + m_a * nu_c_dot;
  Vec6 nu_dot = lu_.solve(rhs);
  if (!accel_components_.empty()) {
    // Acceleration forces (retardation, thesis 3.52-3.53, nonlinear in |v_dot|): evaluated with
    // the accelerations of the first solve (relative to the water), then solved again (one
    // fixed-point step; docs/tabular_model.md).
    const Vec6 a_r = nu_dot - nu_c_dot;
    Vec6 extra = Vec6::Zero();
    for (std::size_t k : accel_components_) {
      const ForceComponent& c = *comps[k];
      const Vec6 now = c.acceleration_forces(in, a_r);
      Vec6 f = now;
      if (const math::Table1D* ker = c.acceleration_kernel()) {
        auto& h = accel_history_[k];
        if (bd) {
          // Recorded evaluations (one per tick) keep the history; a repeated time replaces.
          while (!h.empty() && h.back().first >= t) h.pop_back();
        }
        f = convolve_kernel(*ker, h, t, now);
        if (bd) {
          h.emplace_back(t, now);
          const double keep = ker->axis().breakpoints.back();
          while (h.size() > 2 && t - h[1].first > keep) h.pop_front();
        }
      }
      extra += f;
      if (bd) {
        bd->component_forces[k] += f;
        const int ti = c.acceleration_term();
        if (ti >= 0) bd->term_forces[k][static_cast<std::size_t>(ti)] = f;
      }
    }
    tau += extra;
    nu_dot = lu_.solve(rhs + extra);
  }
  xdot.tail<6>() = nu_dot;

  if (bd) {
    bd->env.assign(env);
    bd->nu_r = nu_r;
    bd->total = tau;
    bd->nu_dot = nu_dot;
    bd->added_mass = m_a;
    bd->scratch = scratch;
  }
}

}  // namespace ftsim
