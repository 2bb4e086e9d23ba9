// Scenario files (docs/scenario.md): paths relative to the scenario, field validation; the run
// plot on a synthetic trajectory.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "ftsim/core/units.hpp"
#include "ftsim/plot/run_plot.hpp"
#include "ftsim/scenario/scenario.hpp"

namespace fs = std::filesystem;
using namespace ftsim;

namespace {
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / ("ftsim_scen_" + std::to_string(getpid()) + "_" + name)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return (path / name).string();
  }
};

const char* kZigzag = R"(<autopilot><coeff name="type_auto" type="string" value="ZIGZAG"/>
  <coeff name="rudder_angle" unit="deg" value="20"/><coeff name="heading_change" unit="deg" value="20"/></autopilot>)";

std::string scenario_text(const std::string& extra) {
  return "<scenario><coeff name=\"ship\" type=\"string\" value=\"" +
         fs::absolute("config/ships/kvlcc2_mmg").string() +
         "\"/><coeff name=\"autopilot\" type=\"string\" value=\"ap/zz.xml\"/>"
         "<coeff name=\"speed\" unit=\"kn\" value=\"15.5\"/>" +
         extra + "</scenario>";
}

std::string error_of(const std::string& path) {
  try {
    load_scenario(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ScenarioFile, RelativePathsResolveAgainstTheScenarioFolder) {
  TempDir d("paths");
  fs::create_directories(d.path / "ap");
  d.write("ap/zz.xml", kZigzag);
  const auto s =
      load_scenario(d.write("s.xml", scenario_text(R"(<coeff name="heading" unit="deg" value="90"/>
        <coeff name="rpm" unit="rpm" value="100"/><coeff name="integrator" type="string" value="CVODE"/>
        <environment><coeff name="ukc" unit="%" value="20"/></environment>)")));
  EXPECT_EQ(fs::path(s.autopilot_file), (d.path / "ap" / "zz.xml").lexically_normal());
  EXPECT_NEAR(s.speed, units::kn(15.5), 1e-12);
  EXPECT_NEAR(s.heading, units::pi / 2, 1e-12);
  ASSERT_TRUE(s.rps);
  EXPECT_NEAR(*s.rps, 100.0 / 60.0, 1e-12);
  EXPECT_EQ(s.integrator, "cvode");
  ASSERT_TRUE(s.environment.ukc);
  EXPECT_NEAR(*s.environment.ukc, 0.20, 1e-12);
}

TEST(ScenarioFile, BadFieldsAreNamed) {
  TempDir d("bad");
  fs::create_directories(d.path / "ap");
  d.write("ap/zz.xml", kZigzag);
  EXPECT_NE(error_of(d.write("a.xml", scenario_text(R"(<coeff name="sped" unit="kn" value="1"/>)")))
                .find("sped"),
            std::string::npos);
  EXPECT_NE(
      error_of(d.write("b.xml",
                       scenario_text(R"(<coeff name="integrator" type="string" value="euler"/>)")))
          .find("euler"),
      std::string::npos);
  EXPECT_NE(error_of(d.write("c.xml", scenario_text("<autopilot/>"))).find("not both"),
            std::string::npos);
  EXPECT_NE(error_of(d.write("d.xml", scenario_text("<tracks/>"))).find("tracks"),
            std::string::npos);
  EXPECT_NE(
      error_of(
          d.write("e.xml",
                  "<scenario><coeff name=\"ship\" type=\"string\" value=\"nope\"/></scenario>"))
          .find("nope"),
      std::string::npos);
  EXPECT_NE(error_of((d.path / "missing.xml").string()).find("not found"), std::string::npos);
  // a name the OS refuses (longer than NAME_MAX; found by the fuzz_scenario smoke) is a named
  // "does not exist" of the field, not a filesystem_error out of the reader
  const std::string overlong(5000, 'x');
  EXPECT_NE(error_of(d.write("g.xml", "<scenario><coeff name=\"ship\" type=\"string\" value=\"" +
                                          overlong + "\"/></scenario>"))
                .find("does not exist"),
            std::string::npos);
  EXPECT_NE(error_of((d.path / overlong).string()).find("not found"), std::string::npos);
  // a NaN speed in the file is rejected by the dialect with the file and line
  EXPECT_NE(
      error_of(
          d.write("f.xml", "<scenario><coeff name=\"ship\" type=\"string\" value=\"" +
                               fs::absolute("config/ships/kvlcc2_mmg").string() +
                               "\"/><coeff name=\"autopilot\" type=\"string\" value=\"ap/zz.xml\"/>"
                               "<coeff name=\"speed\" unit=\"kn\" value=\"nan\"/></scenario>"))
          .find("f.xml:1"),
      std::string::npos);
}

TEST(ScenarioFile, UniformEnvironmentFromOptions) {
  EXPECT_FALSE(uniform_environment(std::nullopt, std::nullopt).depth);
  EXPECT_NEAR(*uniform_environment(30.0, std::nullopt).depth, 30.0, 1e-12);
  EXPECT_NEAR(*uniform_environment(std::nullopt, 50.0).ukc, 0.5, 1e-12);
  EXPECT_THROW(uniform_environment(30.0, 20.0), InputError);
  EXPECT_THROW(uniform_environment(std::nan(""), std::nullopt), InputError);
  EXPECT_THROW(uniform_environment(std::nullopt, -5.0), InputError);
}

// A circle of radius 500 m: the PNG has the requested size, the track is drawn (blue pixels in
// the left half) and the time histories (in the right half).
TEST(RunPlot, DrawsTrackAndHistories) {
  Trajectory tr;
  tr.columns = {{"time", "s"},      {"x", "m"},      {"y", "m"},    {"heading", "deg"},
                {"rudder1", "deg"}, {"speed", "kn"}, {"r", "deg/s"}};
  for (int i = 0; i <= 600; ++i) {
    const double a = 0.01 * i;
    tr.rows.push_back({double(i), 500 * std::sin(a), 500 - 500 * std::cos(a),
                       units::to_deg(units::wrap_2pi(a)), 35.0, 6.0, units::to_deg(0.01)});
  }
  TempDir d("plot");
  plot::PlotInfo info;
  info.title = "synthetic circle";
  info.lpp = 100;
  info.beam = 20;
  info.width = 1200;
  info.height = 700;
  const std::string png = (d.path / "p.png").string();
  plot::plot_run(tr, info, png);
  const cv::Mat img = cv::imread(png);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 1200);
  EXPECT_EQ(img.rows, 700);
  int blue_left = 0, coloured_right = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const auto p = img.at<cv::Vec3b>(y, x);
      const bool blue = p[0] > 150 && p[2] < 80;
      const bool coloured = std::abs(int(p[0]) - int(p[2])) > 60;
      if (x < img.cols / 2 && blue) ++blue_left;
      if (x > img.cols / 2 && coloured) ++coloured_right;
    }
  EXPECT_GT(blue_left, 1000);
  EXPECT_GT(coloured_right, 1000);
  // one row or no heading: an InputError, not a crash
  Trajectory one = tr;
  one.rows.resize(1);
  EXPECT_THROW(plot::plot_run(one, info, png), InputError);
  Trajectory nohead;
  nohead.columns = {{"time", "s"}, {"x", "m"}, {"y", "m"}};
  nohead.rows = {{0, 0, 0}, {1, 1, 1}};
  EXPECT_THROW(plot::plot_run(nohead, info, png), InputError);
}
