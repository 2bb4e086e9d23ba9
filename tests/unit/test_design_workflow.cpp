// The design workflow's library pieces: tuning formulas checked against the equations they come
// from (not printed examples), the gain fits of Table 5.1 / 10.7, the grey relational ranking
// against a hand-computed example, the indexes against integrals of analytic signals, and the
// in-place autopilot edit.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "ftsim/analysis/autopilot_edit.hpp"
#include "ftsim/analysis/gain_schedule.hpp"
#include "ftsim/analysis/grey_relational.hpp"
#include "ftsim/autopilot/controllers/heading_controller.hpp"
#include "ftsim/autopilot/controllers/tuning.hpp"
#include "ftsim/autopilot/metrics.hpp"
#include "ftsim/core/error.hpp"

using namespace ftsim;
using namespace ftsim::analysis;
using cd = std::complex<double>;

// IMC: the PID form (5.19) with the gains (5.20)-(5.22) and gamma = beta_c / 3 (5.23) is the IMC
// controller C(s) of (5.18) = (3 bc T s^2 + (3 bc + T) s + 1) / (bc^3 K s^2 + 3 bc^2 K s), the
// feedback form (5.13) of Q (5.17) around the Nomoto plant (5.16).
TEST(DesignTuning, ImcGainsAreTheImcControllerInPidForm) {
  for (double bc : {1.5, 8.0, 12.99}) {
    const double K = 0.01, T = 33.8;
    const auto g = autopilot::imc_pid(K, T, bc);
    const double gamma = bc / 3.0;
    for (double w : {0.001, 0.03, 0.5, 4.0}) {
      const cd s(0.0, w);
      const cd G = K / (s * (1.0 + T * s));  // (5.16)
      const cd Q =
          (3.0 * bc * s + 1.0) * s * (1.0 + T * s) / (std::pow(1.0 + bc * s, 3) * K);  // (5.17)
      const cd C = Q / (1.0 - Q * G);                                                  // (5.13)
      const cd C18 = (3.0 * bc * T * s * s + (3.0 * bc + T) * s + 1.0) /
                     (bc * bc * bc * K * s * s + 3.0 * bc * bc * K * s);  // (5.18)
      const cd pid = g.kp + g.ki / s + g.kd * s / (gamma * s + 1.0);      // (5.19)
      EXPECT_LT(std::abs(C - C18) / std::abs(C18), 1e-9);
      EXPECT_LT(std::abs(pid - C18) / std::abs(C18), 1e-12) << "bc " << bc << " w " << w;
    }
  }
}

