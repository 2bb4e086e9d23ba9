// Bank interaction and squat against the Lataire, Vantorre & Eloot (2009) open data (model
// scale, ../shared/data/bank_open_data from the project root). Tolerances are the errors measured
// when the model was built (docs/bank_model.md) plus a small margin; they are not tuned to pass.
#include <gtest/gtest.h>

#include <filesystem>

#include "ftsim/environment/bank_open_data.hpp"

using namespace ftsim;

namespace {
// Relative to the project root (the tests' working directory). Missing data is a failure.
const char* kDir = "../shared/data/bank_open_data";
bool have_data() { return std::filesystem::exists(std::string(kDir) + "/csv/subset2_tests.csv"); }
}  // namespace

TEST(BankOpenData, ReadsTheTenTestsAndTheSevenBanks) {
  ASSERT_TRUE(have_data()) << "the open ship-bank data set is missing from " << kDir;
  const auto d = bankdata::load(kDir);
  EXPECT_EQ(d.tests.size(), 10u);
  EXPECT_EQ(d.banks.size(), 7u);
  EXPECT_EQ(d.subset1.size(), 15u);  // 16 minus the grounded run
}

TEST(BankOpenData, TankGeometryMatchesTheReadme) {
  ASSERT_TRUE(have_data()) << "the open ship-bank data set is missing from " << kDir;
  const auto d = bankdata::load(kDir);
  // Test D: "the local depth under the centreline is about 0.196 m" (bank V, 1:8, y0 = 1.34 m).
  const auto& t = d.tests[3];
  ASSERT_EQ(t.name, "D");
  const auto p = bankdata::predict(d, t, {}, {});
  EXPECT_NEAR(p.env.depth, 0.196, 0.002);
  // Test E sails at psi = 180 deg: the bank is on the ship's port side (chi < 0).
  const auto pe = bankdata::predict(d, d.tests[4], {}, {});
  EXPECT_LT(pe.bank.chi, 0.0);
}

TEST(BankOpenData, SignsOfSwayForceAndYawMomentRightInEveryTest) {
  ASSERT_TRUE(have_data()) << "the open ship-bank data set is missing from " << kDir;
  const auto d = bankdata::load(kDir);  // the check's rows point into it: keep it alive
  const auto s = bankdata::check(d);
  for (const auto& r : s.rows) {
    EXPECT_EQ(r.p.y > 0, r.t->y_meas > 0) << "Y sign, test " << r.test;
    EXPECT_EQ(r.p.n > 0, r.t->n_meas > 0) << "N sign, test " << r.test;
    EXPECT_GT(r.p.zf, 0.0) << r.test;
    EXPECT_GT(r.p.za, 0.0) << r.test;
  }
  EXPECT_EQ(s.sign_y_ok, 10);
  EXPECT_EQ(s.sign_n_ok, 10);
  // Out of sample (leave-one-out over the 8 zero-drift tests): measured 8/10 and 10/10.
  EXPECT_GE(s.sign_y_loo_ok, 8);
  EXPECT_EQ(s.sign_n_loo_ok, 10);
}

TEST(BankOpenData, ErrorsWithinTheMeasuredTolerances) {
  ASSERT_TRUE(have_data()) << "the open ship-bank data set is missing from " << kDir;
  const auto d = bankdata::load(kDir);  // the check's rows point into it: keep it alive
  const auto s = bankdata::check(d);
  // Measured: Y rms 1.89 N in sample / 3.04 N leave-one-out (rms of the measured Y 4.06 N);
  // N rms 1.87 / 3.14 N m (rms measured 8.02 N m).
  EXPECT_LT(s.rms_y, 2.0);
  EXPECT_LT(s.rms_y_loo, 3.2);
  EXPECT_LT(s.rms_n, 2.0);
  EXPECT_LT(s.rms_n_loo, 3.3);
  // The model explains most of the variance: error well below the measured magnitudes.
  EXPECT_LT(s.rms_y, 0.5 * s.rms_y_meas);
  EXPECT_LT(s.rms_n, 0.25 * s.rms_n_meas);
  // Sinkage (Tuck C_s = 1.46, Huuska K_s, no trim): measured rms 2.25 mm on the ten tests (mean
  // measured 5.93 mm) and 1.71 mm on subset 1 (mean 6.53 mm).
  EXPECT_LT(s.rms_z_tests, 2.4e-3);
  EXPECT_LT(s.rms_z_subset1, 1.8e-3);
}

TEST(BankOpenData, Subset1SinkageGrowsWithSpeedLikeTheMeasurements) {
  ASSERT_TRUE(have_data()) << "the open ship-bank data set is missing from " << kDir;
  const auto d = bankdata::load(kDir);  // the check's rows point into it: keep it alive
  const auto s = bankdata::check(d);
  for (std::size_t i = 0; i < s.subset1.size(); ++i)
    for (std::size_t j = 0; j < s.subset1.size(); ++j) {
      const auto& [a, sa] = s.subset1[i];
      const auto& [b, sb] = s.subset1[j];
      if (a.y0 == b.y0 && a.speed < b.speed) {
        EXPECT_LT(sa.sinkage, sb.sinkage);
        EXPECT_LT(a.zf + a.za, b.zf + b.za);  // and so does the measurement
      }
    }
}
