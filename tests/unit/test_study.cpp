// Study manifests: expansion into stable cases, statistics and UKC windows, a failed case that
// does not stop the rest, sharding 3 ways + merging = byte-identical to one run, and a killed
// study completed by --resume without redoing finished cases. Short runs (a 60 s zigzag of the
// KVLCC2 in 30 m of water) keep this fast.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "ftsim/core/datetime.hpp"
#include "ftsim/study/study.hpp"

using namespace ftsim;
namespace fs = std::filesystem;

namespace {

const std::string kSrc = FTSIM_SOURCE_DIR;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ftsim_study_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// A scenario (KVLCC2 zigzag, 30 m of water, `duration` s) and a manifest with `axes` in `d`.
std::string write_study(const fs::path& d, const std::string& axes, double duration = 60,
                        const std::string& extra = "") {
  std::ofstream(d / "scenario.xml") << R"(<scenario name="zz">
  <coeff name="ship" type="string" value=")"
                                    << kSrc << R"(/config/ships/kvlcc2"/>
  <coeff name="autopilot" type="string" value=")"
                                    << kSrc << R"(/config/autopilots/zigzag_20_20.xml"/>
  <coeff name="speed" unit="kn" value="12"/>
  <coeff name="output_period" unit="s" value="2"/>
  <coeff name="duration" unit="s" value=")"
                                    << duration << R"("/>
  <environment><coeff name="depth" unit="m" value="30"/></environment>
</scenario>)";
  std::ofstream(d / "study.xml") << R"(<study name="t">
  <coeff name="scenario" type="string" value="scenario.xml"/>)"
                                 << extra << axes << "</study>";
  return (d / "study.xml").string();
}

const char* kZip = R"(<coeff name="combine" type="string" value="zip"/>
  <axis kind="departure"><coeff name="from" type="string" value="2018-01-03T00:00Z"/>
    <coeff name="to" type="string" value="2018-01-03T00:20Z"/>
    <coeff name="step" unit="min" value="10"/></axis>
  <axis kind="water_level_offset"><col name="value" unit="m"/><row>-1</row><row>0</row><row>1</row></axis>)";

const char* kProduct = R"(
  <axis kind="speed"><col name="value" unit="kn"/><row>12</row><row>40</row></axis>
  <axis kind="water_level_offset"><coeff name="from" unit="m" value="0"/>
    <coeff name="to" unit="m" value="1"/><coeff name="step" unit="m" value="0.5"/></axis>)";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(Study, ManifestExpandsIntoStableCases) {
  const auto d = fresh_dir("expand");
  const auto m = study::load_manifest(write_study(d, kProduct));
  const auto cases = study::expand(m);
  ASSERT_EQ(cases.size(), 6u);
  EXPECT_EQ(cases[0].id, "c0000");
  EXPECT_EQ(cases[5].id, "c0005");
  // Product: the last axis varies fastest.
  EXPECT_EQ(cases[1].params[0].second, "12");
  EXPECT_EQ(cases[1].params[1].second, "0.5");
  EXPECT_NEAR(cases[1].scenario.water_level_offset, 0.5, 1e-12);
  EXPECT_NEAR(cases[3].scenario.speed, 40 * 1852.0 / 3600.0, 1e-9);
  // Expansion is deterministic; shards partition the cases.
  const auto again = study::expand(study::load_manifest((d / "study.xml").string()));
  for (std::size_t i = 0; i < cases.size(); ++i) EXPECT_EQ(cases[i].params, again[i].params);
  std::size_t total = 0;
  for (int s = 0; s < 3; ++s) total += study::shard(cases, s, 3).size();
  EXPECT_EQ(total, cases.size());
  EXPECT_THROW(study::shard(cases, 3, 3), InputError);

  const auto z = study::expand(study::load_manifest(write_study(d, kZip)));
  ASSERT_EQ(z.size(), 3u);
  EXPECT_EQ(format_utc(*z[2].scenario.start_time), "2018-01-03T00:20:00Z");
  EXPECT_NEAR(z[2].scenario.water_level_offset, 1.0, 1e-12);

  auto bad = [&](const std::string& axes, const std::string& what) {
    try {
      study::load_manifest(write_study(d, axes));
      ADD_FAILURE() << "no error for " << axes;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  bad(R"(<axis kind="tide"><col name="value"/><row>1</row></axis>)", "axis kind 'tide'");
  bad(R"(<coeff name="ukc_minimum" value="1"/>)", "unknown study field 'ukc_minimum'");
  bad(R"(<coeff name="combine" type="string" value="zip"/>
      <axis kind="speed"><col name="value" unit="kn"/><row>12</row></axis>
      <axis kind="water_level_offset"><col name="value"/><row>1</row><row>2</row></axis>)",
      "same number");
  bad(R"(<axis kind="coeff" field="NoSuchGain"><col name="value"/><row>1</row></axis>)",
      "NoSuchGain");
  // A departure every second over a year (a step in s where min was meant) is refused, not
  // expanded into 3e7 runs (found by fuzz_study as a hang).
  bad(R"(<axis kind="departure"><coeff name="from" type="string" value="2018-01-01T00:00Z"/>
      <coeff name="to" type="string" value="2019-01-01T00:00Z"/>
      <coeff name="step" unit="s" value="1"/></axis>)",
      "at most 100000");
}

