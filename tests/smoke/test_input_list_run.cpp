// `ftsim run LIST`: a thesis Table 10.1 input list (10.2.1) starts a run by itself. The shipped
// list config/input_lists/folding_line.lst gives byte for byte the trajectory of the equivalent
// scenario file (config/scenarios/appendix_folding_line.xml, which reads the same list through its
// input_list field); a list that lacks an entry, has an unknown tag, or is not there is a named
// input error (exit 2) giving the list file (and line) and what to add.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "../support/cli_runner.hpp"

namespace fs = std::filesystem;
using ftsim::test::run_ftsim;
using ftsim::test::slurp_file;
using ftsim::test::TempDir;

namespace {
void expect_input_error(const ftsim::test::CliResult& r, const std::string& what) {
  EXPECT_EQ(r.rc, 2) << r.err << r.out;
  EXPECT_NE(r.err.find(what), std::string::npos) << "stderr: " << r.err;
}
}  // namespace

TEST(InputListRun, ShippedListGivesTheTrajectoryOfTheEquivalentScenario) {
  const TempDir d("list_run");
  const auto a = d.path / "list", b = d.path / "scenario";
  const auto ra = run_ftsim(
      "run config/input_lists/folding_line.lst --speed-kn 8 --depth 14.4 "
      "--duration 300 --json --out " +
      a.string());
  ASSERT_EQ(ra.rc, 0) << ra.err;
  const auto rb = run_ftsim(
      "run config/scenarios/appendix_folding_line.xml --duration 300 --json "
      "--out " +
      b.string());
  ASSERT_EQ(rb.rc, 0) << rb.err;
  const std::string ta = slurp_file(a / "trajectory.csv"), tb = slurp_file(b / "trajectory.csv");
  EXPECT_GT(ta.size(), 10000u);
  EXPECT_TRUE(ta == tb) << "the trajectories differ";
  const auto ja = nlohmann::json::parse(ra.out), jb = nlohmann::json::parse(rb.out);
  EXPECT_EQ(ja.at("kpis"), jb.at("kpis"));
  EXPECT_EQ(ja.at("manoeuvre"), "TRACKCONTROL");
  EXPECT_EQ(ja.at("scenario"), "folding_line");
  EXPECT_EQ(ja.at("depth_m"), 14.4);
  EXPECT_EQ(ja.at("sailed_time_s"), jb.at("sailed_time_s"));
  EXPECT_TRUE(fs::exists(a / "events.csv") && fs::exists(a / "summary.json"));
  // Without --depth the list runs in deep water (the default of a scenario without one).
  const auto rd = run_ftsim(
      "run config/input_lists/folding_line.lst --speed-kn 8 --duration 30 "
      "--json --out " +
      (d.path / "deep").string());
  ASSERT_EQ(rd.rc, 0) << rd.err;
  EXPECT_TRUE(nlohmann::json::parse(rd.out).at("depth_m").is_null());
}

TEST(InputListRun, MissingEntriesUnknownTagsAndMissingFilesAreNamed) {
  const TempDir d("list_errors");
  const std::string root = fs::absolute(".").string();
  const std::string ship = "EQP," + root + "/config/ships/qflex_lng\n";
  const std::string ap = root + "/config/input_lists/folding_line_autopilot.xml\n";
  const std::string alg = "ALG," + root + "/tracks/folding_line_full_scale.xml\n";
  auto list = [&](const std::string& name, const std::string& text) {
    const fs::path p = d.path / name;
    std::ofstream(p) << text;
    return p.string();
  };
  const std::string out = " --speed-kn 8 --out " + (d.path / "o").string();
  const std::string no_ap = list("no_ap.lst", "Ship files\n" + ship + alg);
  expect_input_error(run_ftsim("run " + no_ap + out),
                     no_ap +
                         ": autopilot path: the input list has no autopilot line: add the "
                         "autopilot file's path as an untagged line");
  const std::string no_alg = list("no_alg.lst", ship + "Autopilot\n" + ap);
  expect_input_error(run_ftsim("run " + no_alg + out),
                     no_alg + ":3: autopilot path: TRACKCONTROL needs a track: add an ALG line");
  const std::string no_eqp = list("no_eqp.lst", ap + alg);
  expect_input_error(run_ftsim("run " + no_eqp + out),
                     no_eqp + ": EQP: the input list names no ship: add an EQP line");
  const std::string bad_tag = list("bad_tag.lst", ship + ap + alg + "XYZ,foo.inv\n");
  expect_input_error(run_ftsim("run " + bad_tag + out),
                     bad_tag + ":4: tag XYZ: unknown input-list tag 'XYZ'");
  const std::string unread = list("unread.lst", ship + ap + alg + "SNE,sne_98.inv\n");
  expect_input_error(run_ftsim("run " + unread + out),
                     unread + ":4: tag SNE: input-list entry SNE is an FHR-format file");
  const std::string gone_ap = list("gone_ap.lst", ship + "gone.xml\n" + alg);
  expect_input_error(run_ftsim("run " + gone_ap + out),
                     gone_ap + ":2: autopilot path: autopilot file '" +
                         (d.path / "gone.xml").string() + "' does not exist");
  expect_input_error(run_ftsim("run " + (d.path / "none.lst").string() + out),
                     "none.lst: scenario file not found");
  const std::string good = list("good.lst", ship + ap + alg);
  expect_input_error(run_ftsim("run " + good + " --out " + (d.path / "o").string()),
                     "good.lst: a Table 10.1 input list gives no approach speed: give --speed-kn");
  expect_input_error(
      run_ftsim("run config/scenarios/default.xml --ukc 20 --out " + (d.path / "o").string()),
      "--ukc applies to a Table 10.1 input list");
  EXPECT_FALSE(fs::exists(d.path / "o"));
}
