#include "ftsim/autopilot/pmtc/pmtc_predictor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ftsim/core/error.hpp"
#include "ftsim/sim/actuators.hpp"

namespace ftsim::autopilot {

namespace {

/// Piecewise-linear path of one actuator over [t0, t1]: knots (time, value).
struct Path {
  std::vector<std::pair<double, double>> knots;
  double at(double t) const {
    if (t <= knots.front().first) return knots.front().second;
    for (std::size_t k = 1; k < knots.size(); ++k)
      if (t <= knots[k].first) {
        const auto& [ta, va] = knots[k - 1];
        const auto& [tb, vb] = knots[k];
        return tb > ta ? va + (vb - va) * (t - ta) / (tb - ta) : vb;
      }
    return knots.back().second;
  }
};

/// Move from `value` at t0 towards the piecewise-constant targets (change time, target) at
/// `rate` (inf = at once, 0 = never), until t1.
Path slew_path(double t0, double t1, double value, double target0,
               const std::vector<std::pair<double, double>>& changes, double rate) {
  Path p;
  p.knots.emplace_back(t0, value);
  double t = t0, v = value, target = target0;
  std::size_t k = 0;
  while (k < changes.size() && changes[k].first <= t0) target = changes[k++].second;
  while (t < t1) {
    const double t_next = k < changes.size() ? std::min(changes[k].first, t1) : t1;
    if (rate > 0 && v != target) {
      const double t_reach = std::isinf(rate) ? t : t + std::abs(target - v) / rate;
      if (t_reach < t_next) {
        if (t_reach > t || std::isinf(rate)) p.knots.emplace_back(t_reach, target);
        v = target;
      } else {
        v += (target > v ? 1 : -1) * rate * (t_next - t);
        p.knots.emplace_back(t_next, v);
      }
    }
    t = t_next;
    if (k < changes.size() && changes[k].first <= t) {
      if (p.knots.back().first < t) p.knots.emplace_back(t, v);  // held until here
      target = changes[k++].second;
      if (rate > 0 && std::isinf(rate)) {
        v = target;
        p.knots.emplace_back(t, v);
      }
    }
  }
  p.knots.emplace_back(t1, v);
  return p;
}

/// The rudder orders the gear with dead time d executes over [t0, t1]: the order in force at
/// tau - d, from the history (orders before order_time) and then the candidate.
Path rudder_path(const PredictionStart& s, double actual, double d, double rate, double delta,
                 double t1) {
  std::vector<std::pair<double, double>> changes;
  double target0 = s.initial_rudder;
  for (const auto& [ti, o] : s.history)
    if (ti < s.order_time) changes.emplace_back(ti + d, o);
  changes.emplace_back(s.order_time + d, delta);
  // The order in force at t0: the last change at or before t0 (else the initial angle).
  return slew_path(s.t, t1, actual, target0, changes, rate);
}

/// Integration grid over [t0, t1]: the knots of the actuator paths (where their rates jump) as
/// step boundaries, each interval split into steps no longer than h.
std::vector<double> grid(double t0, double t1, double h, const std::vector<Path>& paths) {
  std::vector<double> b = {t0, t1};
  for (const auto& p : paths)
    for (const auto& [tk, v] : p.knots)
      if (tk > t0 + 1e-6 && tk < t1 - 1e-6) b.push_back(tk);
  std::sort(b.begin(), b.end());
  std::vector<double> g = {t0};
  for (std::size_t i = 1; i < b.size(); ++i) {
    const double a = g.back(), e = b[i];
    if (e - a < 1e-6) continue;
    const int n = std::max(1, static_cast<int>(std::ceil((e - a) / h - 1e-9)));
    for (int k = 1; k <= n; ++k) g.push_back(k == n ? e : a + (e - a) * k / n);
  }
  return g;
}

double gear_rate(const RudderSpec& r, int status) { return SteeringGear::rate(r, status); }

}  // namespace

PmtcPredictor::PmtcPredictor(const ShipModel& model, const Environment& env,
                             const std::vector<Waypoint>& track, PredictorSettings s)
    : model_(model),
      track_(track),
      dyn_(model, env),
      s_(std::move(s)),
      integrator_(make_integrator(s_.integrator)) {
  if (!(s_.step > 0)) throw InputError("PMTC prediction step must be > 0");
}

Prediction PmtcPredictor::evaluate(const StateVector& x, const PmtcWeights& w) const {
  Prediction p;
  const double half = 0.5 * model_.particulars.lpp;
  const double c = std::cos(x[5]), sn = std::sin(x[5]);
  p.eta_fore = distance_to_track(track_, x[0] + half * c, x[1] + half * sn);
  p.eta_mid = distance_to_track(track_, x[0], x[1]);
  p.eta_aft = distance_to_track(track_, x[0] - half * c, x[1] - half * sn);
  p.u_end = x[6];
  p.cost = w.c_fore * p.eta_fore * p.eta_fore + w.c_mid * p.eta_mid * p.eta_mid +
           w.c_aft * p.eta_aft * p.eta_aft;  // (7.1)
  if (w.speed_weight > 0) p.cost += w.speed_weight * (p.u_end - w.u_ref) * (p.u_end - w.u_ref);
  p.x_end = x;
  return p;
}

PredictionStart PmtcPredictor::advance_shared(const PredictionStart& s, double rps) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& r : model_.rudders) d = std::min(d, r.delay);
  PredictionStart out = s;
  if (!(d > 0) || model_.rudders.empty()) return out;
  const double t1 = s.order_time + d;
  if (t1 <= s.t) return out;
  // Before t1 no rudder executes the candidate: any candidate gives the same path.
  std::vector<Path> paths;
  for (std::size_t i = 0; i < model_.rudders.size(); ++i)
    paths.push_back(rudder_path(s, s.rudder[i], model_.rudders[i].delay,
                                gear_rate(model_.rudders[i], s.status[i]), 0.0, t1));
  for (std::size_t i = 0; i < model_.propellers.size(); ++i) {
    const double rate = model_.propellers[i].max_rps_rate > 0
                            ? model_.propellers[i].max_rps_rate
                            : std::numeric_limits<double>::infinity();
    paths.push_back(slew_path(s.t, t1, s.rps[i], rps, {}, rate));
  }
  // Integrate with the same grid rules as predict().
  const std::size_t nr = model_.rudders.size(), np = model_.propellers.size();
  Actuators act;
  act.rudder.resize(nr);
  act.rps.resize(np);
  const bool full = s_.full_6dof;
  const Rhs f = [&](double t, const StateVector& xs, StateVector& xd) {
    for (std::size_t i = 0; i < nr; ++i) act.rudder[i] = paths[i].at(t);
    for (std::size_t i = 0; i < np; ++i) act.rps[i] = paths[nr + i].at(t);
    dyn_.derivative(t, xs, act, xd);
    if (!full) xd[2] = xd[3] = xd[4] = xd[8] = xd[9] = xd[10] = 0;
  };
  integrator_->reset();
  const auto g = grid(s.t, t1, s_.step, paths);
  for (std::size_t k = 1; k < g.size(); ++k) integrator_->advance(f, g[k - 1], g[k], out.x);
  out.t = t1;
  for (std::size_t i = 0; i < nr; ++i) out.rudder[i] = paths[i].at(t1);
  for (std::size_t i = 0; i < np; ++i) out.rps[i] = paths[nr + i].at(t1);
  return out;
}