TEST(Study, StatisticsWindowsAndFailedCases) {
  const auto d = fresh_dir("windows");
  const auto m = study::load_manifest(write_study(d, kZip, 60, R"(
  <coeff name="ukc_min" unit="%" value="45"/>)"));
  const auto cases = study::expand(m);
  study::RunOptions o;
  o.jobs = 2;
  const auto sum = study::run_cases(m, cases, cases, (d / "out").string(), o);
  EXPECT_EQ(sum.run, 3u);
  EXPECT_EQ(sum.failed, 0u);
  const auto st = study::finalize_study((d / "out").string());
  // Gross UKC (7.2) = (30 + offset - T) / T with T = 20.8 m: 39.4, 44.2, 49.0 %.
  ASSERT_TRUE(st["min_ukc_pct"].is_object());
  EXPECT_NEAR(st["min_ukc_pct"]["value"].get<double>(), 100 * (29.0 - 20.8) / 20.8, 1e-6);
  EXPECT_EQ(st["min_ukc_pct"]["case"], "c0000");
  EXPECT_EQ(st["min_ukc_pct"]["time"], "2018-01-03T00:00:00Z");
  ASSERT_EQ(st["windows"].size(), 1u);
  EXPECT_EQ(st["windows"][0]["from"], "2018-01-03T00:20:00Z");
  EXPECT_EQ(st["windows"][0]["cases"], 1);
  // Another rule, given at finalize time: two admissible departures in a row.
  const auto st40 = study::finalize_study((d / "out").string(), 40.0);
  ASSERT_EQ(st40["windows"].size(), 1u);
  EXPECT_EQ(st40["windows"][0]["from"], "2018-01-03T00:10:00Z");
  EXPECT_EQ(st40["windows"][0]["to"], "2018-01-03T00:20:00Z");
  for (const char* f :
       {"cases.csv", "study.json", "stats/along_route_ukc.csv", "stats/along_route_ukc.png",
        "stats/over_departure_rudder.csv", "stats/windows.csv", "stats/windows.png",
        "c0001/trajectory.csv", "c0001/case.json"})
    EXPECT_TRUE(fs::exists(d / "out" / f)) << f;
  // Along the route: every case is in the first bin; its percentiles span the three cases.
  std::ifstream a(d / "out" / "stats" / "along_route_ukc.csv");
  std::string header, first;
  std::getline(a, header);
  std::getline(a, first);
  EXPECT_EQ(first.substr(0, first.find(',', first.find(',') + 1) + 2), "0,500,3");
}

TEST(Study, ShardedThreeWaysAndMergedIsByteIdentical) {
  const auto d = fresh_dir("shards");
  const auto m = study::load_manifest(write_study(d, kProduct, 40));
  const auto cases = study::expand(m);
  study::RunOptions o;
  o.jobs = 2;
  const auto whole = study::run_cases(m, cases, cases, (d / "one").string(), o);
  EXPECT_EQ(whole.failed, 3u);  // 40 kn cannot be reached: recorded, the rest went on
  const auto st = study::finalize_study((d / "one").string());
  EXPECT_EQ(st["failed"].size(), 3u);
  EXPECT_EQ(st["ok"], 3);
  std::vector<std::string> dirs;
  for (int s = 0; s < 3; ++s) {
    const std::string sd = (d / ("shard" + std::to_string(s))).string();
    study::run_cases(m, cases, study::shard(cases, s, 3), sd, o);
    EXPECT_THROW(study::finalize_study(sd), InputError);  // incomplete on its own
    dirs.push_back(sd);
  }
  study::merge_studies(dirs, (d / "merged").string());
  std::size_t compared = 0;
  for (const auto& e : fs::recursive_directory_iterator(d / "one")) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), d / "one");
    ASSERT_TRUE(fs::exists(d / "merged" / rel)) << rel;
    EXPECT_EQ(slurp(e.path()), slurp(d / "merged" / rel)) << rel;
    ++compared;
  }
  EXPECT_GT(compared, 20u);
}

