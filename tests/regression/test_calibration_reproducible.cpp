// Issue 15 item 4: the committed calibrated Q-Flex LNG carrier (config/ships/qflex_lng) is exactly
// what `ftsim calibrate config/calibration/qflex_lng.xml` writes: the calibration is rerun here
// into a temporary folder (the whole fit, a few minutes) and every file compared byte for byte.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "ftsim/analysis/calibration.hpp"

namespace {

namespace fs = std::filesystem;
using namespace ftsim::analysis;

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

TEST(CalibrationReproducibleSlow, CommittedShipIsWhatTheCommandWrites) {
  const fs::path src(FTSIM_SOURCE_DIR);
  const CalibrationSpec spec =
      read_calibration_spec((src / "config/calibration/qflex_lng.xml").string());
  const fs::path out =
      fs::temp_directory_path() /
      ("ftsim_recalibrate_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(out);
  CalibrateOptions o;
  o.threads = 2;
  o.output_dir = (out / "qflex_lng").string();
  calibrate(spec, o);
  const fs::path committed = src / "config/ships/qflex_lng";
  EXPECT_EQ(names(out / "qflex_lng"), names(committed));
  for (const auto& n : names(committed)) {
    const std::string a = slurp(committed / n), b = slurp(out / "qflex_lng" / n);
    EXPECT_TRUE(a == b) << n << " differs from what ftsim calibrate writes (" << a.size() << " vs "
                        << b.size() << " bytes); rerun `build/ftsim calibrate "
                        << "config/calibration/qflex_lng.xml` and commit the result";
  }
  fs::remove_all(out);
}

}  // namespace