// Fossen: with u = -Kp e - Kd r on K/(s(1 + T s)) the closed loop is
// T s^2 + (1 + K Kd) s + K Kp = 0, i.e. natural frequency w_n and damping zeta (5.10, 5.12); the
// -3 dB bandwidth of w_n^2 / (s^2 + 2 zeta w_n s + w_n^2) is w_b (5.9); Ki = w_n Kp / 10 (5.11).
TEST(DesignTuning, FossenGainsPlaceTheClosedLoopPoles) {
  for (double zeta : {0.7, 1.0, 1.3}) {
    const double K = 0.0095, T = 29.9, wb = 1.0 / T;  // (5.8)
    const auto g = autopilot::fossen_pid(K, T, zeta);
    const double wn2 = K * g.kp / T, two_zw = (1 + K * g.kd) / T;
    EXPECT_NEAR(std::sqrt(wn2), g.wn, 1e-12);
    EXPECT_NEAR(two_zw / (2 * g.wn), zeta, 1e-12);
    const cd s(0.0, wb);
    const double H = std::abs(g.wn * g.wn / (s * s + 2.0 * zeta * g.wn * s + g.wn * g.wn));
    EXPECT_NEAR(H, 1.0 / std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(g.ki, g.wn * g.kp / 10.0, 1e-15);
    const auto d = autopilot::fossen_pid_wn(K, T, zeta, g.wn);
    EXPECT_DOUBLE_EQ(d.kp, g.kp);
    EXPECT_DOUBLE_EQ(d.kd, g.kd);
  }
  EXPECT_THROW(autopilot::fossen_pid_wn(0.01, 30, 1, 0), InputError);
}

// (10.3) and Table 10.4: the model-scale beta_c is Froude scaled (a time), and the adaptive
// coefficients give back the gains at the design rate through the adaptive PID (5.24)-(5.26).
TEST(DesignTuning, ScaleConversionAndAdaptiveGains) {
  const double K = 0.01, T = 33.8, bM = 1.5, lambda = 75, n = 0.92;
  const double bF = autopilot::beta_c_full_scale(bM, lambda);
  EXPECT_NEAR(bF, bM * std::sqrt(lambda), 1e-12);
  // A model-scale plant (K sqrt(lambda), T / sqrt(lambda)) tuned with bM has the same
  // dimensionless gains as the full-scale plant tuned with bF: Kp equal, Ki x sqrt(lambda),
  // Kd / sqrt(lambda).
  const auto gm = autopilot::imc_pid(K * std::sqrt(lambda), T / std::sqrt(lambda), bM);
  const auto gf = autopilot::imc_pid(K, T, bF);
  EXPECT_NEAR(gf.kp, gm.kp, 1e-9);
  EXPECT_NEAR(gf.ki, gm.ki / std::sqrt(lambda), 1e-12);
  EXPECT_NEAR(gf.kd, gm.kd * std::sqrt(lambda), 1e-9);
  const auto ad = autopilot::adaptive_coefficients(gf, n);
  EXPECT_DOUBLE_EQ(ad.kp, gf.kp);
  EXPECT_NEAR(ad.ki * n, gf.ki, 1e-15);  // (5.25)
  EXPECT_NEAR(ad.kd / n, gf.kd, 1e-12);  // (5.26)
  autopilot::AdaptivePidController c({ad.kp, ad.ki, ad.kd}, 0.6, 0.1);
  EXPECT_NEAR(c.gains(n).kp, gf.kp, 1e-12);
  EXPECT_NEAR(c.gains(n).ki, gf.ki, 1e-15);
  EXPECT_NEAR(c.gains(n).kd, gf.kd, 1e-12);
}

// Table 5.1 (100 % UKC, model scale) through the fits of Fig. 5.7: Ki = 0.0673 n (R2 0.9847),
// Kd = 122.99 / n (R2 0.9765), Kp = 0.0071 n + 6.4907 (R2 0.0067).
TEST(DesignTuning, Table51GainFitsReproduceFigure57) {
  const std::vector<double> n{3.2833, 4.9250, 6.5667, 9.0357, 10.6774, 13.1333};
  const std::vector<double> kp{6.9665, 6.3744, 6.1329, 6.5080, 6.4132, 6.8850};
  const std::vector<double> ki{0.2597, 0.3403, 0.4230, 0.6485, 0.7107, 0.8598};
  const std::vector<double> kd{36.6839, 24.4352, 18.6082, 13.9571, 12.6429, 12.2435};
  const auto f = fit_adaptive_gains(n, kp, ki, kd);
  EXPECT_NEAR(f.Kin, 0.0673, 0.0005);
  EXPECT_NEAR(f.ki_fit.r2, 0.9847, 0.002);
  EXPECT_NEAR(f.Kdn, 122.99, 0.5);
  EXPECT_NEAR(f.kd_fit.r2, 0.9765, 0.002);
  EXPECT_NEAR(f.kp_line.slope, 0.0071, 0.0005);
  EXPECT_NEAR(f.kp_line.intercept, 6.4907, 0.005);
  EXPECT_NEAR(f.kp_line.r2, 0.0067, 0.002);
}

// Table 10.7 / (10.16): u = 4.4719 n, Psnelheid = 1/alpha, Isnelheid = 1/(10 alpha) (5.59).
TEST(DesignTuning, SpeedControllerGainsFromTable107) {
  const auto g = speed_controller_gains({0.380, 0.759, 1.138, 1.517}, {1.66, 3.38, 5.09, 6.8});
  EXPECT_NEAR(g.alpha, 4.4719, 5e-4);
  EXPECT_DOUBLE_EQ(g.kpu, 1.0 / g.alpha);
  EXPECT_DOUBLE_EQ(g.kiu, 1.0 / (10.0 * g.alpha));
  EXPECT_GT(g.r2, 0.99);
  EXPECT_THROW(speed_controller_gains({1.0}, {-2.0}), InputError);
}

// Hand-computed (5.66)-(5.73), rho = 0.5:
//        mTEI  MTE  mRI  mRTV mHEI     x/x0 - 1 = Delta             xi = 0.5/(Delta+0.5)
//   PID  0.10 0.30  8.0 0.20  2.0   1    0.5  1/3  1    0      1/3 1/2 3/5  1/3 1    -> 0.553333
//   IMC  0.05 0.20 10.0 0.10  2.5   0    0    2/3  0    1/4    1   1   3/7  1   2/3  -> 0.819048
//   FUZ  0.08 0.25  6.0 0.15  3.0   0.6  1/4  0    1/2  1/2    5/11 2/3 1 1/2 1/2  -> 0.624242
TEST(DesignRanking, GreyRelationalReproducesAHandComputedExample) {
  const std::vector<Alternative> alts{{"PID", {0.10, 0.30, 8.0, 0.20, 2.0}},
                                      {"IMC", {0.05, 0.20, 10.0, 0.10, 2.5}},
                                      {"FUZ", {0.08, 0.25, 6.0, 0.15, 3.0}}};
  const auto g = grey_relational_ranking(alts);
  EXPECT_NEAR(g.degree[0], (1.0 / 3 + 0.5 + 0.6 + 1.0 / 3 + 1) / 5, 1e-12);
  EXPECT_NEAR(g.degree[1], (1 + 1 + 3.0 / 7 + 1 + 2.0 / 3) / 5, 1e-12);
  EXPECT_NEAR(g.degree[2], (5.0 / 11 + 2.0 / 3 + 1 + 0.5 + 0.5) / 5, 1e-12);
  EXPECT_EQ(g.rank, (std::vector<int>{3, 1, 2}));
  // Weights: only mRI counts. Delta = (1/3, 2/3, 0), max 2/3: xi = (1/3)/(Delta + 1/3).
  const auto w = grey_relational_ranking(alts, {0, 0, 1, 0, 0});
  EXPECT_NEAR(w.degree[0], 0.5, 1e-12);
  EXPECT_NEAR(w.degree[1], 1.0 / 3, 1e-12);
  EXPECT_NEAR(w.degree[2], 1.0, 1e-12);
  EXPECT_EQ(w.rank, (std::vector<int>{2, 3, 1}));
}

// Table 6.13 (curved path with obstacles): the text says IMC has the largest degree, followed by
// the adaptive PID and the fuzzy controller, and the PID the smallest.
TEST(DesignRanking, Table613OrderOfTheThesis) {
  const std::vector<Alternative> alts{{"PID", {0.0880, 0.2929, 8.0998, 0.1714, 2.7703}},
                                      {"IMC", {0.0536, 0.1903, 9.1391, 0.1118, 2.4666}},
                                      {"Fuzzy", {0.0693, 0.2327, 7.3523, 0.1280, 2.5352}},
                                      {"Adaptive PID", {0.0592, 0.2173, 9.0234, 0.1182, 2.5383}}};
  const auto g = grey_relational_ranking(alts);
  EXPECT_EQ(g.rank[1], 1);
  EXPECT_EQ(g.rank[0], 4);
}

TEST(DesignRanking, RejectsMixedAndZeroReferences) {
  const std::optional<double> none;
  EXPECT_THROW(grey_relational_ranking({{"a", {1.0, 2.0}}, {"b", {none, 3.0}}}), InputError);
  EXPECT_THROW(grey_relational_ranking({{"a", {0.0, 2.0}}, {"b", {1.0, 3.0}}}), InputError);
  EXPECT_THROW(grey_relational_ranking({{"a", {-1.0, 2.0}}}), InputError);
  EXPECT_THROW(grey_relational_ranking({{"a", {1.0, 2.0}}}, {1.0}), InputError);
  // Course control: no cross-track error for anyone -> left out, the rest still ranks.
  const auto g = grey_relational_ranking({{"a", {none, 1.0}}, {"b", {none, 2.0}}});
  EXPECT_FALSE(g.used[0]);
  EXPECT_EQ(g.rank, (std::vector<int>{1, 2}));
}

// (5.61)-(5.65) on analytic signals over whole periods P = 2 pi / w:
//   mean |A sin wt| = 2A/pi, max = A; |d(t) - d(t-1)| = |2B sin(w/2) cos(w(t - 1/2))| -> mean
//   (4B/pi) |sin(w/2)|.
TEST(DesignIndexes, MatchTheirIntegralsOnAnalyticSignals) {
  const double A = 12.0, B = 7.0, C = 3.0, w = 2 * M_PI / 50.0, t1 = 50.0 * 40;
  Trajectory tr;
  tr.columns = {{"time", "s"}, {"cross_track", "m"}, {"heading_error", "deg"}, {"rudder1", "deg"}};
  for (double t = 0; t <= t1 + 1e-9; t += 0.05)
    tr.rows.push_back({t, A * std::sin(w * t), C * std::cos(w * t), B * std::sin(w * t)});
  const auto m = autopilot::performance_metrics(tr);
  EXPECT_NEAR(m.mTEI_m, 2 * A / M_PI, 1e-4 * A);
  EXPECT_NEAR(m.MTE_m, A, 1e-6 * A);
  EXPECT_NEAR(m.mRI_deg, 2 * B / M_PI, 1e-4 * B);
  EXPECT_NEAR(m.mHEI_deg, 2 * C / M_PI, 1e-4 * C);
  // The first second has no delta(t - 1): it uses delta(t0) = 0, a 1 s edge effect of O(1/t1).
  EXPECT_NEAR(m.mRTV_deg, 4 * B / M_PI * std::abs(std::sin(w / 2)), 2e-3 * B);
}

TEST(DesignAutopilotEdit, ChangesOnlyTheValues) {
  const std::string xml =
      "<?xml version=\"1.0\"?>\n<!-- <coeff name=\"COURSECONTROL_P\" value=\"keep\"/> -->\n"
      "<autopilot>\n"
      "  <coeff name=\"COURSECONTROL_P\" unit=\"-\" type=\"real\" value=\"8.80\" "
      "comment=\"Kpn\"/>\n"
      "  <coeff Type='real' value='0.1235' NAME='course_control_i'/>\n"
      "  <coeff name=\"COURSECONTROL_D\"   value = \"117.4\"></coeff>\n"
      "</autopilot>\n";
  const auto out =
      set_coeff_values(xml, {{"COURSECONTROL_P", "13.5"}, {"COURSECONTROL_D", "185"}}, "x.xml");
  std::string expect = xml;
  expect.replace(expect.find("\"8.80\""), 6, "\"13.5\"");
  expect.replace(expect.find("\"117.4\""), 7, "\"185\"");
  EXPECT_EQ(out, expect);
  EXPECT_NE(out.find("value=\"keep\""), std::string::npos);  // the comment is left alone
  EXPECT_THROW(set_coeff_values(xml, {{"Psnelheid", "1"}}, "x.xml"), InputError);
  EXPECT_THROW(set_coeff_values(xml + xml.substr(xml.find("<autopilot>")),
                                {{"COURSECONTROL_P", "1"}}, "x.xml"),
               InputError);
  EXPECT_EQ(format_gain(185.52040261), "185.52");
}
