// Every case of docs/bad_inputs.md, tried as a new user would, on the built ftsim binary: each
// gives its named error (exit 2 = input error, 4 = the run went wrong) and never a result with
// exit 0. The cases that once gave a wrong result with exit 0 (issue 8) are all here.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "../support/cli_runner.hpp"

namespace fs = std::filesystem;

namespace {
using Result = ftsim::test::CliResult;
using ftsim::test::slurp_file;
Result run_cli(const std::string& args) { return ftsim::test::run_ftsim(args); }
std::string slurp(const fs::path& p) { return slurp_file(p); }

/// A scratch folder under the system temp folder, removed when the test program exits.
struct Scratch {
  fs::path dir;
  explicit Scratch(const std::string& name)
      : dir(fs::temp_directory_path() / ("ftsim_bad_" + std::to_string(getpid()) + "_" + name)) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  fs::path write(const std::string& rel, const std::string& text) const {
    const fs::path p = dir / rel;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }
};

/// Copy of a shipped file with the first match of `from` replaced by `to`.
std::string edited(const std::string& file, const std::string& from, const std::string& to) {
  std::string s = slurp(file);
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from << " not in " << file;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

/// A ship folder copied from config/ships/<name> with ship.xml edited.
fs::path edited_ship(const Scratch& d, const std::string& name, const std::string& from,
                     const std::string& to) {
  const fs::path dst = d.dir / name;
  fs::create_directories(dst);
  for (const auto& e : fs::directory_iterator("config/ships/" + name))
    if (e.is_regular_file()) fs::copy_file(e.path(), dst / e.path().filename());
  std::ofstream(dst / "ship.xml") << edited("config/ships/" + name + "/ship.xml", from, to);
  return dst;
}

std::string scenario_xml(const std::string& ship, const std::string& autopilot,
                         const std::string& extra, const std::string& speed_kn = "15.5") {
  return "<scenario><coeff name=\"ship\" type=\"string\" value=\"" + ship +
         "\"/><coeff name=\"autopilot\" type=\"string\" value=\"" + autopilot +
         "\"/><coeff name=\"speed\" unit=\"kn\" value=\"" + speed_kn + "\"/>" + extra +
         "</scenario>";
}

void expect_error(const Result& r, int rc, const std::string& what) {
  EXPECT_EQ(r.rc, rc) << r.err << r.out;
  EXPECT_NE(r.err.find(what), std::string::npos) << "stderr: " << r.err;
}

const std::string kZigzag = fs::absolute("config/autopilots/zigzag_20_20.xml").string();
const std::string kKvlcc2 = fs::absolute("config/ships/kvlcc2").string();
}  // namespace

TEST(BadInputs, MisspeltEnvironmentFieldIsNamed) {
  Scratch d("env");
  const auto f = d.write("s.xml", scenario_xml(kKvlcc2, kZigzag,
                                               "<environment><coeff name=\"depht\" unit=\"m\" "
                                               "value=\"25\"/></environment>"));
  const Result r = run_cli("run " + f.string() + " --out " + (d.dir / "o").string());
  expect_error(r, 2, "s.xml:1");
  expect_error(r, 2, "unknown field 'depht' in <environment> (did you mean 'depth'?)");
  EXPECT_FALSE(fs::exists(d.dir / "o" / "summary.json"));
}

TEST(BadInputs, MisspeltShipFieldsAreNamed) {
  Scratch d("ship");
  const struct {
    std::string from, to, message;
  } cases[] = {
      {"name=\"kzz\"", "name=\"kzzz\"",
       "unknown field 'kzzz' in <particulars> (did you mean 'kzz'?)"},
      {"name=\"volume\"", "name=\"displacment\"",
       "missing required field 'volume' in <particulars>"},
      {"name=\"max_angle\"", "name=\"maxangle\"", "(did you mean 'max_angle'?)"},
      {"<particulars>", "<particulars><coeff name=\"maxangle\" value=\"1\"/>",
       "unknown field 'maxangle' in <particulars>"},
      {"<ship ", "<vessel ", "wrong root element <vessel>: expected <ship>"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.to);
    const fs::path ship = edited_ship(d, "kvlcc2_mmg", c.from, c.to);
    if (c.from == "<ship ") {
      std::string s = slurp(ship / "ship.xml");
      s.replace(s.rfind("</ship>"), 7, "</vessel>");
      std::ofstream(ship / "ship.xml") << s;
    }
    const Result r =
        run_cli("zigzag --ship " + ship.string() +
                " --speed-kn 10 --rudder 20 --heading 20 --out " + (d.dir / "o").string());
    expect_error(r, 2, c.message);
    expect_error(r, 2, "ship.xml:");
    fs::remove_all(ship);
  }
}

TEST(BadInputs, MisspeltAutopilotFieldsAreNamedAlsoByCheckAutopilot) {
  Scratch d("ap");
  const std::string src = "config/autopilots/l7_course_fuzzy_pid.xml";
  const std::string l7 = fs::absolute("config/ships/kvlcc2_l7").string();
  ASSERT_TRUE(fs::exists(src));
  for (const auto& [from, to, msg] : {std::tuple<std::string, std::string, std::string>{
                                          "name=\"Strategy\"", "name=\"Stratgy\"",
                                          "'Stratgy' in <autopilot> (did you mean 'Strategy'?)"},
                                      {"name=\"COURSECONTROL_P\"", "name=\"COURSECONTROL_PP\"",
                                       "(did you mean 'COURSECONTROL_P'?)"}}) {
    SCOPED_TRACE(to);
    const auto ap = d.write("ap.xml", edited(src, from, to));
    const auto sc = d.write("s.xml", scenario_xml(l7, ap.string(), "", "2.0"));
    expect_error(run_cli("run " + sc.string() + " --out " + (d.dir / "o").string()), 2, msg);
    expect_error(run_cli("check-autopilot " + ap.string() + " --ship " + l7), 2, msg);
  }
}

TEST(BadInputs, WrongRootElementsAreNamed) {
  Scratch d("root");
  const auto sc = d.write("s.xml", "<scnario/>");
  expect_error(run_cli("run " + sc.string() + " --out " + (d.dir / "o").string()), 2,
               "wrong root element <scnario>: expected <scenario> (did you mean 'scenario'?)");
  const auto ap = d.write("ap.xml",
                          "<scenario><coeff name=\"type_auto\" type=\"string\" "
                          "value=\"ZIGZAG\"/></scenario>");
  const auto s2 = d.write("s2.xml", scenario_xml(kKvlcc2, ap.string(), ""));
  expect_error(run_cli("run " + s2.string() + " --out " + (d.dir / "o").string()), 2,
               "wrong root element <scenario>: expected <autopilot>");
}

TEST(BadInputs, BatchUkcOnACanalIsAnErrorAndTheOtherCasesRun) {
  Scratch d("batch");
  const Result r = run_cli(
      "batch config/scenarios/panama_canal.xml config/scenarios/default.xml "
      "missing.xml --ukc 20 --jobs 2 --out " +
      (d.dir / "b").string());
  EXPECT_EQ(r.rc, 4) << r.err;  // some cases failed
  const std::string csv = slurp(d.dir / "b" / "batch.csv");
  EXPECT_NE(csv.find("panama_canal_ukc20,failed"), std::string::npos) << csv;
  EXPECT_NE(csv.find("cannot apply"), std::string::npos) << csv;
  EXPECT_NE(csv.find("missing_ukc20,failed"), std::string::npos) << csv;
  EXPECT_NE(csv.find("_ukc20,ok"), std::string::npos) << csv;  // the default zigzag ran
  EXPECT_FALSE(fs::exists(d.dir / "b" / "panama_canal_ukc20"));
}

TEST(BadInputs, StepsBeyondTheBoundsAreRefused) {
  Scratch d("dt");
  const std::string base =
      "zigzag --ship config/ships/kvlcc2 --speed-kn 15.5 --rudder 20 "
      "--heading 20 --out " +
      (d.dir / "o").string();
  expect_error(run_cli(base + " --dt 100 --output-period 100"), 2, "RK4 stability bound");
  expect_error(run_cli(base + " --dt 1e-9 --output-period 1e-9"), 2, "more than the bound");
  expect_error(run_cli(base + " --duration 1e9"), 2, "more than the bound");
  EXPECT_FALSE(fs::exists(d.dir / "o" / "summary.json"));
}

TEST(BadInputs, ADivergingRunExitsNonZeroNamesTheTermAndHasNoKpis) {
  Scratch d("div");
  // One hull table cell of 1e300: the state goes non-finite within a few steps.
  const fs::path ship = d.dir / "kvlcc2";
  fs::create_directories(ship);
  for (const auto& e : fs::directory_iterator("config/ships/kvlcc2"))
    fs::copy_file(e.path(), ship / e.path().filename());
  std::string hull = slurp(ship / "hull.xml");
  // N_beta at beta = 10 deg: the straight approach is unaffected, the zigzag's drift reaches it.
  const auto at = hull.find("<row>10;", hull.find("name=\"N_beta\""));
  ASSERT_NE(at, std::string::npos);
  hull.replace(at, hull.find(';', at + 8) - at, "<row>10; 1e300");
  std::ofstream(ship / "hull.xml") << hull;
  const Result r =
      run_cli("zigzag --ship " + ship.string() +
              " --speed-kn 15.5 --rudder 20 --heading 20 --json --out " + (d.dir / "o").string());
  expect_error(r, 4, "became non-finite");
  expect_error(r, 4, "force term 'hull'");
  const auto j = nlohmann::json::parse(slurp(d.dir / "o" / "summary.json"));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_TRUE(j["kpis"].empty());
  EXPECT_FALSE(j.contains("first_overshoot_deg"));
}

TEST(BadInputs, ValuesOutsideWhatTheModelCoversAreRefused) {
  Scratch d("range");
  const std::string o = " --out " + (d.dir / "o").string();
  const std::string zz = "zigzag --ship config/ships/kvlcc2 --rudder 20 --heading 20";
  expect_error(run_cli(zz + " --speed-kn 15.5 --ukc 10" + o), 2,
               "shallower than the ship's tables");
  expect_error(run_cli(zz + " --speed-kn 15.5 --rps 5" + o), 2, "above the ship's max_rps");
  expect_error(run_cli(zz + " --speed-kn 0" + o), 2, "needs headway");
  expect_error(run_cli(zz + " --speed-kn 15.5 --initial-heading 1e20" + o), 2, "is not an angle");
  const auto sc = d.write(
      "s.xml", scenario_xml(kKvlcc2, kZigzag, "<coeff name=\"x0\" unit=\"m\" value=\"1e60\"/>"));
  expect_error(run_cli("run " + sc.string() + o), 2, "beyond any waterway");
  EXPECT_FALSE(fs::exists(d.dir / "o" / "summary.json"));
}

TEST(BadInputs, StartingAgroundIsAnError) {
  Scratch d("aground");
  // A 10 m deep grid under a 20.8 m draft (the MMG ship: it has no depth tables to refuse it).
  d.write("g.asc",
          "ncols 3\nnrows 3\nxllcorner -1000\nyllcorner -1000\ncellsize 1000\n"
          "10 10 10\n10 10 10\n10 10 10\n");
  const auto sc =
      d.write("s.xml", scenario_xml(fs::absolute("config/ships/kvlcc2_mmg").string(), kZigzag,
                                    "<environment><bathymetry type=\"grid\" "
                                    "file=\"g.asc\"/></environment>"));
  expect_error(run_cli("run " + sc.string() + " --out " + (d.dir / "o").string()), 2,
               "the run starts with grounding");
}

TEST(BadInputs, LeavingAGridIsOutsideDomainNotGrounding) {
  Scratch d("grid");
  // 30 m deep, 1.5 km north-south and 10.5 km east-west around the start: the zigzag leaves it
  // through its northern edge.
  std::string asc = "ncols 21\nnrows 3\nxllcorner -5250\nyllcorner -750\ncellsize 500\n";
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 21; ++j) asc += "30 ";
    asc += "\n";
  }
  d.write("g.asc", asc);
  const auto sc = d.write("s.xml", scenario_xml(kKvlcc2, kZigzag,
                                                "<environment><bathymetry type=\"grid\" "
                                                "file=\"g.asc\"/></environment>"));
  const Result r = run_cli("run " + sc.string() + " --json --out " + (d.dir / "o").string());
  EXPECT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["end_reason"], "outside domain");
  for (const auto& e : j["events"]) EXPECT_NE(e["kind"], "grounding") << e.dump();
}

