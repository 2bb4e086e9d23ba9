// The design-workflow commands on the built binary: a simulated ftsim zigzag of the Q-Flex LNG
// carrier is identified (yaw-rate RMSE < 10 % of the amplitude), tuned, written into an
// autopilot file in place, and indexes are ranked; --json prints one object and nothing else.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "../support/cli_runner.hpp"
#include "ftsim/autopilot/controllers/tuning.hpp"

using namespace ftsim::test;
namespace fs = std::filesystem;

namespace {
nlohmann::json json_of(const CliResult& r) {
  EXPECT_EQ(r.rc, 0) << r.err;
  return nlohmann::json::parse(r.out);  // the whole stdout must be ONE JSON object
}

/// One 20/20 zigzag of the calibrated LNG carrier at 8 kn, h/T = 1.2 (shared by the tests).
const fs::path& lng_zigzag() {
  static TempDir d("zigzag");
  static bool done = false;
  if (!done) {
    const auto r = run_ftsim(
        "zigzag --ship config/ships/qflex_lng --speed-kn 8 --ukc 20 "
        "--rudder 20 --heading 20 --out " +
        d.str());
    EXPECT_EQ(r.rc, 0) << r.err;
    done = true;
  }
  static const fs::path csv = d.path / "trajectory.csv";
  return csv;
}
}  // namespace

TEST(DesignCli, IdentifyASimulatedZigzagWithinTenPercentRmse) {
  for (const char* args : {"--model nomoto1 --method nls", "--model nomoto1 --method ls",
                           "--model nomoto1 --method nlssvm-bas", "--model nonlinear",
                           "--model nonlinear --method ls", "--model nomoto2"}) {
    SCOPED_TRACE(args);
    const auto j = json_of(run_ftsim("identify " + lng_zigzag().string() + " " + args + " --json"));
    EXPECT_GT(j["K_per_s"].get<double>(), 0.0);  // starboard rudder -> starboard yaw rate
    EXPECT_LT(j["rmse_deg_s"].get<double>(), 0.10 * j["amplitude_deg_s"].get<double>());
  }
  // The recalibrated ship's yaw response is close to a double pole (nls: T1 = T2 = 19.4 s): the
  // linear least-squares second-order fit lands on complex roots, which is named, not returned.
  const auto ls = run_ftsim("identify " + lng_zigzag().string() + " --model nomoto2 --method ls");
  EXPECT_NE(ls.rc, 0) << ls.err;
  EXPECT_NE(ls.err.find("no real positive T1, T2"), std::string::npos) << ls.err;
  // Thesis Table 10.6 at 8 kn (20 % UKC, full scale, the thesis's simulator): K = 0.0100 1/s,
  // T = 33.8 s. The calibrated ship follows the tank tests instead (Table 6.16, 20/5 at 8 kn:
  // K = 0.0094 1/s, T = 28.2 s full scale, T' 17 % below Table 10.6's): within 15 % and 25 %.
  const auto j = json_of(run_ftsim("identify " + lng_zigzag().string() + " --json --scale 1"));
  EXPECT_NEAR(j["K_per_s"].get<double>(), 0.0100, 0.15 * 0.0100);
  EXPECT_NEAR(j["T_s"].get<double>(), 33.8, 0.25 * 33.8);
  EXPECT_TRUE(j["std_error"].contains("K_per_s"));
  EXPECT_DOUBLE_EQ(j["scale"]["K_per_s"].get<double>(), j["K_per_s"].get<double>());
}

