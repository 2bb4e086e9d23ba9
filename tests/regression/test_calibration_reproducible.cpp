// Issue 15 item 4 / issue 24 item 8: the committed calibrated Q-Flex LNG carrier
// (config/ships/qflex_lng) is exactly what `ftsim calibrate config/calibration/qflex_lng.xml`
// writes. The stages are fitted independently (calibration.hpp fit_calibration), so the check is
// split into one test per stage, each rerunning that stage's whole fit in memory and comparing its
// rounded factors and evaluation count with the committed calibration_factors.csv and report, and
// one fast test that the committed ship files are the committed factors applied to the base ship,
// byte for byte. Together they cover what the full command writes except the report's prose;
// tools/check_calibration.sh reruns the command itself.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "ftsim/analysis/calibration.hpp"

namespace {

namespace fs = std::filesystem;
using namespace ftsim::analysis;

const fs::path kSrc(FTSIM_SOURCE_DIR);

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::set<std::string> names(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

CalibrationSpec spec() {
  return read_calibration_spec((kSrc / "config/calibration/qflex_lng.xml").string());
}

/// The committed factor texts (as written, 4 decimals) of a stage, in parameter order.
std::vector<std::string> committed_factors(const std::string& stage) {
  std::istringstream in(slurp(kSrc / "config/ships/qflex_lng/calibration_factors.csv"));
  std::string line;
  std::vector<std::string> out;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.rfind("\"" + stage + "\",", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(stage.size() + 3));
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    out.push_back(cells.at(6));  // ukc,parameter,file,table,columns,rows,factor,lower,upper
  }
  return out;
}

/// The evaluations column of the report's "Cost per stage" row of a stage.
std::string committed_evaluations(const std::string& stage) {
  std::istringstream in(slurp(kSrc / "config/ships/qflex_lng/calibration_report.md"));
  std::string line;
  while (std::getline(in, line) && line != "## Cost per stage") {
  }
  while (std::getline(in, line))
    if (line.rfind("| " + stage + " |", 0) == 0) {
      const auto last = line.rfind('|', line.size() - 2);
      std::string e = line.substr(last + 1, line.size() - last - 2);
      while (!e.empty() && e.front() == ' ') e.erase(0, 1);
      while (!e.empty() && e.back() == ' ') e.pop_back();
      return e;
    }
  return "";
}

void check_stage(std::size_t k) {
  CalibrationSpec s = spec();
  ASSERT_LT(k, s.stages.size());
  const std::string name = s.stages[k].name;
  s.stages = {s.stages[k]};
  CalibrateOptions o;
  o.threads = 2;  // one stage: its zigzags on 2 threads
  const CalibrationResult r = fit_calibration(s, o);
  ASSERT_EQ(r.stages.size(), 1u);
  const auto want = committed_factors(name);
  ASSERT_EQ(want.size(), r.stages[0].factors.size()) << name;
  for (std::size_t i = 0; i < want.size(); ++i) {
    char got[32];
    std::snprintf(got, sizeof got, "%.*f", kFactorDecimals, r.stages[0].factors[i]);
    EXPECT_EQ(got, want[i]) << name << ", parameter " << s.stages[0].parameters[i].name
                            << ": rerun `build/ftsim calibrate config/calibration/qflex_lng.xml` "
                               "and commit the result";
  }
  EXPECT_EQ(std::to_string(r.stages[0].evaluations), committed_evaluations(name)) << name;
}

TEST(CalibrationReproducibleSlow, Stage1FitsTheCommittedFactors) { check_stage(0); }
TEST(CalibrationReproducibleSlow, Stage2FitsTheCommittedFactors) { check_stage(1); }
TEST(CalibrationReproducibleSlow, Stage3FitsTheCommittedFactors) { check_stage(2); }
TEST(CalibrationReproducibleSlow, Stage4FitsTheCommittedFactors) { check_stage(3); }

TEST(CalibrationReproducible, CommittedShipIsTheCommittedFactorsOnTheBase) {
  const CalibrationSpec s = spec();
  CalibrationResult r;
  for (const auto& st : s.stages) {
    StageFit f;
    f.stage = st.name;
    for (const auto& t : committed_factors(st.name)) f.factors.push_back(std::stod(t));
    ASSERT_EQ(f.factors.size(), st.parameters.size()) << st.name;
    r.stages.push_back(f);
  }
  const fs::path out = fs::temp_directory_path() / "ftsim_calibrated_ship_bytes";
  fs::remove_all(out);
  write_calibrated_ship(s, r, out.string());
  const fs::path committed = kSrc / "config/ships/qflex_lng";
  for (const auto& n : names(out)) {
    EXPECT_TRUE(slurp(committed / n) == slurp(out / n))
        << n << " differs from the committed factors applied to the base ship";
  }
  // The committed folder holds exactly those files and the report (md + csv).
  std::set<std::string> expected = names(out);
  expected.insert("calibration_report.md");
  expected.insert("calibration_report.csv");
  EXPECT_EQ(names(committed), expected);
  fs::remove_all(out);
}

}  // namespace