Prediction PmtcPredictor::predict(const PredictionStart& s0, double delta, double rps,
                                  double horizon, const PmtcWeights& w, bool integrated,
                                  double bound) {
  const std::size_t nr = model_.rudders.size(), np = model_.propellers.size();
  if (s0.rudder.size() != nr || s0.rps.size() != np || s0.status.size() != nr)
    throw SimulationError("PMTC prediction start does not match the ship's actuators");
  const double t1 = s0.order_time + horizon;
  StateVector x = s0.x;
  if (!s_.full_6dof) x[8] = x[9] = x[10] = 0;  // horizontal model: heave, roll, pitch held
  if (t1 <= s0.t) return evaluate(x, w);
  std::vector<Path> paths;
  for (std::size_t i = 0; i < nr; ++i) {
    const auto& r = model_.rudders[i];
    const double order = std::clamp(delta, -r.max_angle, r.max_angle);
    paths.push_back(rudder_path(s0, s0.rudder[i], r.delay, gear_rate(r, s0.status[i]), order, t1));
  }
  for (std::size_t i = 0; i < np; ++i) {
    const auto& p = model_.propellers[i];
    const double rate =
        p.max_rps_rate > 0 ? p.max_rps_rate : std::numeric_limits<double>::infinity();
    paths.push_back(
        slew_path(s0.t, t1, s0.rps[i], std::clamp(rps, -p.max_rps, p.max_rps), {}, rate));
  }
  Actuators act;
  act.rudder.resize(nr);
  act.rps.resize(np);
  const bool full = s_.full_6dof;
  const Rhs f = [&](double t, const StateVector& xs, StateVector& xd) {
    for (std::size_t i = 0; i < nr; ++i) act.rudder[i] = paths[i].at(t);
    for (std::size_t i = 0; i < np; ++i) act.rps[i] = paths[nr + i].at(t);
    dyn_.derivative(t, xs, act, xd);
    if (!full) xd[2] = xd[3] = xd[4] = xd[8] = xd[9] = xd[10] = 0;
  };
  integrator_->reset();
  const auto g = grid(s0.t, t1, s_.step, paths);
  double sum = 0;  // integral of (7.1) over [order_time, t1] (trapezoidal on the grid)
  double c_prev = integrated ? evaluate(x, w).cost : 0.0;
  const double t_from = s0.order_time;
  if (integrated && s0.t > t_from) sum += c_prev * (s0.t - t_from);  // shared part: held
  for (std::size_t k = 1; k < g.size(); ++k) {
    integrator_->advance(f, g[k - 1], g[k], x);
    if (integrated) {
      const double c = evaluate(x, w).cost;
      sum += 0.5 * (c_prev + c) * (g[k] - g[k - 1]);
      c_prev = c;
      if (sum / horizon > bound) {  // the mean can only grow: this candidate cannot win
        Prediction p = evaluate(x, w);
        p.cost = sum / horizon;
        p.aborted = true;
        return p;
      }
    }
  }
  Prediction p = evaluate(x, w);
  if (integrated) p.cost = sum / horizon;
  return p;
}

}  // namespace ftsim::autopilot