TEST(DesignCli, TuneImcWithScaleAndAdaptiveGains) {
  const auto j = json_of(
      run_ftsim("tune --method imc --K 0.01 --T 33.8 --beta 1.5 --scale 75 --n 0.92 --json"));
  const auto g = ftsim::autopilot::imc_pid(0.01, 33.8, 1.5 * std::sqrt(75.0));
  EXPECT_NEAR(j["Kp"].get<double>(), g.kp, 1e-12);
  EXPECT_NEAR(j["Ki"].get<double>(), g.ki, 1e-12);
  EXPECT_NEAR(j["Kd"].get<double>(), g.kd, 1e-9);
  EXPECT_NEAR(j["Kpn"].get<double>(), g.kp, 1e-12);
  EXPECT_NEAR(j["Kin"].get<double>(), g.ki / 0.92, 1e-12);
  EXPECT_NEAR(j["Kdn"].get<double>(), g.kd * 0.92, 1e-9);
  const auto f = json_of(
      run_ftsim("tune --method fossen --zigzag " + lng_zigzag().string() + " --zeta 1 --json"));
  EXPECT_GT(f["Kp"].get<double>(), 0.0);
  EXPECT_NEAR(f["omega_b_rad_s"].get<double>(), 1.0 / f["T_s"].get<double>(), 1e-12);
  EXPECT_NE(run_ftsim("tune --method imc --K 0.01 --T 33.8 --json").rc, 0);  // no --beta
}

TEST(DesignCli, WriteAutopilotKeepsEveryOtherByte) {
  TempDir d("write");
  const fs::path src = "config/autopilots/qflex_track_panama_adaptive_pid_speed.xml";
  const fs::path dst = d.path / "ap.xml";
  fs::copy_file(src, dst);
  const auto j =
      json_of(run_ftsim("tune --method imc --K 0.01 --T 33.8 --beta 1.5 --scale 75 "
                        "--n 0.92 --write-autopilot " +
                        dst.string() + " --json"));
  std::string expect = slurp_file(src);
  auto put = [&](const std::string& name, double v) {
    const auto at = expect.find("name=\"" + name + "\"");
    ASSERT_NE(at, std::string::npos);
    const auto vp = expect.find("value=\"", at) + 7;
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    expect.replace(vp, expect.find('"', vp) - vp, buf);
  };
  put("COURSECONTROL_P", j["Kpn"].get<double>());
  put("COURSECONTROL_I", j["Kin"].get<double>());
  put("COURSECONTROL_D", j["Kdn"].get<double>());
  EXPECT_EQ(slurp_file(dst), expect);
  // An adaptive-PID file without --n is refused and left untouched.
  EXPECT_NE(
      run_ftsim("tune --method imc --K 0.01 --T 33.8 --beta 2 --write-autopilot " + dst.string())
          .rc,
      0);
  EXPECT_EQ(slurp_file(dst), expect);
}

TEST(DesignCli, EvaluateRanksAMetricsFile) {
  TempDir d("evaluate");
  {
    std::ofstream f(d.path / "m.csv");
    f << "name,mTEI,MTE,mRI,mRTV,mHEI\nPID,0.10,0.30,8.0,0.20,2.0\nIMC,0.05,0.20,10.0,0.10,2.5\n"
         "FUZ,0.08,0.25,6.0,0.15,3.0\n";
  }
  const auto j =
      json_of(run_ftsim("evaluate --metrics " + (d.path / "m.csv").string() + " --json"));
  ASSERT_EQ(j["alternatives"].size(), 3u);
  EXPECT_EQ(j["alternatives"][1]["name"], "IMC");
  EXPECT_EQ(j["alternatives"][1]["rank"], 1);
  EXPECT_NEAR(j["alternatives"][1]["grey_relational_degree"].get<double>(), 0.819048, 1e-6);
  for (const char* k :
       {"name", "mTEI", "MTE", "mRI", "mRTV", "mHEI", "grey_relational_degree", "rank"})
    EXPECT_TRUE(j["alternatives"][0].contains(k)) << k;
  {
    std::ofstream f(d.path / "bad.csv");
    f << "name,mTEI,MTE,mRI,mRTV\nPID,1,2,3,4\n";
  }
  const auto bad = run_ftsim("evaluate --metrics " + (d.path / "bad.csv").string());
  EXPECT_EQ(bad.rc, 2);
  EXPECT_NE(bad.err.find("header"), std::string::npos);
}