TEST(Study, KilledStudyCompletesWithResumeWithoutRedoingCases) {
  const auto d = fresh_dir("resume");
  const std::string manifest = write_study(d, R"(
  <axis kind="water_level_offset"><coeff name="from" unit="m" value="0"/>
    <coeff name="to" unit="m" value="0.7"/><coeff name="step" unit="m" value="0.1"/></axis>)",
                                           400);
  const std::string out = (d / "out").string();
  const std::string bin = std::string(FTSIM_BINARY_DIR) + "/ftsim";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int devnull = ::open("/dev/null", 1);
    dup2(devnull, 1);
    dup2(devnull, 2);
    execl(bin.c_str(), bin.c_str(), "study", manifest.c_str(), "--out", out.c_str(), "--jobs", "1",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  auto complete = [&] {
    std::vector<std::string> ids;
    for (int i = 0; i < 8; ++i) {
      char id[16];
      std::snprintf(id, sizeof id, "c%04d", i);
      if (fs::exists(fs::path(out) / id / "case.json")) ids.push_back(id);
    }
    return ids;
  };
  const auto t0 = std::chrono::steady_clock::now();
  while (complete().size() < 2 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  const auto done = complete();
  ASSERT_GE(done.size(), 2u);
  ASSERT_LT(done.size(), 8u) << "the study finished before it could be killed";
  std::map<std::string, std::string> before;
  for (const auto& id : done) before[id] = slurp(fs::path(out) / id / "case.json");
  std::map<std::string, fs::file_time_type> mtimes;
  for (const auto& id : done) mtimes[id] = fs::last_write_time(fs::path(out) / id / "case.json");
  EXPECT_FALSE(fs::exists(fs::path(out) / "study.json"));  // nothing final from a killed run

  const auto m = study::load_manifest(manifest);
  const auto cases = study::expand(m);
  study::RunOptions o;
  o.resume = true;
  const auto sum = study::run_cases(m, cases, cases, out, o);
  EXPECT_EQ(sum.skipped, done.size());
  EXPECT_EQ(sum.run, 8u - done.size());
  for (const auto& id : done) {
    EXPECT_EQ(fs::last_write_time(fs::path(out) / id / "case.json"), mtimes[id]) << id;
    EXPECT_EQ(slurp(fs::path(out) / id / "case.json"), before[id]);
  }
  const auto st = study::finalize_study(out);
  EXPECT_EQ(st["cases"], 8);
  EXPECT_EQ(st["ok"], 8);
}

TEST(Study, CaseFilesChooseWhatEachCaseFolderGets) {
  // case_files (record/folder_sinks.hpp, by name): a study without trajectory.csv per case has
  // the same statistics (they come from the rows in memory), byte for byte.
  const auto d = fresh_dir("case_files");
  fs::create_directories(d / "all");
  fs::create_directories(d / "events");
  const auto all = study::load_manifest(write_study(d / "all", kZip, 60));
  const auto ev = study::load_manifest(write_study(d / "events", kZip, 60, R"(
  <coeff name="case_files" type="string" value="events"/>)"));
  EXPECT_EQ(all.case_files, (std::vector<std::string>{"trajectory", "events"}));
  EXPECT_EQ(ev.case_files, (std::vector<std::string>{"events"}));
  study::RunOptions o;
  o.jobs = 2;
  for (const auto* m : {&all, &ev}) {
    const auto cases = study::expand(*m);
    const auto out = (fs::path(m->file).parent_path() / "out").string();
    EXPECT_EQ(study::run_cases(*m, cases, cases, out, o).failed, 0u);
    study::finalize_study(out);
  }
  for (const char* id : {"c0000", "c0001", "c0002"}) {
    EXPECT_TRUE(fs::exists(d / "all/out" / id / "trajectory.csv")) << id;
    EXPECT_FALSE(fs::exists(d / "events/out" / id / "trajectory.csv")) << id;
    for (const char* f : {"events.csv", "summary.json", "case.json"}) {
      EXPECT_TRUE(fs::exists(d / "events/out" / id / f)) << id << "/" << f;
      EXPECT_EQ(slurp(d / "all/out" / id / f), slurp(d / "events/out" / id / f)) << id << f;
    }
  }
  for (const char* f : {"cases.csv", "stats/along_route_ukc.csv", "stats/windows.csv"})
    EXPECT_EQ(slurp(d / "all/out" / f), slurp(d / "events/out" / f)) << f;
  // A misspelt name is refused with the line and the known names.
  fs::create_directories(d / "bad");
  try {
    study::load_manifest(write_study(d / "bad", kZip, 60, R"(
  <coeff name="case_files" type="string" value="trajectry events"/>)"));
    FAIL() << "a misspelt case file was accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("study.xml:3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did you mean 'trajectory'"), std::string::npos) << msg;
  }
  EXPECT_THROW(study::load_manifest(write_study(d / "bad", kZip, 60, R"(
  <coeff name="case_files" type="string" value="events events"/>)")),
               InputError);
}
