// Turning-circle KPIs (IMO MSC.137(76), ITTC 7.5-04-02-01): advance and transfer at 90 deg
// heading change, tactical diameter = transfer at 180 deg, measured at midship (the trajectory's
// x, y are the origin amidships) from the position and heading at the rudder order.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "ftsim/core/units.hpp"
#include "ftsim/manoeuvres/kpi.hpp"

namespace ftsim::manoeuvres {

std::optional<Circle> fit_circle(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  if (n < 3 || y.size() != n) return std::nullopt;
  // Kasa: x^2 + y^2 + D x + E y + F = 0 in the least-squares sense (centred for conditioning).
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i)
    mx += x[i] / static_cast<double>(n), my += y[i] / static_cast<double>(n);
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd rhs(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double u = x[i] - mx, v = y[i] - my;
    A(static_cast<Eigen::Index>(i), 0) = u;
    A(static_cast<Eigen::Index>(i), 1) = v;
    A(static_cast<Eigen::Index>(i), 2) = 1.0;
    rhs(static_cast<Eigen::Index>(i)) = -(u * u + v * v);
  }
  const Eigen::Vector3d p = A.colPivHouseholderQr().solve(rhs);
  const double cx = -0.5 * p[0], cy = -0.5 * p[1];
  const double r2 = cx * cx + cy * cy - p[2];
  if (!(r2 > 0) || !std::isfinite(r2)) return std::nullopt;
  return Circle{cx + mx, cy + my, std::sqrt(r2)};
}

TurningKpis turning_kpis(const std::vector<double>& t, const std::vector<double>& x,
                         const std::vector<double>& y, const std::vector<double>& psi_in,
                         const std::vector<double>& speed, const std::vector<double>& drift,
                         int side, double t_order) {
  TurningKpis k;
  const std::size_t n = t.size();
  if (n < 3 || x.size() != n || y.size() != n || psi_in.size() != n) return k;
  const std::vector<double> psi = unwrap_angle(psi_in);
  const double psi0 = interpolate(t, psi, t_order);
  const double x0 = interpolate(t, x, t_order), y0 = interpolate(t, y, t_order);
  const double ca = std::cos(psi0), sa = std::sin(psi0);
  std::vector<double> change(n), along(n), across(n);
  for (std::size_t i = 0; i < n; ++i) {
    change[i] = side * (psi[i] - psi0);
    along[i] = (x[i] - x0) * ca + (y[i] - y0) * sa;
    across[i] = side * (-(x[i] - x0) * sa + (y[i] - y0) * ca);  // + towards the turn
  }
  if (auto t90 = first_crossing(t, change, units::deg(90.0), +1, t_order)) {
    k.time_to_90 = *t90 - t_order;
    k.advance = interpolate(t, along, *t90);
    k.transfer = interpolate(t, across, *t90);
  }
  if (auto t180 = first_crossing(t, change, units::deg(180.0), +1, t_order)) {
    k.time_to_180 = *t180 - t_order;
    k.tactical_diameter = interpolate(t, across, *t180);
    k.advance_180 = interpolate(t, along, *t180);
  }
  double ma = -1e300, mt = -1e300;
  for (std::size_t i = 0; i < n; ++i)
    if (t[i] >= t_order) ma = std::max(ma, along[i]), mt = std::max(mt, across[i]);
  if (ma > -1e300) k.max_advance = ma, k.max_transfer = mt;

  // Steady turn over the last full circle, if the run turned far enough for the window to start
  // after 180 deg of heading change.
  const double c_end = change.back();
  if (c_end >= units::deg(540.0) - 1e-9) {
    const double ts =
        first_crossing(t, change, c_end - 2 * units::pi, +1, t_order).value_or(t.back());
    std::vector<double> cx, cy;
    double s_sum = 0, d_sum = 0;
    int cnt = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (t[i] >= ts) {
        cx.push_back(x[i]);
        cy.push_back(y[i]);
        if (speed.size() == n) s_sum += speed[i];
        if (drift.size() == n) d_sum += drift[i];
        ++cnt;
      }
    if (auto c = fit_circle(cx, cy)) k.steady_diameter = 2 * c->r;
    if (cnt > 0 && speed.size() == n) k.steady_speed = s_sum / cnt;
    if (cnt > 0 && drift.size() == n) k.steady_drift = d_sum / cnt;
    if (t.back() > ts) k.steady_yaw_rate = (c_end - interpolate(t, change, ts)) / (t.back() - ts);
  }
  return k;
}

}  // namespace ftsim::manoeuvres

