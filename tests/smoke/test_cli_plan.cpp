// `ftsim plan`: the outputs and JSON contract, the track read back by TRACKCONTROL's reader,
// bathymetry maps (ESRI grid, scattered points) with the navigability rule, and the named errors
// (exit code 2, message naming the error).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../support/cli_runner.hpp"
#include "ftsim/autopilot/io/track.hpp"
#include "ftsim/planning/grid_map.hpp"
#include "ftsim/planning/planner.hpp"

namespace fs = std::filesystem;

namespace {
using Result = ftsim::test::CliResult;
using ftsim::test::run_ftsim;

fs::path tmp(const std::string& name) {
  return fs::temp_directory_path() / ("ftsim_plan_" + std::to_string(getpid()) + "_" + name);
}

const std::string kTank =
    "plan --map config/maps/towing_tank.png --resolution 0.2 --start 4.5,4.5 --goal 58.1,4.5 ";
}  // namespace

TEST(CliPlan, AtfmsTankWritesTrackCsvPngAndJson) {
  const fs::path out = tmp("tank");
  const Result r =
      run_ftsim(kTank + "--method atfms --heading 0 --turning-angle 30 --range 4 --out " +
                out.string() + " --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);  // stdout is one JSON object
  for (const char* key : {"length_m", "min_clearance_m", "waypoints", "method", "cells", "time_s"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["method"], "atfms");
  EXPECT_EQ(j["cells"], 450 * 45);
  EXPECT_GT(j["min_clearance_m"].get<double>(), 1.0);  // between 1 m discs in a 7 m tank
  EXPECT_GT(j["length_m"].get<double>(), 53.6);        // longer than the straight 53.6 m
  for (const char* f : {"track.xml", "track.csv", "plan.png", "plan.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  // Both track files are what TRACKCONTROL reads (autopilot/io/track.hpp), and agree.
  const auto x = ftsim::autopilot::read_track((out / "track.xml").string());
  const auto c = ftsim::autopilot::read_track((out / "track.csv").string());
  ASSERT_EQ(x.points.size(), j["waypoints"].get<std::size_t>());
  ASSERT_EQ(c.points.size(), x.points.size());
  EXPECT_NEAR(x.points.front().x, 4.5, 1e-9);
  EXPECT_NEAR(x.points.back().x, 58.1, 1e-9);
  EXPECT_NEAR(x.length(), j["length_m"].get<double>(), 1e-2);
  fs::remove_all(out);
}

TEST(CliPlan, NamedErrorsExitWithCodeTwo) {
  const fs::path out = tmp("err");
  auto err = [&](const std::string& args) {
    const Result r = run_ftsim(args + " --out " + out.string());
    EXPECT_EQ(r.rc, 2) << args << "\n" << r.err;
    return r.err;
  };
  EXPECT_NE(err(kTank.substr(0, kTank.find("--goal")) + "--goal 95,4.5").find("goal_off_map"),
            std::string::npos);
  EXPECT_NE(err("plan --map config/maps/towing_tank.png --resolution 0.2 --start 0.5,4.5 "
                "--goal 58.1,4.5")
                .find("start_on_obstacle"),
            std::string::npos);
  EXPECT_NE(err(kTank + "--method atfm").find("did you mean 'atfms'"), std::string::npos);
  EXPECT_NE(err(kTank + "--method atfms --heading 0").find("--range"), std::string::npos);
  EXPECT_NE(err(kTank + "--saturation 1.2").find("[0, 1]"), std::string::npos);
  EXPECT_NE(err(kTank + "--heading 10").find("atfms only"), std::string::npos);
  EXPECT_NE(err(kTank.substr(0, kTank.find("--start")) + "--start 4.5 --goal 58.1,4.5").find("X,Y"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(out / "track.xml"));  // nothing written by a failed plan
  fs::remove_all(out);
}

// An ESRI grid: a 2 km x 1 km basin 15 m deep with a 9 m shoal across the middle and a 20 m deep
// channel through the shoal (y 700..850 m). The rule water depth >= T (1 + UKC_min) (+ squat)
// decides which of them are open.
TEST(CliPlan, BathymetryGridNavigabilityRule) {
  const fs::path dir = tmp("bathy");
  fs::create_directories(dir);
  {
    std::ofstream f(dir / "basin.asc");
    f << "ncols 20\nnrows 40\nxllcorner 0\nyllcorner 0\ncellsize 50\nNODATA_value -9999\n";
    for (int r = 39; r >= 0; --r) {  // first row = northernmost; row r spans x in [50r, 50r+50]
      for (int c = 0; c < 20; ++c) {
        double d = 15;
        if (r >= 18 && r <= 21) d = (c >= 14 && c <= 16) ? 20 : 9;  // shoal, channel at y 725 m
        f << d << (c + 1 < 20 ? " " : "\n");
      }
    }
  }
  const std::string base = "plan --bathymetry " + (dir / "basin.asc").string() +
                           " --start 100,200 --goal 1900,200 --method fms --out " +
                           (dir / "o").string() + " ";
  const Result ok = run_ftsim(base + "--draft 10 --json");
  ASSERT_EQ(ok.rc, 0) << ok.err;
  const auto x = ftsim::autopilot::read_track((dir / "o" / "track.xml").string());
  bool through_channel = false;
  for (std::size_t k = 1; k < x.points.size(); ++k) {
    const auto &a = x.points[k - 1], &b = x.points[k];
    if ((a.x - 1000) * (b.x - 1000) <= 0) {
      const double y = a.y + (b.y - a.y) * (1000 - a.x) / (b.x - a.x);
      through_channel = y > 700 && y < 850;
    }
  }
  EXPECT_TRUE(through_channel);
  // Water depth >= T (1 + UKC_min): T 10 m, UKC 100 % needs 20 m: only the channel cells, which
  // the start cannot reach (it is on a 15 m cell): start_on_obstacle.
  const Result deep = run_ftsim(base + "--draft 10 --ukc-min 100");
  EXPECT_EQ(deep.rc, 2);
  EXPECT_NE(deep.err.find("start_on_obstacle"), std::string::npos) << deep.err;
  // The rest through the library (one process start costs more than the plan): T 8 m with
  // UKC 20 % needs 9.6 m, the shoal (9 m) is still closed; at UKC 10 % (8.8 m) it is open and
  // the straight route across it is shorter; a water level of +1.5 m opens it for T 10 m.
  namespace pl = ftsim::planning;
  auto length = [&](double draft, double ukc, double level) {
    pl::BathymetryMapOptions o;
    o.draft = draft;
    o.ukc_min = ukc;
    o.water_level = level;
    pl::PlanOptions po;
    po.method = pl::Method::fms;
    const auto map = pl::load_bathymetry_map((dir / "basin.asc").string(), o);
    return pl::plan(map, {100, 200}, {1900, 200}, po).length;
  };
  const double closed = length(8, 0.2, 0), open = length(8, 0.1, 0), high = length(10, 0, 1.5);
  EXPECT_LT(open, closed - 200);
  EXPECT_LT(high, closed - 200);
  // Squat allowance by Barrass: C_B 0.8 at 10 kn = 0.8 m.
  EXPECT_NEAR(pl::barrass_open_water_squat(0.8, 10 * 1852.0 / 3600.0), 0.8, 1e-12);
  EXPECT_THROW(length(21, 0, 0), ftsim::InputError);  // no cell of the bathymetry is navigable
  fs::remove_all(dir);
}
