// Batch runs: sweeps expand to one case each, a failing case is reported and the batch goes on,
// and runs on several threads sharing one ship model give bit-identical results to one thread.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "ftsim/core/units.hpp"
#include "ftsim/study/batch.hpp"
#include "ftsim/study/study.hpp"

using namespace ftsim;

TEST(Batch, SweepsFailuresAndThreadDeterminism) {
  const std::string dir = std::string(FTSIM_SOURCE_DIR) + "/config/scenarios/";
  auto cases = make_batch({dir + "default.xml"}, {units::kn(12), units::kn(15.5)}, {});
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_NE(cases[0].id, cases[1].id);
  for (auto& c : cases) c.scenario.duration = 300.0;
  // A case that cannot run (speed beyond the engine) must not stop the others.
  BatchCase bad = cases[0];
  bad.id = "too_fast";
  bad.scenario.speed = units::kn(40);
  cases.insert(cases.begin() + 1, bad);
  const auto one = run_batch(cases, 1, "");
  const auto two = run_batch(cases, 2, "");
  ASSERT_EQ(one.size(), 3u);
  EXPECT_TRUE(one[0].ok);
  EXPECT_FALSE(one[1].ok);
  EXPECT_NE(one[1].error.find("cannot be reached"), std::string::npos) << one[1].error;
  EXPECT_TRUE(one[2].ok);
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].ok, two[i].ok);
    EXPECT_EQ(one[i].kpis.dump(), two[i].kpis.dump());  // bit-for-bit repeatable
  }
  // The slower approach reaches the first execute later.
  EXPECT_GT(one[0].kpis["time_to_first_execute_s"].get<double>(),
            one[2].kpis["time_to_first_execute_s"].get<double>());
  const std::string csv = batch_csv(one);
  EXPECT_NE(csv.find("too_fast,failed"), std::string::npos);
}

TEST(Batch, IsTheStudyExpansionOfItsSweepAxes) {
  // `ftsim batch A.xml --speed-kn 12,15.5 --ukc 20,35` = the study manifest with A.xml as its base
  // and the axes speed x ukc (product), run by the study runner: same scenarios case by case.
  const std::string src = FTSIM_SOURCE_DIR;
  const auto b = make_batch({src + "/config/scenarios/default.xml"},
                            {units::kn(12), units::kn(15.5)}, {20, 35});
  const auto d = std::filesystem::temp_directory_path() / "ftsim_batch_manifest";
  std::filesystem::create_directories(d);
  std::ofstream(d / "study.xml")
      << "<study name=\"b\"><coeff name=\"scenario\" type=\"string\" value=\"" << src
      << R"(/config/scenarios/default.xml"/>
  <axis kind="speed"><col name="value" unit="kn"/><row>12</row><row>15.5</row></axis>
  <axis kind="ukc"><col name="value" unit="%"/><row>20</row><row>35</row></axis></study>)";
  const auto s = study::expand(study::load_manifest((d / "study.xml").string()));
  ASSERT_EQ(b.size(), 4u);
  ASSERT_EQ(s.size(), 4u);
  // <scenario name>[_<kn>kn][_ukc<pct>] as before the batch became a study in memory.
  const char* ids[] = {"kvlcc2_zigzag_20_20_deep_12kn_ukc20", "kvlcc2_zigzag_20_20_deep_12kn_ukc35",
                       "kvlcc2_zigzag_20_20_deep_15.5kn_ukc20",
                       "kvlcc2_zigzag_20_20_deep_15.5kn_ukc35"};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(b[i].id, ids[i]);
    EXPECT_TRUE(b[i].load_error.empty()) << b[i].load_error;
    EXPECT_DOUBLE_EQ(b[i].scenario.speed, s[i].scenario.speed);
    ASSERT_TRUE(b[i].scenario.environment.ukc && s[i].scenario.environment.ukc);
    EXPECT_DOUBLE_EQ(*b[i].scenario.environment.ukc, *s[i].scenario.environment.ukc);
  }
  EXPECT_DOUBLE_EQ(*b[1].scenario.environment.ukc, 0.35);
  EXPECT_DOUBLE_EQ(b[2].scenario.speed, units::kn(15.5));
  // A UKC sweep on a bathymetry: the case carries the error (batch) or the manifest is refused.
  const auto canal = make_batch({src + "/config/scenarios/panama_canal.xml"}, {}, {20});
  ASSERT_EQ(canal.size(), 1u);
  EXPECT_NE(canal[0].load_error.find("cannot apply"), std::string::npos) << canal[0].load_error;
}

TEST(Batch, CaseFoldersAreCompleteOrAbsent) {
  // Outputs go through the study runner: each case folder appears whole (renamed into place), a
  // failed case leaves none, and no temporary folder is left behind.
  const std::string src = FTSIM_SOURCE_DIR;
  auto cases = make_batch({src + "/config/scenarios/default.xml"}, {units::kn(12)}, {});
  cases[0].scenario.duration = 60.0;
  BatchCase bad = cases[0];
  bad.id = "too_fast";
  bad.scenario.speed = units::kn(40);
  cases.push_back(bad);
  const auto out = std::filesystem::temp_directory_path() / "ftsim_batch_folders";
  std::filesystem::remove_all(out);
  const auto r = run_batch(cases, 2, out.string());
  ASSERT_TRUE(r[0].ok) << r[0].error;
  EXPECT_FALSE(r[1].ok);
  for (const char* f : {"trajectory.csv", "summary.json", "events.csv"})
    EXPECT_TRUE(std::filesystem::exists(out / cases[0].id / f)) << f;
  EXPECT_FALSE(std::filesystem::exists(out / "too_fast"));
  for (const auto& e : std::filesystem::directory_iterator(out))
    EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
}
