// Issue 24, the input side (docs/bad_inputs.md): size and nesting limits of the readers,
// plausibility at load, options that were dropped or misread, and exit 2 for every malformed
// option of every subcommand. Each case on the built ftsim binary as a user would meet it (and
// the readers' limits also through the library).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "../support/cli_runner.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/model/plausibility.hpp"
#include "ftsim/shipfile/ship_loader.hpp"

namespace fs = std::filesystem;
using ftsim::test::CliResult;
using ftsim::test::run_ftsim;
using ftsim::test::slurp_file;
using ftsim::test::TempDir;

namespace {

// The XML limits of io/xml_dialect.cpp (docs/bad_inputs.md).
constexpr int kXmlMaxDepth = 64;
constexpr std::uintmax_t kXmlMaxBytes = std::uintmax_t{64} << 20;
constexpr std::size_t kXmlMaxElements = 2'000'000;

void expect_error(const CliResult& r, int rc, const std::string& what) {
  EXPECT_EQ(r.rc, rc) << r.err << r.out;
  EXPECT_NE(r.err.find(what), std::string::npos) << "stderr: " << r.err;
}

std::string deep_xml(const std::string& root, int depth) {
  std::string s = "<" + root + ">";
  s.reserve(static_cast<std::size_t>(depth) * 8 + 64);
  for (int i = 0; i < depth; ++i) s += "<a>";
  for (int i = 0; i < depth; ++i) s += "</a>";
  return s + "</" + root + ">";
}

/// A copy of config/ships/<name> with the first `from` of ship.xml replaced by `to`.
fs::path edited_ship(const fs::path& dir, const std::string& name, const std::string& from,
                     const std::string& to) {
  const fs::path dst = dir / (name + "_edited");
  fs::remove_all(dst);
  fs::create_directories(dst);
  for (const auto& e : fs::directory_iterator("config/ships/" + name))
    if (e.is_regular_file()) fs::copy_file(e.path(), dst / e.path().filename());
  std::string s = slurp_file("config/ships/" + name + "/ship.xml");
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  std::ofstream(dst / "ship.xml") << s;
  return dst;
}

const std::string kKvlcc2 = fs::absolute("config/ships/kvlcc2").string();
const std::string kZigzag = fs::absolute("config/autopilots/zigzag_20_20.xml").string();

std::string scenario(const std::string& extra) {
  return "<scenario><coeff name=\"ship\" type=\"string\" value=\"" + kKvlcc2 +
         "\"/><coeff name=\"autopilot\" type=\"string\" value=\"" + kZigzag +
         "\"/><coeff name=\"speed\" unit=\"kn\" value=\"15.5\"/>" + extra + "</scenario>";
}

}  // namespace

// ---- 1. nesting and size limits ----

TEST(InputLimits, DeepNestingIsANamedErrorNotACrash) {
  // 100,000 nested elements crashed every reader (stack overflow in the tree conversion).
  try {
    (void)ftsim::io::parse_xml(deep_xml("ship", 100000), "deep.xml");
    ADD_FAILURE() << "no error";
  } catch (const ftsim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("element depth limit"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("deep.xml:1"), std::string::npos) << e.what();
  }
  // The limit itself: 63 levels below the root (64 in all) parse, 64 below it do not.
  EXPECT_NO_THROW((void)ftsim::io::parse_xml(deep_xml("x", kXmlMaxDepth - 1)));
  EXPECT_THROW((void)ftsim::io::parse_xml(deep_xml("x", kXmlMaxDepth)), ftsim::InputError);

  TempDir d("deep_nesting");
  fs::create_directories(d.path / "ship");
  std::ofstream(d.path / "ship" / "ship.xml") << deep_xml("ship", 100000);
  expect_error(run_ftsim("zigzag --ship " + (d.path / "ship").string() +
                         " --speed-kn 10 --rudder 20 --heading 20 --out " + d.str() + "/o"),
               2, "element depth limit");
  std::ofstream(d.path / "s.xml") << deep_xml("scenario", 100000);
  expect_error(run_ftsim("run " + d.str() + "/s.xml --out " + d.str() + "/o"), 2,
               "element depth limit");
  // An autopilot file and a track (XML) go through the same reader.
  std::ofstream(d.path / "ap.xml") << deep_xml("autopilot", 100000);
  expect_error(run_ftsim("check-autopilot " + d.str() + "/ap.xml --ship " + kKvlcc2), 2,
               "element depth limit");
  EXPECT_FALSE(fs::exists(d.path / "o"));
}

