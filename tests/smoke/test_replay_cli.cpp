// `ftsim replay` and `ftsim regression --records` on the built binary: the Esso Osaka records
// (../shared/data/esso_osaka, FRT-DS-ESSO: Wakita et al. 2022, Miyauchi et al. 2022, CC BY-NC-SA
// 4.0; never the zigzag tests) and the LNG summary cases run as a CI regression; bad mappings
// exit 2.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../support/cli_runner.hpp"

namespace fs = std::filesystem;

namespace {
using Result = ftsim::test::CliResult;
using ftsim::test::slurp_file;

using ftsim::test::run_ftsim;
std::string slurp(const fs::path& p) { return slurp_file(p); }

fs::path tmp(const std::string& name) {
  return fs::temp_directory_path() / ("ftsim_replaycli_" + std::to_string(getpid()) + "_" + name);
}

const std::string kRecord = "../shared/data/esso_osaka/berthing/berthing_12-Nov-2020_11_07_23.csv";
const std::string kShip = "config/ships/esso_osaka_model";
const std::string kMapping = "config/records/esso_osaka/replay_mapping.txt";

/// The Esso options as the issue writes them (no mapping file).
std::string esso_options() {
  return "--time 't [s]' --x 'x_position_mid [m]' --y 'y_position_mid [m]' --heading 'psi_hat "
         "[rad]:rad' --u 'u_velo [m/s]' --v 'vm_velo [m/s]:m/s' --r 'r_angvelo [rad/s]:rad/s' "
         "--rudder 'delta_rudder [rad]:rad' --rps 'n_prop [rps]'";
}

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + what.size())) ++n;
  return n;
}

}  // namespace

TEST(ReplayCli, EssoRecordWritesComparisonSummaryAndPlot) {
  const fs::path out = tmp("out");
  const Result r =
      run_ftsim("replay --ship " + kShip + " --record " + kRecord + " " + esso_options() +
                " --wind-speed 'wind_velo_true [m/s]' --wind-from 'wind_dir_true [rad]:rad'"
                " --from 20 --to 120 --out " +
                out.string() + " --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("samples").get<int>(), 1911);
  EXPECT_EQ(j.at("window").at("samples").get<int>(), 1001);
  for (const char* k : {"rmse_u_m_s", "rmse_v_m_s", "rmse_r_deg_s", "rmse_heading_deg",
                        "max_position_error_m", "end_position_error_m"}) {
    EXPECT_TRUE(j.at(k).is_number()) << k;
    EXPECT_TRUE(j.at("window").at(k).is_number()) << k;
  }
  // The same numbers through the mapping file (it maps the same wind columns: the model's wind
  // component feels them).
  const Result m = run_ftsim("replay --ship " + kShip + " --record " + kRecord + " --mapping " +
                             kMapping + " --out " + (out.string() + "m") + " --json --no-plot");
  ASSERT_EQ(m.rc, 0) << m.err;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(m.out).at("rmse_r_deg_s").get<double>(),
                   j.at("rmse_r_deg_s").get<double>());
  EXPECT_TRUE(fs::exists(out / "trajectory.csv"));
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_GT(fs::file_size(out / "plot.png"), 10000u);
  EXPECT_FALSE(fs::exists(fs::path(out.string() + "m") / "plot.png"));
  // The first simulated row is the measured initial state.
  std::ifstream csv(out / "trajectory.csv");
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  EXPECT_NE(header.find("x_measured [m]"), std::string::npos) << header;
  std::stringstream ss(row);
  std::vector<double> v;
  for (std::string c; std::getline(ss, c, ',');) v.push_back(std::stod(c));
  ASSERT_GE(v.size(), 5u);
  EXPECT_DOUBLE_EQ(v[1], v[3]);  // x measured = x simulated at t0
  EXPECT_DOUBLE_EQ(v[2], v[4]);
  fs::remove_all(out);
  fs::remove_all(out.string() + "m");
}

TEST(ReplayCli, BadMappingsExit2) {
  const fs::path out = tmp("bad");
  const std::string base = "replay --ship " + kShip + " --record " + kRecord + " --out " +
                           out.string() + " --mapping " + kMapping;
  Result r = run_ftsim(base + " --heading 'psi_hat [rad]:degg'");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("did you mean 'deg'"), std::string::npos) << r.err;
  r = run_ftsim(base + " --rps 'n_propp [rps]'");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("did you mean 'n_prop [rps]'"), std::string::npos) << r.err;
  r = run_ftsim(base + " --from 500 --to 900");
  EXPECT_EQ(r.rc, 2);
  r = run_ftsim("replay --ship " + kShip + " --record " + kRecord + " --out " + out.string() +
                " --time 't [s]'");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("--x"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // --environment: the file is read strictly (a misspelt field is an input error).
  const fs::path env = tmp("env.xml");
  std::ofstream(env)
      << "<environment><coeff name=\"depht\" unit=\"m\" value=\"0.4\"/></environment>\n";
  r = run_ftsim(base + " --environment " + env.string());
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("did you mean 'depth'"), std::string::npos) << r.err;
  std::ofstream(env)
      << "<environment><coeff name=\"depth\" unit=\"m\" value=\"0.4\"/></environment>\n";
  r = run_ftsim(base + " --environment " + env.string() + " --no-plot");
  EXPECT_EQ(r.rc, 0) << r.err;
  fs::remove(env);
  fs::remove_all(out);
}

/// One Esso group as a CI regression: every record x 6 quantities, all within the guards.
void esso_group(const std::string& group, int records) {
  const fs::path junit = tmp(group + ".xml");
  const Result r = run_ftsim("regression --records config/records/esso_osaka/" + group +
                             " --ship " + kShip + " --junit " + junit.string() + " --json");
  ASSERT_EQ(r.rc, 0) << r.err << r.out.substr(0, 2000);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("cases").size(), static_cast<std::size_t>(6 * records));
  EXPECT_EQ(j.at("failed").get<int>(), 0);
  const std::string x = slurp(junit);
  EXPECT_EQ(count(x, "<testcase "), 6 * records);
  EXPECT_EQ(count(x, "<testsuite "), records);
  EXPECT_EQ(count(x, "<failure"), 0);
  fs::remove(junit);
}

TEST(ReplayCli, EssoTurningRegression) { esso_group("turning", 15); }
TEST(ReplayCli, EssoRandomRegression) { esso_group("random", 9); }
TEST(ReplayCli, EssoBerthingRegression) { esso_group("berthing", 8); }

TEST(ReplayCli, LngSummaryCasesRunAsRegression) {
  // The Q-Flex LNG summary targets (config/calibration: spec + recorded CSVs) through the same
  // command: one testcase per case; the known misses (tests/regression/test_qflex_recorded.cpp)
  // fail, so the exit code is 4 and the JUnit failures are exactly the JSON's.
  const fs::path junit = tmp("lng.xml");
  const Result r = run_ftsim(
      "regression --records config/calibration --ship config/ships/qflex_lng "
      "--junit " +
      junit.string() + " --json");
  EXPECT_EQ(r.rc, 4) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const int failed = j.at("failed").get<int>();
  EXPECT_GT(failed, 0);
  EXPECT_LT(failed, static_cast<int>(j.at("cases").size()) / 4);
  const std::string x = slurp(junit);
  EXPECT_EQ(count(x, "<testcase "), static_cast<int>(j.at("cases").size()));
  EXPECT_EQ(count(x, "<failure "), failed);
  fs::remove(junit);
}
