// Steering-model identification (thesis 3.3, 3.4.2, 5.2.2): synthetic zigzags of known models
// are generated here with an independent fine-step integrator (0.01 s RK4, rate-limited rudder)
// and sampled every 0.1 s; every method must bring every parameter back within 1 % without
// noise, and within 3 % with the Gaussian yaw-rate noise levels of thesis Table 3.11 (0.057,
// 0.172 deg/s) where the record holds that much: the exceptions (the fast pair T2, T3 of the
// second-order model, whose Cramer-Rao bound on this record is 4-11 %; least squares on the
// nonlinear model) are asserted at what they reach, docs/design_workflow.md.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ftsim/analysis/identification.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/core/units.hpp"

using namespace ftsim::analysis;

namespace {

constexpr double kDeg = M_PI / 180.0;

struct ZigzagSpec {
  double rate_deg_s = 2.5;  // steering gear
  double duration = 900;    // s
  double sample = 0.1;      // s
  double noise_deg_s = 0;   // Gaussian yaw-rate noise (1 sigma)
  unsigned seed = 7;
};

/// 10/10, then 20/20, then 30/30 zigzags (three rudder reversals each, so that the record spans
/// several yaw-rate amplitudes and the cubic term is identifiable) of a model (SI); integrated
/// with 0.01 s RK4 and a rate-limited rudder, sampled every spec.sample.
SteeringRecord zigzag(SteeringModel m, const SteeringParams& p, const ZigzagSpec& z = {}) {
  const double h = 0.01, rate = z.rate_deg_s * kDeg;
  int reversals = 0;
  auto amp_now = [&] { return (10.0 + 10.0 * std::min(2, reversals / 3)) * kDeg; };
  double psi = 0, delta = 0, order = amp_now();
  double x0 = 0, x1 = 0;  // nomoto1/nonlinear: x0 = r; nomoto2: z, z'
  auto rhs = [&](double a, double b, double d, double& da, double& db) {
    if (m == SteeringModel::Nomoto2) {
      da = b;
      db = (p.K * d - a - (p.T1 + p.T2) * b) / (p.T1 * p.T2);
    } else {
      da = (p.K * d - a - p.alpha * a * a * a) / p.T;
      db = 0;
    }
  };
  auto yaw = [&](double a, double b) { return m == SteeringModel::Nomoto2 ? a + p.T3 * b : a; };
  SteeringRecord rec;
  std::mt19937 rng(z.seed);
  std::normal_distribution<double> noise(0.0, z.noise_deg_s * kDeg);
  const int steps = static_cast<int>(std::lround(z.duration / h));
  const int every = static_cast<int>(std::lround(z.sample / h));
  for (int i = 0; i <= steps; ++i) {
    const double t = i * h;
    if (i % every == 0) {
      rec.t.push_back(t);
      rec.r.push_back(yaw(x0, x1) + (z.noise_deg_s > 0 ? noise(rng) : 0.0));
      rec.delta.push_back(delta);
    }
    // Zigzag logic: reverse when the heading passes the amplitude in the direction of the rudder.
    if ((order > 0 && psi > amp_now()) || (order < 0 && psi < -amp_now())) {
      ++reversals;
      order = order > 0 ? -amp_now() : amp_now();
    }
    const double d0 = delta;
    delta += std::clamp(order - delta, -rate * h, rate * h);
    const double dm = 0.5 * (d0 + delta);
    double k1a, k1b, k2a, k2b, k3a, k3b, k4a, k4b;
    rhs(x0, x1, d0, k1a, k1b);
    rhs(x0 + 0.5 * h * k1a, x1 + 0.5 * h * k1b, dm, k2a, k2b);
    rhs(x0 + 0.5 * h * k2a, x1 + 0.5 * h * k2b, dm, k3a, k3b);
    rhs(x0 + h * k3a, x1 + h * k3b, delta, k4a, k4b);
    const double r_before = yaw(x0, x1);
    x0 += h / 6 * (k1a + 2 * k2a + 2 * k3a + k4a);
    x1 += h / 6 * (k1b + 2 * k2b + 2 * k3b + k4b);
    psi += 0.5 * h * (r_before + yaw(x0, x1));
  }
  return rec;
}

// Thesis 3.4.2.3.2 / Table 3.9: T = 66 s, K = 0.10 1/s, a = 1.00 s^2/deg^2.
SteeringParams thesis_nonlinear() {
  SteeringParams p;
  p.K = 0.10;
  p.T = 66.0;
  p.alpha = 1.0 / (kDeg * kDeg);  // 1 s^2/deg^2 in s^2/rad^2
  return p;
}
SteeringParams linear1() {
  SteeringParams p;
  p.K = 0.06;
  p.T = 40.0;
  return p;
}
SteeringParams linear2() {
  SteeringParams p;
  p.K = 0.06;
  p.T1 = 50.0;
  p.T2 = 5.0;
  p.T3 = 12.0;
  return p;
}

double rel(double est, double truth) { return std::abs(est - truth) / std::abs(truth); }

void expect_params(SteeringModel m, const SteeringFit& f, const SteeringParams& p, double tol) {
  EXPECT_LT(rel(f.p.K, p.K), tol) << "K " << f.p.K;
  if (m == SteeringModel::Nomoto2) {
    EXPECT_LT(rel(f.p.T1, p.T1), tol) << "T1 " << f.p.T1;
    EXPECT_LT(rel(f.p.T2, p.T2), tol) << "T2 " << f.p.T2;
    EXPECT_LT(rel(f.p.T3, p.T3), tol) << "T3 " << f.p.T3;
  } else {
    EXPECT_LT(rel(f.p.T, p.T), tol) << "T " << f.p.T;
  }
  if (m == SteeringModel::Nonlinear) {
    EXPECT_LT(rel(f.p.alpha, p.alpha), tol) << "alpha";
  }
}

struct Case {
  SteeringModel model;
  SteeringParams p;
};
std::vector<Case> cases() {
  return {{SteeringModel::Nomoto1, linear1()},
          {SteeringModel::Nonlinear, thesis_nonlinear()},
          {SteeringModel::Nomoto2, linear2()}};
}

}  // namespace