TEST(InputLimits, FileSizeAndElementCountLimits) {
  TempDir d("xml_size");
  const fs::path big = d.path / "big.xml";
  std::ofstream(big) << "<ship>";
  fs::resize_file(big, kXmlMaxBytes + 1);  // sparse: nothing is written
  try {
    (void)ftsim::io::load_xml(big.string());
    ADD_FAILURE() << "no error";
  } catch (const ftsim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("file size limit"), std::string::npos) << e.what();
  }
  fs::create_directories(d.path / "ship");
  fs::rename(big, d.path / "ship" / "ship.xml");
  expect_error(run_ftsim("turn --ship " + (d.path / "ship").string() + " --speed-kn 10 --out " +
                         d.str() + "/o"),
               2, "file size limit");
  // Two million and one sibling elements (8 MB of text) pass no depth limit but the count one.
  std::string many = "<ship>";
  for (std::size_t i = 0; i <= kXmlMaxElements; ++i) many += "<a/>";
  many += "</ship>";
  try {
    (void)ftsim::io::parse_xml(many, "many.xml");
    ADD_FAILURE() << "no error";
  } catch (const ftsim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("element count limit"), std::string::npos) << e.what();
  }
}

TEST(InputLimits, PlanMapSizeIsBounded) {
  // A map of more than 5e7 pixels (7,100 x 7,100 here) planned for minutes; now refused at once.
  TempDir d("big_map");
  const cv::Mat white(7100, 7100, CV_8U, cv::Scalar(255));
  ASSERT_TRUE(cv::imwrite((d.path / "map.png").string(), white));
  expect_error(run_ftsim("plan --map " + d.str() + "/map.png --resolution 1 --start 10,10 --goal " +
                         "7000,7000 --method fmm --out " + d.str() + "/o"),
               2, "map size limit");
  EXPECT_FALSE(fs::exists(d.path / "o"));
}

// ---- 2. plausibility at load ----

TEST(InputLimits, EveryShippedShipIsPlausible) {
  int n = 0;
  for (const char* root : {"config/ships", "tests/data"})
    for (const auto& e : fs::recursive_directory_iterator(root)) {
      if (e.path().filename() != "ship.xml") continue;
      SCOPED_TRACE(e.path().string());
      const auto ship = ftsim::load_ship(e.path().string());
      auto w = ftsim::implausible_values(*ship);
      // The Esso Osaka replay model accepts its rudder rate on purpose: it applies the recorded
      // angle, so its "gear" must not limit it (docs/replay.md); so does its fitted variant
      // (the same particulars). No other shipped ship accepts.
      if (e.path().parent_path().filename() == "esso_osaka_model" ||
          e.path().parent_path().filename() == "esso_osaka_fitted")
        std::erase_if(w, [](const std::string& s) { return s.find("max_rate") != s.npos; });
      EXPECT_TRUE(w.empty()) << w.front();
      ++n;
    }
  EXPECT_GE(n, 17);
}

