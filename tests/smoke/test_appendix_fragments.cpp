// Every autopilot fragment of thesis appendix 10.2, as printed, loads and runs in a scenario:
// the Q-Flex LNG carrier (2 propellers, 2 rudders, as the thesis's LNG model) follows the folding
// line (full scale) with the track taken from a Table 10.1 input list (ALG entry) and the
// autopilot file named on its untagged line. One run per controller fragment (10.2.3.1-10.2.3.4)
// and one with the speed-control block (10.2.4).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "ftsim/core/error.hpp"
#include "ftsim/scenario/run_plan.hpp"

namespace fs = std::filesystem;
using namespace ftsim;

namespace {

// ---- Fragments copied from thesis appendix 10.2 (text extraction; line breaks as printed) ----
const char* kTrackType = R"X(<coeff name="type_auto" unit="-" type="string" value="TRACKCONTROL"
comment="Kies het type autopilot"></coeff>
<coeff
name="vaarlengte"
unit="-"
type="real"
value="27300"
comment="Lengte van de vaart in tijdstappen van 0.1s of baanafstand
(VOLG_BAAN/TRACKCONTROL)"></coeff>)X";
// 10.2.2.2: the thruster block exactly as printed: ONE column, rows of three cells.
const char* kThrusters = R"(<coeff name="AANTAL_THRUSTERS" unit="-" type="integer" value="2"
comment="aantal THRUSTERS"></coeff>
<col name="toeren" type="real" unit="omw/s" comment="schroeftoerental in
omw/s of telegraafpositie bij CPP-propellers" />
<row>1; 1.0373 ; 0</row>
<row>2; 1.0373 ; 0</row>)";
// 10.2.2.3 (the extraction lost the leading '<' of the first element: restored)
const char* kRudders = R"(<coeff name="AANTAL_ROEREN" unit="-" type="integer" value="2"
comment="aantal ROEREN"></coeff>
<col name="nr_roer" type="integer" unit="-" lookup="exact" />
<col name="roerstand" type="real" unit="graden" comment="roerhoek,
positief naar BB" />
<col name="status" type="integer" unit="-" comment="Snelheid van
roeraanpassen 0: stuurmachine defect, 1: halve werking, 2: normale werking" />
<row>1; 0 ; 2</row>
<row>2; 0 ; 2</row>)";
// 10.2.2.4, 10.2.2.5
const char* kGuidance = R"(<coeff name="cLookAhead" type="real" value="1.7" />
<coeff name="WaypointSelect" type="real" value="0.5" />
<coeff name="Strategy" type="integer" value="0" />
<coeff name="TuningParameter" type="real" value="0.6" />)";
// 10.2.3.1 - 10.2.3.4
const char* kPid = R"(<coeff name="ControllerType" type="integer" value="0" />
<coeff name="COURSECONTROL_P" unit="-" type="real" value="3.6171"
comment="proportionele roeractie t.g.v. een afwijking t.o.v. de gewenste
koers"></coeff>
<coeff name="COURSECONTROL_I" unit="1/s" type="real" value="0.0303"
comment="roeractie t.g.v. een cumulatieve afwijking t.o.v. de gewenste koers 0.0079"></coeff>
<coeff name="COURSECONTROL_D" unit="s" type="real" value="30.0918"
comment="roeractie t.g.v. een afwijkende giersnelheid"></coeff>)";
const char* kAdaptivePid = R"(<coeff name="ControllerType" type="integer" value="10" />
<coeff name="COURSECONTROL_P" unit="-" type="real" value="3.6375"
comment="proportionele roeractie t.g.v. een afwijking t.o.v. de gewenste
koers"></coeff>
<coeff name="COURSECONTROL_I" unit="1/s" type="real" value="0.0295"
comment="roeractie t.g.v. een cumulatieve afwijking t.o.v. de gewenste koers 0.0079"></coeff>
<coeff name="COURSECONTROL_D" unit="s" type="real" value="25.7020"
comment="roeractie t.g.v. een afwijkende giersnelheid"></coeff>)";
const char* kFuzzy = R"(<coeff name="ControllerType" type="integer" value="30" />
<coeff name="FuzzyMembership" type="integer" value="1" />
<coeff name="MaxMainError" type="real" value="0.157" />
<coeff name="MaxDerivedError" type="real" value="0.07" />)";
const char* kFuzzyPidGains = R"(<coeff name="ControllerType" type="integer" value="20" />
<coeff name="FuzzyMembership" type="integer" value="1" />
<coeff name="MaxMainError" type="real" value="0.157" />
<coeff name="MaxDerivedError" type="real" value="0.07" />
<coeff
name="MaxPvariation" type="real" value="0.1" />
<coeff
name="MaxIvariation" type="real" value="0.001" />
<coeff
name="MaxDvariation" type="real" value="1" />)";
// 10.2.4: the speed table exactly as printed (two columns, rows of three cells) and the gains.
const char* kSpeed = R"(<col name="auto_positie" type="real" unit="m" comment="positie op m waarop
snelheid gewenst is" />
<col name="auto_snelheid" type="real" unit="m/s" comment="gewenste
snelheid in m/s op positie" />
<row>1; 2000 ; 4.2860</row>
<row>2; 4000 ; 4.2860</row>
<coeff name="SpeedControl" Type="integer" value="1" comment="0:
nee; 1: ja" />
<coeff name="Psnelheid" Type="real"
value="4.4719" />
<coeff name="Isnelheid" Type="real" value="0.5" />
<coeff name="Zelfpropulsie" Type="real"
value="4.4719" comment="waarde x rps = V in m/s" />
<coeff
name="Vtrigger" Type="real" value="0.05" />
<coeff name="Nlimiter" Type="real" value="1.1" />
<coeff name="Nlimiterlow" Type="real" value="0.9" />)";