TEST(SteeringIdentificationSlow, NoiseFreeWithinOnePercent) {
  for (const auto& c : cases()) {
    const auto rec = zigzag(c.model, c.p);
    for (auto method :
         {IdentMethod::LeastSquares, IdentMethod::NonlinearLeastSquares, IdentMethod::NlssvmBas}) {
      SCOPED_TRACE(to_string(c.model) + " / " + to_string(method));
      const SteeringFit f = identify_steering(rec, c.model, method);
      expect_params(c.model, f, c.p, 0.01);
      EXPECT_LT(f.rmse, 0.01 * f.amplitude);
    }
  }
}

TEST(SteeringIdentificationSlow, WithTable311NoiseWithinThreePercent) {
  for (double noise : {0.057, 0.172}) {
    for (const auto& c : cases()) {
      ZigzagSpec z;
      z.noise_deg_s = noise;
      const auto rec = zigzag(c.model, c.p, z);
      // The output-error fit is the maximum-likelihood estimate here; its standard errors are
      // the Cramer-Rao bound of the record.
      const SteeringFit ml = identify_steering(rec, c.model, IdentMethod::NonlinearLeastSquares);
      for (auto method : {IdentMethod::LeastSquares, IdentMethod::NonlinearLeastSquares,
                          IdentMethod::NlssvmBas}) {
        SCOPED_TRACE(to_string(c.model) + " / " + to_string(method) + " noise " +
                     std::to_string(noise));
        const SteeringFit f = identify_steering(rec, c.model, method);
        if (c.model == SteeringModel::Nomoto2) {
          // T2 and T3 (a pole and a zero 7 s apart) are not in the record to 3 %: their
          // standard errors are 3.8 / 2.8 % at 0.057 deg/s and 11 / 8 % at 0.172 deg/s. K, T1
          // and the equivalent first-order T = T1 + T2 - T3 are.
          EXPECT_GT(ml.std_error.at("T2") / c.p.T2, 0.03);
          if (method == IdentMethod::LeastSquares && noise > 0.1) {
            // Least squares: the prefilter that keeps T2 leaves noise in the regressors.
            EXPECT_LT(rel(f.p.K, c.p.K), 0.03);
            EXPECT_LT(rel(f.p.T, c.p.T1 + c.p.T2 - c.p.T3), 0.05);
            continue;
          }
          EXPECT_LT(rel(f.p.K, c.p.K), 0.03);
          EXPECT_LT(rel(f.p.T1, c.p.T1), 0.03);
          EXPECT_LT(rel(f.p.T, c.p.T1 + c.p.T2 - c.p.T3), 0.03);
          EXPECT_LT(std::abs(f.p.T2 - c.p.T2), 3 * ml.std_error.at("T2"));
          EXPECT_LT(std::abs(f.p.T3 - c.p.T3), 3 * ml.std_error.at("T3"));
        } else if (c.model == SteeringModel::Nonlinear && method == IdentMethod::LeastSquares) {
          // Equation error with the cube of a noisy regressor: 1.5 / 3.3 % (alpha) at 0.057
          // deg/s, 3.8 / 7.8 % at 0.172 deg/s even after the prefilter.
          EXPECT_LT(rel(f.p.K, c.p.K), noise > 0.1 ? 0.05 : 0.03);
          EXPECT_LT(rel(f.p.T, c.p.T), noise > 0.1 ? 0.05 : 0.03);
          EXPECT_LT(rel(f.p.alpha, c.p.alpha), noise > 0.1 ? 0.10 : 0.05);
        } else {
          expect_params(c.model, f, c.p, 0.03);
        }
        // The residual is the noise itself.
        EXPECT_NEAR(f.rmse, noise * kDeg, 0.05 * noise * kDeg);
      }
    }
  }
}