TEST(InputLimits, ImplausibleShipsAreNamed) {
  TempDir d("implausible");
  const struct {
    std::string from, to, message;
  } cases[] = {
      {"name=\"kzz\" unit=\"m\" type=\"real\" value=\"80.0\"",
       "name=\"kzz\" unit=\"m\" type=\"real\" value=\"0\"", "yaw radius of gyration kzz / Lpp = 0"},
      {"name=\"kzz\" unit=\"m\" type=\"real\" value=\"80.0\"",
       "name=\"kzz\" unit=\"m\" type=\"real\" value=\"1000\"",
       "yaw radius of gyration kzz / Lpp = 3.125 is outside the plausible range (0.15, 0.4)"},
      {"name=\"KG\" unit=\"m\" type=\"real\" value=\"18.6\"",
       "name=\"KG\" unit=\"m\" type=\"real\" value=\"1000\"", "KG / B"},
      {"name=\"xG\" unit=\"m\" type=\"real\" value=\"11.2\"",
       "name=\"xG\" unit=\"m\" type=\"real\" value=\"1e6\"", "|xG| / Lpp"},
      {"name=\"Lpp\" unit=\"m\" type=\"real\" value=\"320.0\"",
       "name=\"Lpp\" unit=\"m\" type=\"real\" value=\"30\"",
       "block coefficient C_B = volume / (Lpp B T) = 8.637"},
      {"name=\"volume\" unit=\"m3\" type=\"real\" value=\"312600\"",
       "name=\"volume\" unit=\"m3\" type=\"real\" value=\"1e7\"", "block coefficient"},
      {"name=\"max_angle\" unit=\"deg\" type=\"real\" value=\"35.0\"",
       "name=\"max_angle\" unit=\"deg\" type=\"real\" value=\"400\"",
       "rudder 1 max_angle (deg) = 400"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.to);
    const fs::path ship = edited_ship(d.path, "kvlcc2_mmg", c.from, c.to);
    const CliResult r = run_ftsim("turn --ship " + ship.string() +
                                  " --speed-kn 10 --rudder 35 --out " + d.str() + "/o");
    expect_error(r, 2, c.message);
    expect_error(r, 2, "ship.xml:");  // file:line of the field
    expect_error(r, 2, "accept_implausible");
    EXPECT_FALSE(fs::exists(d.path / "o"));
  }
  // The Python package loads through the same loader (ftsim.Ship.load = load_ship).
  const fs::path ship = edited_ship(d.path, "kvlcc2_mmg", "value=\"80.0\"", "value=\"0\"");
  EXPECT_THROW(ftsim::load_ship(ship.string()), ftsim::InputError);
}

TEST(InputLimits, AcceptedImplausibleValueRunsWithAWarning) {
  TempDir d("accepted");
  const fs::path ship = edited_ship(
      d.path, "kvlcc2_mmg", "<particulars>",
      "<particulars><coeff name=\"accept_implausible\" type=\"string\" value=\"kzz\"/>");
  std::string s = slurp_file(ship / "ship.xml");
  s.replace(s.find("value=\"80.0\" comment=\"[YY15] k_zz"), 12, "value=\"140\" ");
  std::ofstream(ship / "ship.xml") << s;
  const CliResult r = run_ftsim("step --ship " + ship.string() +
                                " --speed-kn 10 --rudder 10 --duration 30 --out " + d.str() + "/o");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp_file(d.path / "o" / "summary.json"));
  ASSERT_EQ(j["warnings"].size(), 1u) << j["warnings"].dump();
  EXPECT_NE(j["warnings"][0].get<std::string>().find("kzz / Lpp = 0.4375"), std::string::npos)
      << j["warnings"][0];
  // A misspelt check name is itself an error.
  s.replace(s.find("value=\"kzz\""), 11, "value=\"kz\"");
  std::ofstream(ship / "ship.xml") << s;
  expect_error(
      run_ftsim("step --ship " + ship.string() + " --speed-kn 10 --out " + d.str() + "/o2"), 2,
      "accept_implausible: unknown check 'kz' (did you mean 'kzz'?)");
}

