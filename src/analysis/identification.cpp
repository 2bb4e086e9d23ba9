#include "ftsim/analysis/identification.hpp"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>

#include "ftsim/analysis/nomoto.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/core/text.hpp"
#include "ftsim/io/csv.hpp"

namespace ftsim::analysis {

SteeringModel parse_steering_model(const std::string& s) {
  const std::string l = text::lower(s);
  if (l == "nomoto1") return SteeringModel::Nomoto1;
  if (l == "nomoto2") return SteeringModel::Nomoto2;
  if (l == "nonlinear") return SteeringModel::Nonlinear;
  std::string hint = l.find('2') != std::string::npos         ? "nomoto2"
                     : l.find('n') == 0 && l.find("non") == 0 ? "nonlinear"
                                                              : "nomoto1";
  throw InputError("--model: unknown model '" + s +
                   "' (nomoto1 | nomoto2 | nonlinear); did you mean '" + hint + "'?");
}

IdentMethod parse_ident_method(const std::string& s) {
  const std::string l = text::lower(s);
  if (l == "ls") return IdentMethod::LeastSquares;
  if (l == "nls") return IdentMethod::NonlinearLeastSquares;
  if (l == "nlssvm-bas" || l == "nlssvm_bas") return IdentMethod::NlssvmBas;
  const std::string hint =
      l.find("svm") != std::string::npos ? "nlssvm-bas" : (l.find('n') == 0 ? "nls" : "ls");
  throw InputError("--method: unknown method '" + s + "' (ls | nls | nlssvm-bas); did you mean '" +
                   hint + "'?");
}

std::string to_string(SteeringModel m) {
  switch (m) {
    case SteeringModel::Nomoto1:
      return "nomoto1";
    case SteeringModel::Nomoto2:
      return "nomoto2";
    case SteeringModel::Nonlinear:
      return "nonlinear";
  }
  return "?";
}
std::string to_string(IdentMethod m) {
  switch (m) {
    case IdentMethod::LeastSquares:
      return "ls";
    case IdentMethod::NonlinearLeastSquares:
      return "nls";
    case IdentMethod::NlssvmBas:
      return "nlssvm-bas";
  }
  return "?";
}

SteeringRecord read_steering_record(const std::string& csv, const RecordColumns& c) {
  const Trajectory tr = io::read_trajectory_csv(csv);
  auto find = [&](const std::string& want, const char* option) -> std::size_t {
    const std::string w = text::lower(want);
    for (std::size_t i = 0; i < tr.columns.size(); ++i) {
      const auto& col = tr.columns[i];
      const std::string full = col.unit.empty() ? col.name : col.name + " [" + col.unit + "]";
      if (text::lower(col.name) == w || text::lower(full) == w) return i;
    }
    std::string have;
    for (const auto& col : tr.columns) have += (have.empty() ? "" : ", ") + col.name;
    throw InputError({csv, 1, option}, "no column '" + want + "' (the file has: " + have + ")");
  };
  auto factor = [&](std::size_t i, const char* option, const std::string& deg_unit,
                    const std::string& rad_unit, const std::string& deflt) {
    std::string u = text::lower(tr.columns[i].unit);
    if (u.empty() || u == "-") u = deflt;
    if (u == deg_unit) return M_PI / 180.0;
    if (u == rad_unit || u == "s") return 1.0;
    throw InputError({csv, 1, option}, "column '" + tr.columns[i].name + "' has unit [" +
                                           tr.columns[i].unit + "], expected [" + deg_unit +
                                           "] or [" + rad_unit + "]");
  };
  const std::size_t it = find(c.time, "--time"), ir = find(c.yaw_rate, "--yaw-rate"),
                    id = find(c.rudder, "--rudder");
  const std::string tu = text::lower(tr.columns[it].unit);
  if (!tu.empty() && tu != "s" && tu != "-")
    throw InputError({csv, 1, "--time"},
                     "time column unit [" + tr.columns[it].unit + "], expected [s]");
  const double fr = factor(ir, "--yaw-rate", "deg/s", "rad/s", "deg/s");
  const double fd = factor(id, "--rudder", "deg", "rad", "deg") * (c.rudder_positive_port ? -1 : 1);
  SteeringRecord rec;
  for (const auto& row : tr.rows) {
    const double t = row[it];
    if (!(t >= c.from && t <= c.to)) continue;
    rec.t.push_back(t);
    rec.r.push_back(row[ir] * fr);
    rec.delta.push_back(row[id] * fd);
  }
  return rec;
}

// ---------------------------------------------------------------------------------------------
// Simulation of the models (delta linear between samples).

namespace {

/// Classical RK4 substeps over one sample interval for x' = f(x, delta(s)), delta linear in s.
template <class State, class Rhs>
State rk4_interval(State x, double h, double d0, double d1, double tmin, const Rhs& f) {
  const int steps = std::clamp(static_cast<int>(std::ceil(h / (0.05 * tmin))), 1, 200);
  const double k = h / steps;
  for (int i = 0; i < steps; ++i) {
    const double s0 = i * k / h, sm = (i + 0.5) * k / h, s1 = (i + 1) * k / h;
    const double da = d0 + (d1 - d0) * s0, dm = d0 + (d1 - d0) * sm, db = d0 + (d1 - d0) * s1;
    const State a = f(x, da);
    const State b = f(x + 0.5 * k * a, dm);
    const State c = f(x + 0.5 * k * b, dm);
    const State d = f(x + k * c, db);
    x = x + (k / 6.0) * (a + 2.0 * b + 2.0 * c + d);
  }
  return x;
}

}  // namespace

std::vector<double> simulate_steering(SteeringModel m, const SteeringParams& p,
                                      const std::vector<double>& t,
                                      const std::vector<double>& delta, double r0) {
  if (m == SteeringModel::Nomoto1) return simulate_nomoto(t, delta, p.K, p.T, p.delta0, r0);
  std::vector<double> r(t.size());
  if (t.empty()) return r;
  r[0] = r0;
  if (m == SteeringModel::Nonlinear) {
    // (3.125): r' = (K (delta + delta0) - r - alpha r^3) / T
    auto f = [&](double x, double d) {
      return (p.K * (d + p.delta0) - x - p.alpha * x * x * x) / p.T;
    };
    double x = r0;
    for (std::size_t i = 1; i < t.size(); ++i) {
      x = rk4_interval(x, t[i] - t[i - 1], delta[i - 1], delta[i], p.T, f);
      r[i] = x;
    }
    return r;
  }
  // nomoto2: K (1 + T3 s) / ((1 + T1 s)(1 + T2 s)) in modal form. With w_k = u / (1 + T_k s),
  // u = K (delta + delta0): z = (T1 w1 - T2 w2) / (T1 - T2), z' = (w2 - w1) / (T1 - T2), and
  // r = z + T3 z' = ((T1 - T3) w1 + (T3 - T2) w2) / (T1 - T2). Each mode is a first-order lag
  // integrated exactly (simulate_nomoto); at rest z' = 0, so w1 = w2 = r0.
  double T1 = p.T1, T2 = p.T2;
  if (std::abs(T1 - T2) < 1e-9 * std::max(T1, T2)) T2 = T1 * (1 - 1e-6);
  const auto w1 = simulate_nomoto(t, delta, p.K, T1, p.delta0, r0);
  const auto w2 = simulate_nomoto(t, delta, p.K, T2, p.delta0, r0);
  for (std::size_t i = 0; i < t.size(); ++i)
    r[i] = ((T1 - p.T3) * w1[i] + (p.T3 - T2) * w2[i]) / (T1 - T2);
  return r;
}

SteeringParams steering_to_full_scale(const SteeringParams& p, double lambda) {
  if (!(lambda > 0) || !std::isfinite(lambda)) throw InputError("--scale must be positive");
  const double s = std::sqrt(lambda);
  SteeringParams f = p;
  f.K = p.K / s;
  f.T = p.T * s;
  f.T1 = p.T1 * s;
  f.T2 = p.T2 * s;
  f.T3 = p.T3 * s;
  f.alpha = p.alpha * lambda;
  return f;
}

// ---------------------------------------------------------------------------------------------
// Least squares on the model equation, shared by ls (finite differences) and nlssvm (kernel
// derivatives). Rows: r, r', r'' at the samples, delta and delta'.

namespace {

struct Derivs {
  std::vector<double> r, r1, d;        // yaw rate, its derivative, rudder
  std::vector<double> r3;              // nonlinear: the cubic regressor (r^3 when empty)
  std::vector<double> psi, idelta, t;  // int r dt, int delta dt, t - t0 (nomoto2)
};

/// Solve the equation-error problem in the form (3.104): the highest derivative of the state is
/// regressed on the lower ones, e.g. r' = -(1/T) r - (alpha/T) r^3 + (K/T) delta + (K delta0/T).
SteeringParams equation_error(SteeringModel m, const Derivs& q) {
  const Eigen::Index n = static_cast<Eigen::Index>(q.r.size());
  SteeringParams p;
  if (m == SteeringModel::Nomoto2) {
    // Integrated once from t0, T1 T2 r'' + (T1 + T2) r' + r = K (delta + T3 delta' + delta0)
    // becomes a first-order system in the states (psi = int r, r) with the known inputs delta
    // and int delta, which needs neither r'' nor delta':
    //   r' = -(b/a) r - (1/a) psi + (K/a) int(delta) + (K T3/a) delta + (K delta0/a) t + c,
    // a = T1 T2, b = T1 + T2 (c collects the initial values).
    Eigen::MatrixXd A(n, 6);
    Eigen::VectorXd y(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      A.row(i) << q.r[k], q.psi[k], q.idelta[k], q.d[k], q.t[k], 1.0;
      y[i] = q.r1[k];
    }
    const Eigen::VectorXd c = A.colPivHouseholderQr().solve(y);
    const double a = -1.0 / c[1], b = -c[0] * a;
    p.K = c[2] * a;
    p.T3 = std::abs(p.K) > 0 ? c[3] * a / p.K : 0.0;
    p.delta0 = std::abs(p.K) > 0 ? c[4] * a / p.K : 0.0;
    const double disc = b * b - 4 * a;
    if (!(a > 0) || !(b > 0) || !(disc >= 0))
      throw SimulationError(
          "nomoto2: the least-squares fit gives no real positive T1, T2 (T1 T2 = " +
          std::to_string(a) + " s^2, T1 + T2 = " + std::to_string(b) + " s)");
    p.T1 = 0.5 * (b + std::sqrt(disc));
    p.T2 = 0.5 * (b - std::sqrt(disc));
    p.T = p.T1 + p.T2 - p.T3;
    return p;
  }
  const bool nl = m == SteeringModel::Nonlinear;
  Eigen::MatrixXd A(n, nl ? 4 : 3);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (nl)
      A.row(i) << q.r[k], q.r3.empty() ? q.r[k] * q.r[k] * q.r[k] : q.r3[k], q.d[k], 1.0;
    else
      A.row(i) << q.r[k], q.d[k], 1.0;
    y[i] = q.r1[k];
  }
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(y);
  p.T = -1.0 / c[0];
  p.alpha = nl ? -c[1] * p.T : 0.0;
  p.K = c[nl ? 2 : 1] * p.T;
  p.delta0 = std::abs(p.K) > 0 ? c[nl ? 3 : 2] * p.T / p.K : 0.0;
  if (!(p.T > 0)) throw SimulationError("least squares gives a non-positive time constant T");
  return p;
}

double rmse_of(SteeringModel m, const SteeringParams& p, const SteeringRecord& rec) {
  const auto sim = simulate_steering(m, p, rec.t, rec.delta, rec.r[0]);
  double s = 0;
  for (std::size_t i = 0; i < sim.size(); ++i) s += (sim[i] - rec.r[i]) * (sim[i] - rec.r[i]);
  return std::sqrt(s / static_cast<double>(sim.size()));
}

/// Cumulative trapezoidal integral of v over t (0 at the first sample).
std::vector<double> cumulative(const std::vector<double>& t, const std::vector<double>& v) {
  std::vector<double> c(t.size(), 0.0);
  for (std::size_t i = 1; i < t.size(); ++i)
    c[i] = c[i - 1] + 0.5 * (t[i] - t[i - 1]) * (v[i] + v[i - 1]);
  return c;
}

/// Zero-phase Gaussian smoothing, kernel exp(-(t - t_i)^2 / (2 s^2)) normalised over +-4 s. On
/// uniform samples away from the ends it is a linear shift-invariant filter, so it commutes with
/// d/dt and the integral: filtering the yaw rate and the rudder alike keeps a linear model exact
/// between the filtered signals (the state-variable filter of equation-error identification),
/// while the noise in the regressors drops with the bandwidth.
std::vector<double> gauss_smooth(const std::vector<double>& t, const std::vector<double>& v,
                                 double s) {
  const std::size_t n = t.size();
  std::vector<double> out(n);
  const double h = (t.back() - t.front()) / static_cast<double>(n - 1);
  bool uniform = true;
  for (std::size_t i = 1; i < n && uniform; ++i) uniform = std::abs(t[i] - t[i - 1] - h) < 1e-6 * h;
  std::vector<double> w;  // uniform samples: the weights by index offset
  if (uniform) {
    const auto m = static_cast<std::size_t>(std::ceil(4 * s / h));
    for (std::size_t k = 0; k <= m; ++k)
      w.push_back(std::exp(-0.5 * std::pow(static_cast<double>(k) * h / s, 2)));
  }
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (t[i] - t[lo] > 4 * s) ++lo;
    while (hi < n && t[hi] - t[i] <= 4 * s) ++hi;
    double sw = 0, sv = 0;
    for (std::size_t k = lo; k < hi; ++k) {
      const double wk = uniform ? w[std::min(w.size() - 1, k > i ? k - i : i - k)]
                                : std::exp(-0.5 * std::pow((t[k] - t[i]) / s, 2));
      sw += wk;
      sv += wk * v[k];
    }
    out[i] = sv / sw;
  }
  return out;
}