// Controllable-pitch propellers (thesis 10.2.2.2; docs/tabular_model.md): the toeren cell of a
// CPP is a telegraph position of the ship, a CPP ship needs its telegraph pitches, and rate
// orders it cannot follow are refused; nothing runs.
TEST(BadInputs, ControllablePitchCasesAreNamed) {
  Scratch d("cpp");
  const std::string ship_xml =
      edited("tests/data/kvlcc2_cpp/ship.xml", "file=\"../../../config/ships/kvlcc2/hull.xml\"",
             "file=\"" + fs::absolute("config/ships/kvlcc2/hull.xml").string() + "\"");
  d.write("cpp/ship.xml", ship_xml);
  const std::string ship = (d.dir / "cpp").string();
  const std::string course = R"(<autopilot>
<coeff name="type_auto" type="string" value="COURSECONTROL"/>
<coeff name="Heading" unit="deg" value="0"/>
<coeff name="AANTAL_THRUSTERS" type="integer" value="1"/>
<col name="toeren" type="real" unit="omw/s"/>
<row>1; CELL ; 0</row>
<coeff name="ControllerType" type="integer" value="0"/>
<coeff name="COURSECONTROL_P" value="3"/><coeff name="COURSECONTROL_I" value="0"/>
<coeff name="COURSECONTROL_D" value="30"/>
</autopilot>)";
  auto run = [&](const std::string& cell, const std::string& ship_dir, const std::string& extra) {
    std::string ap = course;
    ap.replace(ap.find("CELL"), 4, cell);
    const auto a = d.write("ap.xml", ap);
    const auto s = d.write("s.xml", scenario_xml(ship_dir, a.string(), extra, "10"));
    return run_cli("run " + s.string() + " --out " + (d.dir / "o").string());
  };
  EXPECT_EQ(run("2", ship, "<coeff name=\"duration\" unit=\"s\" value=\"20\"/>").rc, 0);
  fs::remove_all(d.dir / "o");
  // A position the ship does not have, and a rate where a position belongs.
  expect_error(run("7", ship, ""), 2,
               "ap.xml:6: table row 1, column 'toeren': telegraph position 7 is not in the "
               "ship's telegraph table");
  expect_error(run("7", ship, ""), 2, "positions are 1 (P/D 0.721), 2 (P/D 0.55)");
  expect_error(run("1.0373", ship, ""), 2, "telegraph position 1.037300 is not a whole number");
  // An approach rate on a CPP ship.
  expect_error(run("2", ship, "<coeff name=\"rps\" value=\"1.2\"/>"), 2,
               "controllable-pitch at their constant shaft rate");
  // A CPP ship without its telegraph pitches.
  std::string no_engine = ship_xml;
  no_engine.erase(no_engine.find("<engine>"),
                  no_engine.find("</engine>") + 9 - no_engine.find("<engine>"));
  d.write("noengine/ship.xml", no_engine);
  expect_error(run("2", (d.dir / "noengine").string(), ""), 2,
               "has pitch_control cpp: the ship needs an <engine> telegraph table with a "
               "pitch_ratio column");
  // pitch_control misspelt, and a CPP field on a fixed-pitch propeller.
  d.write("typo/ship.xml",
          edited("tests/data/kvlcc2_cpp/ship.xml", "value=\"cpp\"", "value=\"cpq\""));
  expect_error(run("2", (d.dir / "typo").string(), ""), 2,
               "pitch_control must be 'fixed' or 'cpp' (controllable pitch), found 'cpq' (did you "
               "mean 'cpp'?)");
  d.write("forgot/ship.xml",
          edited("tests/data/kvlcc2_cpp/ship.xml",
                 "<coeff name=\"pitch_control\" type=\"string\" value=\"cpp\"/>", ""));
  expect_error(run("2", (d.dir / "forgot").string(), ""), 2,
               "shaft_rps is a field of a controllable-pitch propeller: add <coeff "
               "name=\"pitch_control\"");
  EXPECT_FALSE(fs::exists(d.dir / "o"));
}