TEST(SteeringIdentificationSlow, Nomoto2WithTable311NoiseWithinThreePercentOnALongEnoughRecord) {
  // The standard error shrinks as 1/sqrt(record length): at 0.057 deg/s three times the 900 s
  // record (2.0 / 1.4 % expected on T2 / T3), at 0.172 deg/s fifteen times (2.5 / 1.8 %) bring
  // the maximum-likelihood (output-error) fit within 3 % on every parameter. Least squares and
  // NLSSVM-BAS do not get there: equation error carries the noise in its regressors (a bias a
  // longer record does not remove), and the LSSVM's dense kernel limits it to short records.
  const auto c = cases()[2];
  ASSERT_EQ(c.model, SteeringModel::Nomoto2);
  for (const auto& [noise, duration] : {std::pair{0.057, 2700.0}, std::pair{0.172, 13500.0}}) {
    SCOPED_TRACE("noise " + std::to_string(noise) + " deg/s, " + std::to_string(duration) + " s");
    ZigzagSpec z;
    z.noise_deg_s = noise;
    z.duration = duration;
    const auto rec = zigzag(c.model, c.p, z);
    const SteeringFit f = identify_steering(rec, c.model, IdentMethod::NonlinearLeastSquares);
    expect_params(c.model, f, c.p, 0.03);
    EXPECT_LT(f.std_error.at("T2") / c.p.T2, 0.03);
    EXPECT_NEAR(f.rmse, noise * kDeg, 0.05 * noise * kDeg);
  }
}

TEST(SteeringIdentificationSlow, Nomoto2StandardErrorIsTheSpreadOverNoiseSeeds) {
  // The claim above that T2 is not in the record to 3 %: over 8 noise seeds at 0.172 deg/s the
  // output-error estimates of T2 scatter as their standard error says (the estimate is
  // efficient), and that scatter is several times 3 %.
  const auto p = linear2();
  std::vector<double> t2, se;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    ZigzagSpec z;
    z.noise_deg_s = 0.172;
    z.seed = seed;
    const auto f = identify_steering(zigzag(SteeringModel::Nomoto2, p, z), SteeringModel::Nomoto2,
                                     IdentMethod::NonlinearLeastSquares);
    t2.push_back(f.p.T2);
    se.push_back(f.std_error.at("T2"));
  }
  double mean = 0, var = 0, se_mean = 0;
  for (std::size_t i = 0; i < t2.size(); ++i) {
    mean += t2[i] / 8;
    se_mean += se[i] / 8;
  }
  for (double v : t2) var += (v - mean) * (v - mean) / 7;
  const double spread = std::sqrt(var);
  EXPECT_GT(spread, 0.5 * se_mean);
  EXPECT_LT(spread, 2.0 * se_mean);
  EXPECT_GT(se_mean / p.T2, 0.05);
  EXPECT_LT(std::abs(mean - p.T2), 3 * se_mean / std::sqrt(8.0));  // no bias beyond the scatter
}