/// Equation-error least squares with r' from central differences, after the Gaussian prefilter
/// of width s (0: none) on r and delta alike. Rows within 3 s of the ends, where the filter is
/// one-sided, are left out. nonlinear: the cubic regressor is the filtered cube of the filtered
/// r, so that the filter is applied to every term of (3.125).
SteeringParams least_squares(SteeringModel m, const SteeringRecord& rec, double s) {
  Derivs q;
  const std::size_t n = rec.t.size();
  const auto r = s > 0 ? gauss_smooth(rec.t, rec.r, s) : rec.r;
  const auto d = s > 0 ? gauss_smooth(rec.t, rec.delta, s) : rec.delta;
  std::vector<double> r3(n);
  for (std::size_t i = 0; i < n; ++i) r3[i] = r[i] * r[i] * r[i];
  if (s > 0 && m == SteeringModel::Nonlinear) r3 = gauss_smooth(rec.t, r3, s);
  const auto psi = cumulative(rec.t, r), idelta = cumulative(rec.t, d);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (rec.t[i] - rec.t.front() < 3 * s || rec.t.back() - rec.t[i] < 3 * s) continue;
    q.r.push_back(r[i]);
    q.r1.push_back((r[i + 1] - r[i - 1]) / (rec.t[i + 1] - rec.t[i - 1]));
    q.r3.push_back(r3[i]);
    q.d.push_back(d[i]);
    q.psi.push_back(psi[i]);
    q.idelta.push_back(idelta[i]);
    q.t.push_back(rec.t[i] - rec.t[0]);
  }
  if (q.r.size() < 20) throw SimulationError("least squares: too few rows after the prefilter");
  return equation_error(m, q);
}