namespace ftsim::manoeuvres {

TurningKpiStream::TurningKpiStream(int side, double t_order, bool has_speed, bool has_drift)
    : side_(side), t_order_(t_order), has_speed_(has_speed), has_drift_(has_drift) {}

void TurningKpiStream::push(double t, double x, double y, double psi_in, double speed,
                            double drift) {
  // unwrap_angle, one sample at a time
  const double psi = n_ == 0 ? psi_in : psi_prev_ + units::wrap_pi(psi_in - raw_prev_);
  raw_prev_ = psi_in;
  psi_prev_ = psi;
  const Row r{t, x, y, psi, speed, drift};
  ++n_;
  if (ref_) {
    process(r);
    return;
  }
  // The reference is interpolate(t, ., t_order): the first row if t_order <= t.front(), else
  // between the first row after t_order and the one before it.
  if (pending_.empty() && t_order_ <= t) {
    set_reference(r.psi, r.x, r.y);
  } else if (!pending_.empty() && t > t_order_) {
    const Row& a = pending_.back();
    const double s = (t_order_ - a.t) / (t - a.t);
    set_reference(a.psi + s * (r.psi - a.psi), a.x + s * (r.x - a.x), a.y + s * (r.y - a.y));
  }
  pending_.push_back(r);
  if (ref_) {
    for (const Row& p : pending_) process(p);
    pending_.clear();
    pending_.shrink_to_fit();
  }
}

void TurningKpiStream::set_reference(double psi0, double x0, double y0) {
  ref_ = true;
  psi0_ = psi0;
  x0_ = x0;
  y0_ = y0;
  ca_ = std::cos(psi0);
  sa_ = std::sin(psi0);
}

void TurningKpiStream::process(Row r) {
  r.change = side_ * (r.psi - psi0_);
  r.along = (r.x - x0_) * ca_ + (r.y - y0_) * sa_;
  r.across = side_ * (-(r.x - x0_) * sa_ + (r.y - y0_) * ca_);
  max_change_ = std::max(max_change_, r.change);
  r.max_change = max_change_;
  if (have_prev_ && r.t > t_order_) {  // first_crossing(t, change, level, +1, t_order)
    auto cross = [&](double level, std::optional<double>& tc, Row& a, Row& b) {
      const double da = prev_.change - level, db = r.change - level;
      if (tc || !(da < 0 && db >= 0)) return;
      const double s = da / (da - db);
      tc = std::max(t_order_, prev_.t + s * (r.t - prev_.t));
      a = prev_;
      b = r;
    };
    cross(units::deg(90.0), t90_, r90a_, r90b_);
    cross(units::deg(180.0), t180_, r180a_, r180b_);
  }
  if (r.t >= t_order_) {
    max_along_ = std::max(max_along_, r.along);
    max_across_ = std::max(max_across_, r.across);
  }
  // Steady window: a row may go once the row after it never reached (change now - 2 circles):
  // the last circle's start lies after it unless the change falls back by a circle (checked).
  window_.push_back(r);
  while (window_start_ + 1 < window_.size() &&
         window_[window_start_ + 1].max_change < r.change - 4.0 * units::pi) {
    ++window_start_;
    dropped_ = true;
  }
  if (window_start_ > 4096 && window_start_ > window_.size() / 2) {
    window_.erase(window_.begin(), window_.begin() + static_cast<std::ptrdiff_t>(window_start_));
    window_start_ = 0;
  }
  prev_ = r;
  have_prev_ = true;
}

TurningKpis TurningKpiStream::finish() {
  TurningKpis k;
  if (!ref_ && !pending_.empty()) {  // t_order at or after the last row: interpolate gives y.back()
    const Row last = pending_.back();
    set_reference(last.psi, last.x, last.y);
    for (const Row& p : pending_) process(p);
    pending_.clear();
  }
  if (n_ < 3) return k;
  // interpolate(t, f, tq) for tq in [a.t, b.t] (b the first row after tq, or tq == b.t)
  auto at = [](double tq, const Row& a, const Row& b, double Row::*f) {
    if (tq >= b.t) return b.*f;
    const double s = (tq - a.t) / (b.t - a.t);
    return a.*f + s * (b.*f - a.*f);
  };
  if (t90_) {
    k.time_to_90 = *t90_ - t_order_;
    k.advance = at(*t90_, r90a_, r90b_, &Row::along);
    k.transfer = at(*t90_, r90a_, r90b_, &Row::across);
  }
  if (t180_) {
    k.time_to_180 = *t180_ - t_order_;
    k.tactical_diameter = at(*t180_, r180a_, r180b_, &Row::across);
    k.advance_180 = at(*t180_, r180a_, r180b_, &Row::along);
  }
  if (max_along_ > -1e300) k.max_advance = max_along_, k.max_transfer = max_across_;

  const Row& last = window_.back();
  const double c_end = last.change;
  if (!(c_end >= units::deg(540.0) - 1e-9)) return k;
  const double level = c_end - 2 * units::pi;
  const std::size_t w0 = window_start_, n = window_.size();
  if (dropped_ && !(window_[w0].max_change < level)) return k;  // the window was lost
  double ts = last.t;
  std::size_t ic = n;  // row index of the crossing
  for (std::size_t i = w0 + 1; i < n; ++i) {
    const Row &a = window_[i - 1], &b = window_[i];
    if (b.t <= t_order_) continue;
    const double da = a.change - level, db = b.change - level;
    if (da < 0 && db >= 0) {
      ts = std::max(t_order_, a.t + da / (da - db) * (b.t - a.t));
      ic = i;
      break;
    }
  }
  std::vector<double> cx, cy;
  double s_sum = 0, d_sum = 0;
  int cnt = 0;
  for (std::size_t i = w0; i < n; ++i)
    if (window_[i].t >= ts) {
      cx.push_back(window_[i].x);
      cy.push_back(window_[i].y);
      if (has_speed_) s_sum += window_[i].speed;
      if (has_drift_) d_sum += window_[i].drift;
      ++cnt;
    }
  if (auto c = fit_circle(cx, cy)) k.steady_diameter = 2 * c->r;
  if (cnt > 0 && has_speed_) k.steady_speed = s_sum / cnt;
  if (cnt > 0 && has_drift_) k.steady_drift = d_sum / cnt;
  if (last.t > ts) {
    const double c_ts = ic < n ? at(ts, window_[ic - 1], window_[ic], &Row::change) : last.change;
    k.steady_yaw_rate = (c_end - c_ts) / (last.t - ts);
  }
  return k;
}

}  // namespace ftsim::manoeuvres
