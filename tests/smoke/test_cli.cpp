// The CLI contract, exercised on the built ftsim binary (tests run in the repository root).
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

namespace fs = std::filesystem;

namespace {
struct Result {
  int rc = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Result ftsim(const std::string& args) {
  static int n = 0;
  const fs::path err = fs::temp_directory_path() /
                       ("ftsim_cli_err_" + std::to_string(getpid()) + "_" + std::to_string(++n));
  const std::string cmd = std::string(FTSIM_BINARY_DIR) + "/ftsim " + args + " 2>" + err.string();
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  std::size_t k;
  while ((k = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), k);
  const int status = pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = slurp(err);
  fs::remove(err);
  return r;
}

/// Removes the folders the tests made when the test program exits.
struct TempDirs {
  std::vector<fs::path> dirs;
  ~TempDirs() {
    std::error_code ec;
    for (const auto& d : dirs) fs::remove_all(d, ec);
  }
};
TempDirs& temp_dirs() {
  static TempDirs t;
  return t;
}

fs::path out_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("ftsim_cli_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(d);
  temp_dirs().dirs.push_back(d);
  return d;
}

// The ship of the CLI contract (tabular KVLCC2).
const std::string kShip = "--ship config/ships/kvlcc2";

nlohmann::json json_of(const Result& r) {
  EXPECT_EQ(r.rc, 0) << r.err;
  return nlohmann::json::parse(r.out);  // the whole stdout must be ONE JSON object
}
}  // namespace

TEST(Cli, ZigzagJsonHasTheContractKeys) {
  const auto d = out_dir("zigzag");
  const auto j =
      json_of(ftsim("zigzag " + kShip + " --speed-kn 15.5 --rudder 20 --heading 20 --out " +
                    d.string() + " --json"));
  for (const char* k : {"first_overshoot_deg", "second_overshoot_deg", "third_overshoot_deg",
                        "period_s", "sailed_time_s", "rps", "rpm", "end_reason"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_GT(j["first_overshoot_deg"].get<double>(), 0.0);
  EXPECT_GT(j["period_s"].get<double>(), 0.0);
  EXPECT_NEAR(j["rpm"].get<double>(), 60.0 * j["rps"].get<double>(), 1e-9);
  EXPECT_EQ(j["rps_source"], "self-propulsion");
  EXPECT_TRUE(fs::exists(d / "trajectory.csv"));
  EXPECT_TRUE(fs::exists(d / "summary.json"));
  EXPECT_EQ(nlohmann::json::parse(slurp(d / "summary.json")), j);
}

// Port first mirrors the first order: the first execute happens at -b.
TEST(Cli, ZigzagPortFirstAndUkc) {
  const auto d = out_dir("zigzag_port");
  const auto j = json_of(ftsim("zigzag " + kShip +
                               " --speed-kn 15.5 --rudder 10 --heading 10 "
                               "--first port --ukc 50 --out " +
                               d.string() + " --json"));
  EXPECT_EQ(j["first_side"], "port");
  EXPECT_NEAR(j["depth_m"].get<double>(), 20.8 * 1.5, 1e-9);  // --ukc PCT: h = T (1 + PCT/100)
  bool found = false;
  for (const auto& e : j["events"])
    if (e["kind"] == "execute") {
      EXPECT_NE(e["detail"].get<std::string>().find("to starboard"), std::string::npos);
      found = true;
      break;
    }
  EXPECT_TRUE(found);
}

TEST(Cli, TurnJsonHasTheContractKeysAndPlot) {
  const auto d = out_dir("turn");
  const auto j = json_of(ftsim("turn " + kShip + " --speed-kn 15.5 --rudder 35 --out " +
                               d.string() + " --json --plot --integrator cvode"));
  for (const char* k : {"advance_m", "transfer_m", "tactical_diameter_m", "sailed_time_s"})
    ASSERT_TRUE(j[k].is_number()) << k;
  EXPECT_GT(j["advance_m"].get<double>(), j["transfer_m"].get<double>());
  EXPECT_EQ(j["integrator"], "cvode");
  const cv::Mat img = cv::imread((d / "plot.png").string());
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 1800);
  EXPECT_EQ(img.rows, 1050);
}

// Accelerating at the 15.5 kn self-propulsion rate ends at 15.5 kn (within 1 %).
TEST(Cli, AccelReachesTheSelfPropulsionSpeed) {
  const auto z = json_of(ftsim("zigzag " + kShip +
                               " --speed-kn 15.5 --rudder 20 --heading 20 --executes 1 --out " +
                               out_dir("rps").string() + " --json"));
  const double rps = z["rps"].get<double>();
  const auto d = out_dir("accel");
  const auto j = json_of(ftsim("accel " + kShip + " --speed-kn 10 --rps " + std::to_string(rps) +
                               " --duration 4000 --out " + d.string() + " --json"));
  ASSERT_TRUE(j["steady_speed_ms"].is_number());
  EXPECT_NEAR(j["steady_speed_ms"].get<double>(), 15.5 * 1852.0 / 3600.0,
              0.01 * 15.5 * 1852.0 / 3600.0);
  EXPECT_GT(j["sailed_time_s"].get<double>(), 0.0);
}

TEST(Cli, StopAndStepAndRun) {
  const auto s =
      json_of(ftsim("stop " + kShip + " --speed-kn 15.5 --end-speed 3 --duration 3000 --out " +
                    out_dir("stop").string() + " --json"));
  ASSERT_TRUE(s["stopping_time_s"].is_number()) << s.dump();
  EXPECT_GT(s["track_reach_m"].get<double>(), 0.0);
  const auto st =
      json_of(ftsim("step " + kShip + " --speed-kn 15.5 --rudder 10 --duration 300 --out " +
                    out_dir("step").string() + " --json"));
  EXPECT_NEAR(st["sailed_time_s"].get<double>(), 300.0, 0.1);
  EXPECT_GT(st["nomoto_k_1s"].get<double>(), 0.0);  // starboard rudder, starboard turn
  const auto d = out_dir("run");
  const auto r = json_of(
      ftsim("run config/scenarios/default.xml --duration 200 --out " + d.string() + " --json"));
  EXPECT_NEAR(r["sailed_time_s"].get<double>(), 200.0, 1e-6);
  EXPECT_EQ(r["end_reason"], "time limit");
  const auto p = ftsim("plot " + (d / "trajectory.csv").string() + " -o " + (d / "t.png").string());
  EXPECT_EQ(p.rc, 0) << p.err;
  EXPECT_TRUE(fs::exists(d / "t.png"));
}

TEST(Cli, BadInputExitsNonZeroWithAClearMessage) {
  const std::string out = " --out " + out_dir("bad").string() + " --json";
  const auto unknown = ftsim(
      "zigzag --ship config/ships/no_such_ship --speed-kn 15.5 --rudder 20 --heading 20" + out);
  EXPECT_NE(unknown.rc, 0);
  EXPECT_NE(unknown.err.find("no_such_ship"), std::string::npos) << unknown.err;
  EXPECT_TRUE(unknown.out.empty());
  const auto nan = ftsim("zigzag " + kShip + " --speed-kn nan --rudder 20 --heading 20" + out);
  EXPECT_NE(nan.rc, 0);
  EXPECT_NE(nan.err.find("speed"), std::string::npos) << nan.err;
  const auto shallow = ftsim("turn " + kShip + " --speed-kn 15.5 --depth 15" + out);
  EXPECT_NE(shallow.rc, 0);
  EXPECT_NE(shallow.err.find("draft"), std::string::npos) << shallow.err;
  const auto rudder = ftsim("turn " + kShip + " --speed-kn 15.5 --rudder 45" + out);
  EXPECT_NE(rudder.rc, 0);
  EXPECT_NE(rudder.err.find("maximum"), std::string::npos) << rudder.err;
  const auto both = ftsim("turn " + kShip + " --speed-kn 15.5 --depth 30 --ukc 20" + out);
  EXPECT_NE(both.rc, 0);
  const auto side =
      ftsim("zigzag " + kShip + " --speed-kn 15.5 --rudder 20 --heading 20 --first left" + out);
  EXPECT_NE(side.rc, 0);
  EXPECT_NE(side.err.find("left"), std::string::npos) << side.err;
  const auto scen = ftsim("run config/scenarios/does_not_exist.xml" + out);
  EXPECT_NE(scen.rc, 0);
  EXPECT_NE(scen.err.find("does_not_exist"), std::string::npos) << scen.err;
  const auto csv = ftsim("plot no_such.csv -o " + (out_dir("badplot") / "x.png").string());
  EXPECT_NE(csv.rc, 0);
}

// Outputs that cannot mix (issue 8 item 6): an output failure is "output error" with exit code 3,
// leaves no temporary files or folders, and a previous result folder stays whole; a folder of
// other files is never replaced.
TEST(Cli, OutputErrorsHaveTheirOwnExitCodeAndNeverMixResults) {
  const fs::path root = out_dir("mix");
  fs::create_directories(root);
  const std::string run = "run config/scenarios/default.xml --duration 20 --out ";
  const Result bad = ftsim(run + "/proc/ftsim_no_such/run");
  EXPECT_EQ(bad.rc, 3) << bad.err;
  EXPECT_NE(bad.err.find("output error"), std::string::npos) << bad.err;
  const fs::path target = root / "run";
  const Result ok = ftsim(run + target.string());
  ASSERT_EQ(ok.rc, 0) << ok.err;
  const std::string summary = slurp(target / "summary.json");
  ASSERT_FALSE(summary.empty());
  // A second run that fails on its input leaves the first run's folder as it was.
  const Result failed = ftsim("run config/scenarios/no_such.xml --out " + target.string());
  EXPECT_EQ(failed.rc, 2);
  EXPECT_EQ(slurp(target / "summary.json"), summary);
  // A folder holding the user's own files is not replaced.
  std::ofstream(target / "notes.txt") << "mine";
  const Result refuse = ftsim(run + target.string());
  EXPECT_EQ(refuse.rc, 3) << refuse.err;
  EXPECT_NE(refuse.err.find("not an ftsim result file"), std::string::npos) << refuse.err;
  EXPECT_TRUE(fs::exists(target / "notes.txt"));
  EXPECT_EQ(slurp(target / "summary.json"), summary);
  // Nothing temporary is left anywhere.
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string n = e.path().filename().string();
    EXPECT_EQ(n.find(".part"), std::string::npos) << e.path();
    EXPECT_EQ(n.find(".tmp"), std::string::npos) << e.path();
    EXPECT_EQ(n.find(".old"), std::string::npos) << e.path();
  }
}