/// The prefilter width for ls: opt.ls_prefilter when given (>= 0), else the width (0, and a
/// sqrt(2) ladder from 2 sample intervals to span/40) whose fit simulates the record best.
struct LsChoice {
  SteeringParams p;
  double s = 0;
};
LsChoice least_squares_auto(SteeringModel m, const SteeringRecord& rec, double given) {
  if (given >= 0) return {least_squares(m, rec, given), given};
  const double span = rec.t.back() - rec.t.front();
  const double h = span / static_cast<double>(rec.t.size() - 1);
  std::vector<double> widths{0.0};
  for (double s = 2 * h; s <= span / 40; s *= std::sqrt(2.0)) widths.push_back(s);
  LsChoice best;
  double best_rmse = 1e300;
  std::string why;
  for (double s : widths) {
    try {
      const SteeringParams p = least_squares(m, rec, s);
      const double e = rmse_of(m, p, rec);
      if (std::isfinite(e) && e < best_rmse) {
        best_rmse = e;
        best = {p, s};
      }
    } catch (const SimulationError& e) {
      why = e.what();
    }
  }
  if (!(best_rmse < 1e300)) throw SimulationError(why);
  return best;
}

// ---- nls ----

std::vector<std::string> param_names(SteeringModel m) {
  switch (m) {
    case SteeringModel::Nomoto1:
      return {"K", "T", "delta0"};
    case SteeringModel::Nonlinear:
      return {"K", "T", "alpha", "delta0"};
    case SteeringModel::Nomoto2:
      return {"K", "T1", "T2", "T3", "delta0"};
  }
  return {};
}