TEST(SteeringIdentification, PrefilterRemovesMostOfTheLeastSquaresNoiseBias) {
  // Equation error with r' from differences of a noisy r: the regressors carry the noise, so the
  // estimate is biased (errors in variables). The Gaussian prefilter on r and delta alike keeps
  // the model equation and removes most of the noise; the output-error fit has no such bias.
  const auto p = thesis_nonlinear();
  ZigzagSpec z;
  z.noise_deg_s = 0.172;
  const auto rec = zigzag(SteeringModel::Nonlinear, p, z);
  IdentOptions raw;
  raw.ls_prefilter = 0;
  const auto ls0 = identify_steering(rec, SteeringModel::Nonlinear, IdentMethod::LeastSquares, raw);
  const auto ls = identify_steering(rec, SteeringModel::Nonlinear, IdentMethod::LeastSquares);
  const auto nls =
      identify_steering(rec, SteeringModel::Nonlinear, IdentMethod::NonlinearLeastSquares);
  EXPECT_GT(rel(ls0.p.alpha, p.alpha), 0.3);
  EXPECT_GT(ls.prefilter, 0.0);
  EXPECT_LT(rel(ls.p.alpha, p.alpha), 0.10);
  EXPECT_LT(rel(nls.p.alpha, p.alpha), 0.03);
  EXPECT_GT(ls0.rmse, ls.rmse);
  EXPECT_GE(ls.rmse, nls.rmse);
}

TEST(SteeringIdentification, NlsStandardErrorsMeasureTheNoise) {
  const auto p = linear1();
  const auto clean = identify_steering(zigzag(SteeringModel::Nomoto1, p), SteeringModel::Nomoto1,
                                       IdentMethod::NonlinearLeastSquares);
  ZigzagSpec z;
  z.noise_deg_s = 0.172;
  const auto noisy = identify_steering(zigzag(SteeringModel::Nomoto1, p, z), SteeringModel::Nomoto1,
                                       IdentMethod::NonlinearLeastSquares);
  ASSERT_TRUE(noisy.std_error.count("K") && noisy.std_error.count("T"));
  // The truth lies within 4 standard errors, and noise makes the errors much larger.
  EXPECT_LT(std::abs(noisy.p.K - p.K), 4 * noisy.std_error.at("K"));
  EXPECT_LT(std::abs(noisy.p.T - p.T), 4 * noisy.std_error.at("T"));
  EXPECT_GT(noisy.std_error.at("T"), 10 * clean.std_error.at("T"));
}

TEST(SteeringIdentification, FroudeScalingToFullScale) {
  SteeringParams m;
  m.K = 0.0813;
  m.T = 3.255;
  m.T1 = 4;
  m.T2 = 0.5;
  m.T3 = 1;
  m.alpha = 2.0;
  const auto f = steering_to_full_scale(m, 75);
  EXPECT_NEAR(f.K, 0.0813 / std::sqrt(75.0), 1e-12);
  EXPECT_NEAR(f.T, 3.255 * std::sqrt(75.0), 1e-12);
  EXPECT_NEAR(f.T2, 0.5 * std::sqrt(75.0), 1e-12);
  // alpha r^3 scales as r: alpha_F r_F^3 = alpha_M r_M^3 / sqrt(lambda), r_F = r_M / sqrt(lambda)
  const double rM = 0.05, rF = rM / std::sqrt(75.0);
  EXPECT_NEAR(f.alpha * rF * rF * rF, m.alpha * rM * rM * rM / std::sqrt(75.0), 1e-15);
  EXPECT_THROW(steering_to_full_scale(m, 0), ftsim::InputError);
}

TEST(SteeringIdentification, BeetleSearchFindsTheMinimumOfABowl) {
  auto f = [](const std::vector<double>& x) {
    return (x[0] - 1.5) * (x[0] - 1.5) + 4 * (x[1] + 0.5) * (x[1] + 0.5);
  };
  BasOptions o;
  o.iterations = 200;
  const auto r = beetle_antennae_search(f, {-2.0, 2.0}, o);
  EXPECT_NEAR(r.x[0], 1.5, 0.1);
  EXPECT_NEAR(r.x[1], -0.5, 0.1);
  EXPECT_LT(r.f, f({-2.0, 2.0}) * 1e-2);
}

TEST(SteeringIdentification, RejectsBadRecordsAndNames) {
  SteeringRecord r{{0, 1}, {0, 0}, {0, 0}};
  EXPECT_THROW(identify_steering(r, SteeringModel::Nomoto1, IdentMethod::LeastSquares),
               ftsim::InputError);
  SteeringRecord flat;
  for (int i = 0; i < 50; ++i) {
    flat.t.push_back(i);
    flat.r.push_back(0.01);
    flat.delta.push_back(0.0);
  }
  EXPECT_THROW(identify_steering(flat, SteeringModel::Nomoto1, IdentMethod::LeastSquares),
               ftsim::InputError);
  EXPECT_THROW(parse_steering_model("nomoto3"), ftsim::InputError);
  EXPECT_THROW(parse_ident_method("nlsvm"), ftsim::InputError);
  EXPECT_EQ(parse_ident_method("NLSSVM-BAS"), IdentMethod::NlssvmBas);
}