TEST(InputLimits, CurrentAndWindBeyondTheModel) {
  TempDir d("env_plausible");
  std::ofstream(d.path / "c.xml") << scenario(
      "<environment><coeff name=\"current_speed\" unit=\"m/s\" value=\"50\"/></environment>");
  expect_error(run_ftsim("run " + d.str() + "/c.xml --out " + d.str() + "/o"), 2,
               "current speed 50.000000 m/s is beyond any waterway's (at most 8 m/s");
  std::ofstream(d.path / "k.xml") << scenario(
      "<environment><coeff name=\"current_speed\" unit=\"kn\" value=\"100\"/></environment>");
  expect_error(run_ftsim("run " + d.str() + "/k.xml --out " + d.str() + "/o"), 2, "k.xml:1");
  // No shipped ship has a wind component: the wind was dropped without a word.
  std::ofstream(d.path / "w.xml") << scenario(
      "<environment><coeff name=\"wind_speed\" unit=\"m/s\" value=\"10\"/></environment>");
  expect_error(run_ftsim("run " + d.str() + "/w.xml --out " + d.str() + "/o"), 2,
               "has no wind component: the wind would have no effect");
  std::ofstream(d.path / "w2.xml") << scenario(
      "<environment><coeff name=\"wind_speed\" unit=\"m/s\" value=\"500\"/></environment>");
  expect_error(run_ftsim("run " + d.str() + "/w2.xml --out " + d.str() + "/o"), 2,
               "wind_speed 500.000000 m/s is beyond any manoeuvring condition");
  EXPECT_FALSE(fs::exists(d.path / "o"));
}

TEST(InputLimits, ImoCriteriaOnlyForAForwardApproach) {
  TempDir d("imo_astern");
  const CliResult r =
      run_ftsim("zigzag --ship " + kKvlcc2 +
                " --speed-kn 15.5 --rudder 20 --heading 20 --rps -1 --out " + d.str() + "/o");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp_file(d.path / "o" / "summary.json"));
  EXPECT_TRUE(j["imo_criteria"].empty()) << j["imo_criteria"].dump();
  bool warned = false;
  for (const auto& w : j["warnings"])
    warned =
        warned || w.get<std::string>().find("not a steady forward approach") != std::string::npos;
  EXPECT_TRUE(warned) << j["warnings"].dump();
}

TEST(InputLimits, ManoeuvreOptionsAgainstEachOther) {
  TempDir d("stop_options");
  expect_error(run_ftsim("stop --ship " + kKvlcc2 + " --speed-kn 10 --end-speed 1e6 --out " +
                         d.str() + "/o"),
               2, "is not below the approach speed");
  // A stop order above the approach rate (2.4 of max_rps 2.5 at 5 kn) never slows down.
  expect_error(
      run_ftsim("stop --ship " + kKvlcc2 + " --speed-kn 5 --rps 2.4 --out " + d.str() + "/o"), 2,
      "not below the approach rate");
  EXPECT_FALSE(fs::exists(d.path / "o"));
}

// ---- 3. options dropped or misread ----

TEST(InputLimits, OptionsThatWereDroppedOrMisread) {
  TempDir d("options");
  // (the options are checked before the mesh file is opened)
  expect_error(run_ftsim("mesh none.nc --origin-lat nan --origin-lon 4"), 2, "--origin-lat");
  expect_error(run_ftsim("mesh none.nc --origin-lat nan --origin-lon 4"), 2, "not a finite number");
  expect_error(run_ftsim("mesh none.nc --origin-lat 51"), 2, "--origin-lat requires --origin-lon");
  expect_error(run_ftsim("mesh none.nc --origin-lon 4"), 2, "--origin-lon requires --origin-lat");
  expect_error(run_ftsim("mesh none.nc --origin-lat 100 --origin-lon 4"), 2, "--origin-lat");
  for (const char* v : {"-5", "nan"}) {
    SCOPED_TRACE(v);
    expect_error(run_ftsim("study config/studies/western_scheldt_tidal.xml --out " + d.str() +
                           "/o --ukc-min " + v),
                 2, "--ukc-min");
  }
  std::ofstream(d.path / "m.csv") << "name,mTEI,MTE,mRI,mRTV,mHEI\na,1,2,3,4,5\nb,2,3,4,5,6\n";
  expect_error(run_ftsim("evaluate --metrics " + d.str() + "/m.csv --weights 0 0 0 0 0"), 2,
               "--weights are all 0");
  const CliResult p = run_ftsim("regression --predict 1000");
  expect_error(p, 2, "--predict 1000");
  EXPECT_EQ(p.out.find("nan"), std::string::npos) << p.out;
  // Start and goal 4 cm apart on a 0.2 m map: a one-waypoint "track".
  expect_error(run_ftsim("plan --map config/maps/towing_tank.png --resolution 0.2 --start 4.5,4.5 "
                         "--goal 4.54,4.5 --method fmm --out " +
                         d.str() + "/o"),
               2, "less than one cell of 0.2");
  EXPECT_FALSE(fs::exists(d.path / "o"));
}