// The cubic coefficient enters the solver as alpha a^2 (a = the record's yaw-rate amplitude):
// alpha itself is ~1e4 s^2/rad^2 against K ~ 1e-2 1/s, and the covariance would drop that
// direction as numerically null.
std::vector<double> pack(SteeringModel m, const SteeringParams& p, double a2) {
  switch (m) {
    case SteeringModel::Nomoto1:
      return {p.K, p.T, p.delta0};
    case SteeringModel::Nonlinear:
      return {p.K, p.T, p.alpha * a2, p.delta0};
    case SteeringModel::Nomoto2:
      return {p.K, p.T1, p.T2, p.T3, p.delta0};
  }
  return {};
}

SteeringParams unpack(SteeringModel m, const double* x, double a2) {
  SteeringParams p;
  p.K = x[0];
  if (m == SteeringModel::Nomoto2) {
    p.T1 = x[1];
    p.T2 = x[2];
    p.T3 = x[3];
    p.delta0 = x[4];
    p.T = p.T1 + p.T2 - p.T3;
  } else {
    p.T = x[1];
    if (m == SteeringModel::Nonlinear) p.alpha = x[2] / a2;
    p.delta0 = x[m == SteeringModel::Nonlinear ? 3 : 2];
  }
  return p;
}

struct OutputErrorFunctor {
  SteeringModel m;
  const SteeringRecord* rec;
  double a2;
  bool operator()(double const* const* x, double* res) const {
    const SteeringParams p = unpack(m, x[0], a2);
    if (!(p.T > 0) || (m == SteeringModel::Nomoto2 && !(p.T1 > 0 && p.T2 > 0))) return false;
    const auto sim = simulate_steering(m, p, rec->t, rec->delta, rec->r[0]);
    for (std::size_t i = 0; i < sim.size(); ++i) {
      res[i] = sim[i] - rec->r[i];
      if (!std::isfinite(res[i])) return false;
    }
    return true;
  }
};