// Gains across speed (Table 5.1, Fig. 5.7): with the closed loop as fast relative to the ship at
// every speed (beta_c = c T), the IMC gains follow the adaptive law: Kp constant, Ki ~ n,
// Kd ~ 1/n, because K T and K / n hardly change with speed. Exactly so for a Froude-similar ship
// (the base LNG carrier, within 3 %); the calibrated one has speed effects in shallow water
// (issue 15), and its gains scatter about the law as much as the thesis's own IMC gains of
// Table 5.1 do between two speeds (Kp up to 14 %, Ki / n up to 23 %, Kd n up to 34 %).
TEST(DesignCli, TuneSweepShowsWhyTheAdaptivePidWorks) {
  TempDir d("sweep");
  {
    const auto j = json_of(run_ftsim(
        "tune --sweep --ship config/ships/qflex_lng --speeds-kn 6,8 --ukc 20 --beta-ratio 0.43 "
        "--out " +
        d.str() + " --json"));
    const auto& a = j["speeds"][0];
    const auto& b = j["speeds"][1];
    EXPECT_NEAR(b["Kp"].get<double>() / a["Kp"].get<double>(), 1.0, 0.14);
    EXPECT_NEAR(b["Ki_over_n"].get<double>() / a["Ki_over_n"].get<double>(), 1.0, 0.23);
    EXPECT_NEAR(b["Kd_times_n"].get<double>() / a["Kd_times_n"].get<double>(), 1.0, 0.34);
  }
  const auto j =
      json_of(run_ftsim("tune --sweep --ship config/ships/qflex_lng_base --speeds-kn 6,10 "
                        "--ukc 20 --beta-ratio 0.43 --out " +
                        d.str() + " --json"));
  ASSERT_EQ(j["speeds"].size(), 2u);
  const auto& a = j["speeds"][0];
  const auto& b = j["speeds"][1];
  EXPECT_GT(b["n_rps"].get<double>(), 1.5 * a["n_rps"].get<double>());
  EXPECT_NEAR(b["Kp"].get<double>() / a["Kp"].get<double>(), 1.0, 0.03);
  EXPECT_NEAR(b["Ki_over_n"].get<double>() / a["Ki_over_n"].get<double>(), 1.0, 0.03);
  EXPECT_NEAR(b["Kd_times_n"].get<double>() / a["Kd_times_n"].get<double>(), 1.0, 0.03);
  EXPECT_GT(j["fit"]["Ki_r2"].get<double>(), 0.99);
  EXPECT_TRUE(fs::exists(d.path / "sweep.json"));
}

// (5.58)-(5.59) from two ftsim accel runs: alpha = the through-origin slope of the final (n, u)
// points, Psnelheid = 1/alpha, Isnelheid = 1/(10 alpha), written into the speed fields in place.
TEST(DesignCli, TuneSpeedFromAccelerationRuns) {
  TempDir d("speed");
  for (const char* n : {"0.7", "1.2"}) {
    const auto r = run_ftsim("accel --ship config/ships/qflex_lng --speed-kn 8 --ukc 20 --rps " +
                             std::string(n) + " --out " + (d.path / n).string());
    ASSERT_EQ(r.rc, 0) << r.err;
  }
  const fs::path ap = d.path / "ap.xml";
  fs::copy_file("config/autopilots/qflex_track_panama_adaptive_pid_speed.xml", ap);
  const auto j = json_of(run_ftsim("tune --method speed --acceleration " +
                                   (d.path / "0.7" / "trajectory.csv").string() + " " +
                                   (d.path / "1.2" / "trajectory.csv").string() +
                                   " --write-autopilot " + ap.string() + " --json"));
  double snu = 0, snn = 0;
  for (const auto& p : j["points"]) {
    snu += p["n_rps"].get<double>() * p["u_m_s"].get<double>();
    snn += p["n_rps"].get<double>() * p["n_rps"].get<double>();
  }
  const double alpha = snu / snn;
  EXPECT_NEAR(j["alpha_m"].get<double>(), alpha, 1e-12);
  EXPECT_NEAR(alpha, 4.29, 0.1);  // the shipped Panama file's 4.295 m (Table 6.8)
  EXPECT_NEAR(j["Kpu"].get<double>(), 1 / alpha, 1e-12);
  EXPECT_NEAR(j["Kiu"].get<double>(), 1 / (10 * alpha), 1e-12);
  const std::string text = slurp_file(ap);
  char buf[40];
  std::snprintf(buf, sizeof buf, "value=\"%.6g\"", 1 / alpha);
  EXPECT_NE(text.find(std::string("name=\"Psnelheid\" unit=\"-\" type=\"real\" ") + buf),
            std::string::npos);
}