fs::path temp_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("ftsim_appendix_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Writes autopilot.xml, list.txt (Table 10.1 layout) and scenario.xml; returns the scenario.
std::string write_case(const fs::path& d, const std::string& autopilot_body,
                       const std::string& list_extra = "") {
  std::ofstream(d / "autopilot.xml") << "<autopilot>\n" << autopilot_body << "\n</autopilot>\n";
  const fs::path root = fs::absolute(FTSIM_SOURCE_DIR);
  std::ofstream(d / "list.txt") << "Autopilot\n"
                                << (d / "autopilot.xml").string() << "\n"
                                << list_extra << "Initial configuration\nALG,"
                                << (root / "tracks/folding_line_full_scale.xml").string() << "\n";
  std::ofstream(d / "scenario.xml")
      << "<scenario name=\"appendix\">\n"
      << "  <coeff name=\"ship\" type=\"string\" value=\""
      << (root / "config/ships/qflex_lng").string() << "\"/>\n"
      << R"(  <coeff name="input_list" type="string" value="list.txt"/>
  <coeff name="speed" unit="kn" value="8"/>
  <coeff name="duration" unit="s" value="240"/>
  <environment><coeff name="depth" unit="m" value="14.4"/></environment>
</scenario>
)";
  return (d / "scenario.xml").string();
}

void runs(const std::string& name, const std::string& controller, bool speed = false) {
  const fs::path d = temp_dir(name);
  const std::string body = std::string(kTrackType) + kThrusters + kRudders + kGuidance +
                           controller + (speed ? kSpeed : "");
  const Scenario s = load_scenario(write_case(d, body));
  const RunOutput out = run_scenario(s);
  EXPECT_EQ(out.manoeuvre, "TRACKCONTROL");
  EXPECT_TRUE(out.result.failure.empty()) << out.result.failure;
  const auto& tr = out.result.trajectory;
  ASSERT_GT(tr.rows.size(), 100u);
  // Sailing along the folding line (north): x grows, the cross-track stays small at first.
  const auto x = tr.series("x");
  EXPECT_GT(x.back(), 500.0);
  fs::remove_all(d);
}

}  // namespace

TEST(AppendixFragments, PidTrackFromTheInputList) { runs("pid", kPid); }
TEST(AppendixFragments, AdaptivePidTrackFromTheInputList) { runs("apid", kAdaptivePid); }
TEST(AppendixFragments, FuzzyTrackFromTheInputList) { runs("fuzzy", kFuzzy); }
TEST(AppendixFragments, FuzzyPidTrackFromTheInputList) {
  runs("fpid", std::string(kFuzzyPidGains) +
                   R"(<coeff name="COURSECONTROL_P" type="real" value="3.6171"/>
<coeff name="COURSECONTROL_I" unit="1/s" type="real" value="0.0303"/>
<coeff name="COURSECONTROL_D" unit="s" type="real" value="30.0918"/>)");
}
TEST(AppendixFragments, SpeedControlBlockAsPrinted) { runs("speed", kPid, true); }

// Without ALG and without a track field the error names both; an FHR-format entry ftsim does not
// read is named with its line.
TEST(AppendixFragments, MissingTrackAndUnreadEntriesAreNamed) {
  const fs::path d = temp_dir("errors");
  const std::string body = std::string(kTrackType) + kThrusters + kRudders + kGuidance + kPid;
  std::ofstream(d / "autopilot.xml") << "<autopilot>\n" << body << "\n</autopilot>\n";
  std::ofstream(d / "list.txt") << "Autopilot\n" << (d / "autopilot.xml").string() << "\n";
  const std::string scen = (d / "scenario.xml").string();
  std::ofstream(scen) << "<scenario><coeff name=\"ship\" type=\"string\" value=\""
                      << fs::absolute(FTSIM_SOURCE_DIR).string() << "/config/ships/qflex_lng\"/>"
                      << R"(<coeff name="input_list" type="string" value="list.txt"/>
    <coeff name="speed" unit="kn" value="8"/><coeff name="duration" unit="s" value="10"/></scenario>)";
  try {
    run_scenario(load_scenario(scen));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("missing field 'track'"), std::string::npos) << m;
    EXPECT_NE(m.find("ALG"), std::string::npos) << m;
  }
  write_case(d, body, "Environment\nSNE,sne_98.inv\n");
  try {
    load_scenario(scen);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("SNE"), std::string::npos) << m;
    EXPECT_NE(m.find("list.txt:4"), std::string::npos) << m;
  }
  fs::remove_all(d);
}