void nonlinear_least_squares(SteeringModel m, const SteeringRecord& rec, SteeringFit& fit) {
  const double a2 = fit.amplitude * fit.amplitude;
  std::vector<double> x = pack(m, fit.p, a2);
  const int np = static_cast<int>(x.size());
  const int n = static_cast<int>(rec.t.size());
  auto* cost = new ceres::DynamicNumericDiffCostFunction<OutputErrorFunctor, ceres::CENTRAL>(
      new OutputErrorFunctor{m, &rec, a2});
  cost->AddParameterBlock(np);
  cost->SetNumResiduals(n);
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, x.data());
  // Time constants stay positive (the functor also refuses non-physical trial points).
  problem.SetParameterLowerBound(x.data(), 1, 1e-3);
  if (m == SteeringModel::Nomoto2) problem.SetParameterLowerBound(x.data(), 2, 1e-3);
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = 200;
  so.function_tolerance = 1e-12;
  so.parameter_tolerance = 1e-12;
  so.gradient_tolerance = 1e-14;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary sum;
  ceres::Solve(so, &problem, &sum);
  if (!sum.IsSolutionUsable())
    throw SimulationError("nls identification did not converge: " + sum.BriefReport());
  fit.p = unpack(m, x.data(), a2);
  if (m == SteeringModel::Nomoto2 && fit.p.T2 > fit.p.T1) std::swap(fit.p.T1, fit.p.T2);
  // Standard errors: covariance of the estimate = s^2 (J^T J)^-1, s^2 = SSR / (n - p).
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.null_space_rank = -1;
  ceres::Covariance cov(co);
  std::vector<std::pair<const double*, const double*>> blocks{{x.data(), x.data()}};
  if (cov.Compute(blocks, &problem)) {
    std::vector<double> c(static_cast<std::size_t>(np * np));
    cov.GetCovarianceBlock(x.data(), x.data(), c.data());
    const double s2 = 2.0 * sum.final_cost / std::max(1, n - np);
    const auto names = param_names(m);
    for (int k = 0; k < np; ++k)
      fit.std_error[names[static_cast<std::size_t>(k)]] =
          std::sqrt(std::max(0.0, s2 * c[static_cast<std::size_t>(k * np + k)]));
    if (m == SteeringModel::Nonlinear) fit.std_error["alpha"] /= a2;
    if (m == SteeringModel::Nomoto2 && fit.p.T1 != x[1])
      std::swap(fit.std_error["T1"], fit.std_error["T2"]);
  }
}