// ---- 4. exit codes ----

TEST(InputLimits, UnreachableSpeedIsAnInputError) {
  TempDir d("unreachable");
  expect_error(run_ftsim("zigzag --ship " + kKvlcc2 +
                         " --speed-kn 40 --rudder 20 --heading 20 --out " + d.str() + "/o"),
               2, "cannot be reached");
}

namespace {
/// The subcommands `ftsim --help` lists.
std::vector<std::string> subcommands() {
  const CliResult r = run_ftsim("--help");
  std::vector<std::string> out;
  std::istringstream in(r.out);
  std::string line;
  bool in_list = false;
  while (std::getline(in, line)) {
    if (line.rfind("Subcommands:", 0) == 0) {
      in_list = true;
      continue;
    }
    if (!in_list) continue;
    std::smatch m;
    if (std::regex_match(line, m, std::regex(R"(\s+([a-z][a-z0-9-]*)\b.*)"))) out.push_back(m[1]);
  }
  return out;
}

struct OptionInfo {
  std::string name, type;  // "--speed-kn", "FLOAT"
};

/// The options (long name and value type) of `ftsim SUB --help`.
std::vector<OptionInfo> options_of(const std::string& sub) {
  const CliResult r = run_ftsim(sub + " --help");
  std::vector<OptionInfo> out;
  std::istringstream in(r.out);
  std::string line;
  const std::regex opt(R"(\s+(-[A-Za-z0-9,-]+)\s+(\[?[A-Z]+)\b.*)");
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_match(line, m, opt)) continue;
    std::string names = m[1], type = m[2];
    if (!type.empty() && type[0] == '[') type.erase(0, 1);
    std::string longest;
    std::stringstream ss(names);
    std::string n;
    while (std::getline(ss, n, ','))
      if (n.rfind("--", 0) == 0) longest = n;
    if (!longest.empty()) out.push_back({longest, type});
  }
  return out;
}
}  // namespace

TEST(InputLimits, EverySubcommandRejectsMalformedOptionsWithExit2) {
  // The options come from each subcommand's --help, so a new option is covered by itself.
  const auto subs = subcommands();
  ASSERT_GE(subs.size(), 20u);
  int numeric = 0;
  for (const auto& sub : subs) {
    SCOPED_TRACE(sub);
    // A misspelt option: exit 2 (CLI11's own code was 109), the option named.
    expect_error(run_ftsim(sub + " --no-such-option 1"), 2, "--no-such-option");
    for (const auto& o : options_of(sub)) {
      if (o.type != "FLOAT" && o.type != "INT" && o.type != "UINT") continue;
      SCOPED_TRACE(o.name);
      ++numeric;
      expect_error(run_ftsim(sub + " " + o.name + " not-a-number"), 2, o.name);
      if (o.type == "FLOAT") expect_error(run_ftsim(sub + " " + o.name + " nan"), 2, o.name);
    }
  }
  EXPECT_GE(numeric, 40);
  // inf as well as nan (once: the same check on every FLOAT option).
  expect_error(run_ftsim("zigzag --speed-kn=-inf"), 2, "--speed-kn: value '-inf' is not a finite");
  expect_error(run_ftsim("plan --resolution inf"), 2, "--resolution: value 'inf' is not a finite");
  // --help itself still exits 0.
  EXPECT_EQ(run_ftsim("zigzag --help").rc, 0);
}