// ---- nlssvm ----

/// LSSVM regression of y(tau) with the RBF kernel exp(-(tau - tau_i)^2 / sigma^2) (3.91)-(3.99)
/// and its derivatives (3.100)-(3.102). tau: the time scaled to [0, 1]. One factorisation of the
/// kernel matrix serves every signal fitted on the same points with the same gamma and sigma.
class Lssvm {
 public:
  struct Fit {
    std::vector<double> alpha;
    double b = 0;
  };
  bool factor(const std::vector<double>& x, double gamma, double sig) {
    tau_ = x;
    sigma_ = sig;
    const Eigen::Index n = static_cast<Eigen::Index>(x.size());
    Eigen::MatrixXd H(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j <= i; ++j) {
        const double d = (x[static_cast<std::size_t>(i)] - x[static_cast<std::size_t>(j)]) / sig;
        H(i, j) = H(j, i) = std::exp(-d * d);
      }
    H.diagonal().array() += 1.0 / gamma;
    ldlt_.compute(H);
    if (ldlt_.info() != Eigen::Success) return false;
    eta_ = ldlt_.solve(Eigen::VectorXd::Ones(n));
    return eta_.allFinite() && std::abs(eta_.sum()) > 0;
  }
  // [0 1'; 1 H] [b; a] = [0; y]: H eta = 1, H nu = y, b = 1'nu / 1'eta, a = nu - eta b (3.95-98)
  Fit solve(const std::vector<double>& y) const {
    const Eigen::Index n = static_cast<Eigen::Index>(y.size());
    const Eigen::VectorXd nu = ldlt_.solve(Eigen::Map<const Eigen::VectorXd>(y.data(), n));
    Fit f;
    f.b = nu.sum() / eta_.sum();
    const Eigen::VectorXd a = nu - eta_ * f.b;
    f.alpha.assign(a.data(), a.data() + n);
    return f;
  }
  /// value, first derivative and (with_integral) the integral from 0 with respect to tau; the
  /// integral of the RBF is an erf.
  void eval(const Fit& f, double t, bool with_integral, double& v, double& v1, double& vi) const {
    v = f.b;
    v1 = 0;
    vi = f.b * t;
    const double s2 = sigma_ * sigma_, c = 0.5 * std::sqrt(M_PI) * sigma_;
    for (std::size_t i = 0; i < tau_.size(); ++i) {
      const double d = t - tau_[i];
      if (with_integral)
        vi += f.alpha[i] * c * (std::erf(d / sigma_) - std::erf(-tau_[i] / sigma_));
      if (std::abs(d) > 7 * sigma_) continue;
      const double k = std::exp(-d * d / s2);
      v += f.alpha[i] * k;
      v1 += f.alpha[i] * k * (-2.0 * d / s2);
    }
  }

 private:
  std::vector<double> tau_;
  double sigma_ = 0;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
  Eigen::VectorXd eta_;
};

struct SvmResult {
  SteeringParams p;
  double rmse = 1e300;
};

/// One NLSSVM identification for given gamma and sigma (tau units): the yaw rate r^ and r^' from
/// the LSSVM (3.99)-(3.102). nomoto2: the rudder and its integral are approximated by the same
/// LSSVM too ("by the same procedure", 3.3.4 step 4). The LSSVM is a linear smoother,
/// shift-invariant away from the ends, so the linear model holds between the approximations as
/// between the signals; smoothing the yaw rate alone rounds the corners of r' where the rudder
/// starts and stops moving against a sharp delta, which biased T2, T3 by 2-4 % on clean data.
/// Rows within 3 sigma of the ends (one-sided smoother) are then left out. The first-order
/// models keep the measured rudder: their time constant is long against the corners, and
/// smoothing the rudder (and r^3) alike made the noisy nonlinear fit worse (alpha 3.5 % against
/// 1.4 % at 0.172 deg/s).
SvmResult nlssvm_once(SteeringModel m, const SteeringRecord& rec, const SteeringRecord& bins,
                      double gamma, double sigma_tau) {
  SvmResult out;
  const double t0 = rec.t.front(), span = rec.t.back() - rec.t.front();
  double rs = 0, ds = 0;
  for (double v : rec.r) rs = std::max(rs, std::abs(v));
  for (double v : rec.delta) ds = std::max(ds, std::abs(v));
  std::vector<double> x, yr, yd;
  for (std::size_t i = 0; i < bins.t.size(); ++i) {
    x.push_back((bins.t[i] - t0) / span);
    yr.push_back(bins.r[i] / rs);
    yd.push_back(bins.delta[i] / ds);
  }
  Lssvm svm;
  if (!svm.factor(x, gamma, sigma_tau)) return out;
  const Lssvm::Fit fr = svm.solve(yr), fd = svm.solve(yd);
  const bool nomoto2 = m == SteeringModel::Nomoto2;
  const std::size_t n = x.size();
  std::vector<double> r(n), r1(n), psi(n), d(n), idelta(n);
  for (std::size_t k = 0; k < n; ++k) {
    double v, v1, vi;
    svm.eval(fr, x[k], nomoto2, v, v1, vi);
    r[k] = v * rs;
    r1[k] = v1 * rs / span;
    psi[k] = vi * rs * span;
    if (nomoto2) {
      svm.eval(fd, x[k], true, v, v1, vi);
      d[k] = v * ds;
      idelta[k] = vi * ds * span;
    } else {
      d[k] = bins.delta[k];
    }
  }
  Derivs q;
  for (std::size_t k = 0; k < n; ++k) {
    if (nomoto2 && (x[k] < 3 * sigma_tau || x[k] > 1 - 3 * sigma_tau)) continue;
    q.r.push_back(r[k]);
    q.r1.push_back(r1[k]);
    q.psi.push_back(psi[k]);
    q.d.push_back(d[k]);
    q.idelta.push_back(idelta[k]);
    q.t.push_back(bins.t[k] - t0);
  }
  if (q.r.size() < 20) return out;
  try {
    out.p = equation_error(m, q);
  } catch (const SimulationError&) {
    return out;
  }
  const double e = rmse_of(m, out.p, rec);
  if (std::isfinite(e)) out.rmse = e;
  return out;
}

}  // namespace

BasResult beetle_antennae_search(const std::function<double(const std::vector<double>&)>& f,
                                 std::vector<double> x, const BasOptions& o) {
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const std::size_t n = x.size();
  BasResult best{x, f(x), 1};
  double l = o.step0;
  for (int it = 0; it < o.iterations; ++it) {
    // (3.107): a random unit direction
    std::vector<double> D(n);
    double norm = 0;
    do {
      norm = 0;
      for (auto& v : D) {
        v = uni(rng);
        norm += v * v;
      }
    } while (norm < 1e-12);
    for (auto& v : D) v /= std::sqrt(norm);
    const double d = l / o.c2;  // (3.117)
    std::vector<double> xl(n), xr(n), xn(n);
    for (std::size_t k = 0; k < n; ++k) {
      xl[k] = x[k] + d * D[k];  // (3.108)
      xr[k] = x[k] - d * D[k];  // (3.109)
    }
    const double fl = f(xl), fr = f(xr);  // (3.110), (3.111)
    // (3.112)/(3.113): step towards the antenna that smells better (the lower RMSE). The
    // printed (3.114) x + l D sign(f_l - f_r) would step towards the worse antenna when
    // minimising; ftsim follows the verbal rule.
    const double dir = fl <= fr ? 1.0 : -1.0;
    for (std::size_t k = 0; k < n; ++k) xn[k] = x[k] + dir * l * D[k];
    x = xn;
    const double fx = f(x);
    best.evaluations += 3;
    if (fx <= best.f) best = {x, fx, best.evaluations};  // (3.115)
    // (3.116) prints l_t = c1 l_{t-1} + l0, which would let the step grow to l0 / (1 - c1) =
    // 20 l0; the constant is read as a small floor (Jiang & Li 2018's 0.01) so the search
    // contracts as the thesis describes.
    l = o.c1 * l + o.step_floor;
  }
  return best;
}

SteeringFit identify_steering(const SteeringRecord& rec, SteeringModel m, IdentMethod method,
                              const IdentOptions& opt) {
  const std::size_t n = rec.t.size();
  if (n < 20 || rec.r.size() != n || rec.delta.size() != n)
    throw InputError("identification needs >= 20 samples of equal length (time, yaw rate, rudder)");
  for (std::size_t i = 1; i < n; ++i)
    if (!(rec.t[i] > rec.t[i - 1]))
      throw InputError("identification: time must increase (row " + std::to_string(i + 1) + ")");
  double dmax = 0, amp = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(rec.t[i]) || !std::isfinite(rec.r[i]) || !std::isfinite(rec.delta[i]))
      throw InputError("identification: non-finite value in row " + std::to_string(i + 1));
    dmax = std::max(dmax, std::abs(rec.delta[i]));
    amp = std::max(amp, std::abs(rec.r[i]));
  }
  if (!(dmax > 1e-4) || !(amp > 0))
    throw InputError("identification: the record has no rudder action or no yaw rate");
  SteeringFit fit;
  fit.model = m;
  fit.method = method;
  fit.amplitude = amp;
  if (method == IdentMethod::NlssvmBas) {
    // LSSVM training set: means of consecutive bins of the record (at most max_svm_points), which
    // keeps the information of every sample at the cost of a small smoothing.
    SteeringRecord bins;
    const std::size_t w =
        std::max<std::size_t>(1, (n + opt.max_svm_points - 1) / opt.max_svm_points);
    for (std::size_t i = 0; i + w <= n; i += w) {
      double st = 0, sr = 0, sd = 0;
      for (std::size_t k = i; k < i + w; ++k) {
        st += rec.t[k];
        sr += rec.r[k];
        sd += rec.delta[k];
      }
      bins.t.push_back(st / static_cast<double>(w));
      bins.r.push_back(sr / static_cast<double>(w));
      bins.delta.push_back(sd / static_cast<double>(w));
    }
    const double span = rec.t.back() - rec.t.front();
    // Beetle position x = [log10 gamma, log10 sigma/span]: the search runs over decades.
    auto cost = [&](const std::vector<double>& x) {
      const double g = std::pow(10.0, std::clamp(x[0], -2.0, 10.0));
      const double s = std::pow(10.0, std::clamp(x[1], -3.5, 0.0));
      return nlssvm_once(m, rec, bins, g, s).rmse;
    };
    BasOptions bo;
    bo.iterations = opt.bas_iterations;
    bo.seed = opt.seed;
    // Start: gamma = 1e4, sigma = 3 sample spacings of the training set.
    const double dtau = (bins.t.back() - bins.t.front()) / span /
                        static_cast<double>(std::max<std::size_t>(1, bins.t.size() - 1));
    const BasResult b = beetle_antennae_search(cost, {4.0, std::log10(3.0 * dtau)}, bo);
    if (!(b.f < 1e299)) throw SimulationError("nlssvm-bas found no valid model");
    const double g = std::pow(10.0, std::clamp(b.x[0], -2.0, 10.0));
    const double s = std::pow(10.0, std::clamp(b.x[1], -3.5, 0.0));
    fit.p = nlssvm_once(m, rec, bins, g, s).p;
    fit.gamma = g;
    fit.sigma = s * span;
    fit.iterations = opt.bas_iterations;
  } else {
    if (method == IdentMethod::LeastSquares) {
      const LsChoice c = least_squares_auto(m, rec, opt.ls_prefilter);
      fit.p = c.p;
      fit.prefilter = c.s;
    } else {
      // Start the output-error fit from least squares (or a plain guess when LS is unusable).
      try {
        fit.p = least_squares_auto(m, rec, opt.ls_prefilter).p;
      } catch (const SimulationError&) {
        const NomotoFit f1 = identify_nomoto(rec.t, rec.r, rec.delta);
        fit.p.K = f1.K;
        fit.p.T = f1.T;
        fit.p.T1 = 0.9 * f1.T;
        fit.p.T2 = 0.1 * f1.T;
        fit.p.T3 = 0.05 * f1.T;
      }
      if (m == SteeringModel::Nomoto2 && !(fit.p.T2 > 1e-3)) fit.p.T2 = 0.1 * fit.p.T1;
      nonlinear_least_squares(m, rec, fit);
    }
  }
  if (m == SteeringModel::Nomoto2 && fit.p.T2 > fit.p.T1) std::swap(fit.p.T1, fit.p.T2);
  fit.rmse = rmse_of(m, fit.p, rec);
  return fit;
}

}  // namespace ftsim::analysis
