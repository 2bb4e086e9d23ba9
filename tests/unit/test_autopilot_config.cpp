// The autopilot file reader (thesis appendix 10.2): every XML fragment printed in the appendix
// parses, and every bad input gives an InputError naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ftsim/autopilot/io/autopilot_config.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/pilotfile/pilot_registry.hpp"

using namespace ftsim;
using namespace ftsim::autopilot;

namespace {

// ---- Fragments copied from thesis appendix 10.2 (text extraction; line breaks as printed) ----

// 10.2.2.1
const char* kCourseType = R"(<coeff name="type_auto" unit="-" type="string" value="COURSECONTROL"
comment="Kies het type autopilot"></coeff>
<coeff
name="Heading"
unit="deg"
type="real"
value="-10.0"
comment="gewenste koershoek"></coeff>)";
// (the extraction moved `type="real"` and `value="-10.0"` after the comment line; put back in
// the element: text-extraction damage, no content change)

const char* kTrackType = R"X(<coeff name="type_auto" unit="-" type="string" value="TRACKCONTROL"
comment="Kies het type autopilot"></coeff>
<coeff
name="vaarlengte"
unit="-"
type="real"
value="27300"
comment="Lengte van de vaart in tijdstappen van 0.1s of baanafstand
(VOLG_BAAN/TRACKCONTROL)"></coeff>)X";

// 10.2.2.2
const char* kThrusterCount = R"(<coeff name="AANTAL_THRUSTERS" unit="-" type="integer" value="2"
comment="aantal THRUSTERS"></coeff>)";
const char* kToerenCol = R"(<col name="toeren" type="real" unit="omw/s" comment="schroeftoerental in
omw/s of telegraafpositie bij CPP-propellers" />)";
const char* kToerenRows = R"(<row>1; 1.0373 ; 0</row>
<row>2; 1.0373 ; 0</row>)";
// The printed rows have three cells but only the `toeren` column is printed: the number and
// type columns are added around it (ftsim's names nr / type).
const std::string kThrusterTable = std::string(R"(<col name="nr" type="integer" unit="-"/>)") +
                                   kToerenCol + R"(<col name="type" type="integer" unit="-"/>)" +
                                   kToerenRows;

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

// 10.2.2.4
const char* kLookAhead = R"(<coeff name="cLookAhead" type="real" value="1.7" />)";
const char* kWaypointSelect = R"(<coeff name="WaypointSelect" type="real" value="0.5" />)";

// 10.2.2.5
const char* kController0 = R"(<coeff name="ControllerType" type="integer" value="0" />)";
const char* kStrategy0 = R"(<coeff name="Strategy" type="integer" value="0" />)";
const char* kTuning = R"(<coeff name="TuningParameter" type="real" value="0.6" />)";

// 10.2.3.1
const char* kPid = R"(<coeff name="COURSECONTROL_P" unit="-" type="real" value="3.6171"
comment="proportionele roeractie t.g.v. een afwijking t.o.v. de gewenste
koers"></coeff>
<coeff name="COURSECONTROL_I" unit="1/s" type="real" value="0.0303"
comment="roeractie t.g.v. een cumulatieve afwijking t.o.v. de gewenste koers 0.0079"></coeff>
<coeff name="COURSECONTROL_D" unit="s" type="real" value="30.0918"
comment="roeractie t.g.v. een afwijkende giersnelheid"></coeff>)";

// 10.2.3.2
const char* kController10 = R"(<coeff name="ControllerType" type="integer" value="10" />)";
const char* kAdaptivePid = R"(<coeff name="COURSECONTROL_P" unit="-" type="real" value="3.6375"
comment="proportionele roeractie t.g.v. een afwijking t.o.v. de gewenste
koers"></coeff>
<coeff name="COURSECONTROL_I" unit="1/s" type="real" value="0.0295"
comment="roeractie t.g.v. een cumulatieve afwijking t.o.v. de gewenste koers 0.0079"></coeff>
<coeff name="COURSECONTROL_D" unit="s" type="real" value="25.7020"
comment="roeractie t.g.v. een afwijkende giersnelheid"></coeff>)";

// 10.2.3.3
const char* kController30 = R"(<coeff name="ControllerType" type="integer" value="30" />)";
const char* kMembership = R"(<coeff name="FuzzyMembership" type="integer" value="1" />)";
const char* kMaxMain = R"(<coeff name="MaxMainError" type="real" value="0.157" />)";
const char* kMaxDerived = R"(<coeff name="MaxDerivedError" type="real" value="0.07" />)";

// 10.2.3.4
const char* kController20 = R"(<coeff name="ControllerType" type="integer" value="20" />)";
const char* kMaxP = R"(<coeff
name="MaxPvariation" type="real" value="0.1" />)";
const char* kMaxI = R"(<coeff
name="MaxIvariation" type="real" value="0.001" />)";
const char* kMaxD = R"(<coeff
name="MaxDvariation" type="real" value="1" />)";

// 10.2.4 (rows have a leading row number that the printed columns do not show: column `nr`
// added)
const char* kSpeedCols =
    R"(<col name="auto_positie" type="real" unit="m" comment="positie op m waarop
snelheid gewenst is" />
<col name="auto_snelheid" type="real" unit="m/s" comment="gewenste
snelheid in m/s op positie" />)";
const char* kSpeedRows = R"(<row>1; 2000 ; 4.2860</row>
<row>2; 4000 ; 4.2860</row>)";
const std::string kSpeedTable =
    std::string(R"(<col name="nr" type="integer" unit="-"/>)") + kSpeedCols + kSpeedRows;
const char* kSpeedControl = R"(<coeff name="SpeedControl" Type="integer" value="0" comment="0:
nee; 1: ja" />)";
const char* kSpeedControlOn = R"(<coeff name="SpeedControl" Type="integer" value="1" comment="0:
nee; 1: ja" />)";
const char* kSpeedGains = R"(<coeff name="Psnelheid" Type="real"
value="4.4719" />
<coeff name="Isnelheid" Type="real" value="0.5" />
<coeff name="Zelfpropulsie" Type="real"
value="4.4719" comment="waarde x rps = V in m/s" />
<coeff
name="Vtrigger" Type="real" value="0.05" />
<coeff name="Nlimiter" Type="real" value="1.1" />
<coeff name="Nlimiterlow" Type="real" value="0.9" />)";

io::XmlSection wrap(const std::string& body) {
  return io::parse_xml("<autopilot>\n" + body + "\n</autopilot>", "autopilot.xml");
}
AutopilotConfig read(const std::string& body) { return read_autopilot_config(wrap(body)); }

/// The InputError message of reading `body`, or "" if it reads fine.
std::string error_of(const std::string& body) {
  try {
    read(body);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kCourseBase = std::string(kCourseType) + kController0 + kPid;

}  // namespace

TEST(AutopilotConfig, EveryThesisFragmentParses) {
  const std::vector<std::string> frags = {
      kCourseType,   kTrackType,      kThrusterCount, kToerenCol,  kThrusterTable, kRudders,
      kLookAhead,    kWaypointSelect, kController0,   kStrategy0,  kTuning,        kPid,
      kController10, kAdaptivePid,    kController30,  kMembership, kMaxMain,       kMaxDerived,
      kController20, kMaxP,           kMaxI,          kMaxD,       kSpeedCols,     kSpeedTable,
      kSpeedControl, kSpeedGains};
  for (const auto& f : frags) EXPECT_NO_THROW(wrap(f)) << f;
}

TEST(AutopilotConfig, CourseControlFileFromTheThesisFragments) {
  const auto c = read(kCourseBase + kThrusterCount + kThrusterTable + kRudders + kStrategy0 +
                      kTuning + kSpeedTable + kSpeedControl + kSpeedGains);
  EXPECT_EQ(c.type_auto, "COURSECONTROL");
  ASSERT_TRUE(c.heading);
  EXPECT_NEAR(*c.heading, units::deg(-10.0), 1e-12);
  EXPECT_EQ(c.controller, ControllerCode::Pid);
  EXPECT_EQ(c.strategy, FilterCode::None);
  EXPECT_DOUBLE_EQ(c.kp, 3.6171);
  EXPECT_DOUBLE_EQ(c.ki, 0.0303);
  EXPECT_DOUBLE_EQ(c.kd, 30.0918);
  ASSERT_EQ(c.thrusters.size(), 2u);
  EXPECT_EQ(c.thrusters[1].nr, 2);
  EXPECT_DOUBLE_EQ(c.thrusters[0].rps, 1.0373);
  ASSERT_EQ(c.rudders.size(), 2u);
  EXPECT_EQ(c.rudders[0].status, 2);
  EXPECT_DOUBLE_EQ(c.rudders[0].delta, 0.0);
  EXPECT_DOUBLE_EQ(c.c_look_ahead, 1.5);  // default (thesis 10.2.2.4)
  EXPECT_DOUBLE_EQ(c.waypoint_select, 0.5);
  ASSERT_EQ(c.speed.table.size(), 2u);
  EXPECT_DOUBLE_EQ(c.speed.table[1].position, 4000.0);
  EXPECT_DOUBLE_EQ(c.speed.table[1].speed, 4.2860);
  EXPECT_FALSE(c.speed.enabled);
  EXPECT_FALSE(c.duration());
}

TEST(AutopilotConfig, TrackControlWithFuzzyPidAndSpeedControl) {
  const auto c = read(std::string(kTrackType) + kLookAhead + kWaypointSelect + kController20 +
                      kPid + kMembership + kMaxMain + kMaxDerived + kMaxP + kMaxI + kMaxD +
                      kSpeedTable + kSpeedControlOn + kSpeedGains);
  EXPECT_EQ(c.type_auto, "TRACKCONTROL");
  EXPECT_DOUBLE_EQ(*c.vaarlengte, 27300.0);
  EXPECT_TRUE(c.is_track_type());
  EXPECT_FALSE(c.duration());  // a distance for track types
  EXPECT_DOUBLE_EQ(c.c_look_ahead, 1.7);
  EXPECT_EQ(c.controller, ControllerCode::FuzzyPid);
  EXPECT_EQ(c.fuzzy.membership, Membership::Triangular);
  EXPECT_DOUBLE_EQ(c.fuzzy.max_main_error, 0.157);
  EXPECT_DOUBLE_EQ(c.fuzzy.max_derived_error, 0.07);
  EXPECT_DOUBLE_EQ(c.fuzzy.max_p_variation, 0.1);
  EXPECT_DOUBLE_EQ(c.fuzzy.max_i_variation, 0.001);
  EXPECT_DOUBLE_EQ(c.fuzzy.max_d_variation, 1.0);
  EXPECT_TRUE(c.speed.enabled);
  EXPECT_DOUBLE_EQ(c.speed.kp, 4.4719);
  EXPECT_DOUBLE_EQ(c.speed.ki, 0.5);
  EXPECT_DOUBLE_EQ(c.speed.alpha, 4.4719);
  EXPECT_DOUBLE_EQ(c.speed.trigger, 0.05);
  EXPECT_DOUBLE_EQ(c.speed.limiter_high, 1.1);
  EXPECT_DOUBLE_EQ(c.speed.limiter_low, 0.9);
}

TEST(AutopilotConfig, AdaptiveAndFuzzyControllersRead) {
  const auto a = read(std::string(kCourseType) + kController10 + kAdaptivePid);
  EXPECT_EQ(a.controller, ControllerCode::AdaptivePid);
  EXPECT_DOUBLE_EQ(a.kd, 25.7020);
  const auto f =
      read(std::string(kCourseType) + kController30 + kMembership + kMaxMain + kMaxDerived);
  EXPECT_EQ(f.controller, ControllerCode::Fuzzy);
  // A fuzzy controller needs no PID gains.
  EXPECT_DOUBLE_EQ(f.kp, 0.0);
}

TEST(AutopilotConfig, RudderAnglePositiveToPortBecomesNegativeInternally) {
  const auto c = read(kCourseBase + R"(<coeff name="AANTAL_ROEREN" type="integer" value="1"/>
    <col name="nr_roer" type="integer"/><col name="roerstand" unit="graden"/><col name="status" type="integer"/>
    <row>1; 5.0; 1</row>)");
  ASSERT_EQ(c.rudders.size(), 1u);
  EXPECT_NEAR(c.rudders[0].delta, units::deg(-5.0), 1e-12);  // 5 deg to port = -5 deg internal
  EXPECT_EQ(c.rudders[0].status, 1);
}

TEST(AutopilotConfig, SelfClosingOpenCloseAndTypeCaseAllAccepted) {
  const auto c = read(R"(<coeff name="type_auto" Type="string" value="coursecontrol"/>
    <!-- a comment -->
    <coeff name="Heading" unit="deg" TYPE="real" value="45"></coeff>
    <coeff name="ControllerType" type="integer" value="0"/>
    <coeff name="COURSECONTROL_P" value="1"/><coeff name="COURSECONTROL_I" value="0.01"/>
    <coeff name="COURSECONTROL_D" value="10"/>)");
  EXPECT_EQ(c.type_auto, "COURSECONTROL");
  EXPECT_NEAR(*c.heading, units::deg(45.0), 1e-12);
}

TEST(AutopilotConfig, BadInputsNameTheirField) {
  struct Case {
    std::string body, must_contain;
  };
  const std::string course = std::string(kCourseType);
  const std::vector<Case> cases = {
      {course + R"(<coeff name="ControllerType" type="integer" value="15"/>)" + kPid,
       "ControllerType"},
      {kCourseBase + R"(<coeff name="Strategy" type="integer" value="13"/>)", "Strategy"},
      {kCourseBase + R"(<coeff name="Strategy" type="integer" value="10"/>)", "TuningParameter"},
      {course + kController30 + R"(<coeff name="FuzzyMembership" type="integer" value="4"/>)" +
           kMaxMain + kMaxDerived,
       "FuzzyMembership"},
      {course + kController30 + kMembership + kMaxDerived, "MaxMainError"},
      {course + kController30 + kMembership + kMaxMain, "MaxDerivedError"},
      {course + kController20 + kPid + kMembership + kMaxMain + kMaxDerived + kMaxP + kMaxI,
       "MaxDvariation"},
      {R"(<coeff name="type_auto" type="string" value="COURSECONTROL"/>)" +
           std::string(kController0) + kPid,
       "Heading"},
      {R"(<coeff name="type_auto" type="string" value="TRACKCONTROL"/>)" +
           std::string(kController0) + kPid,
       "vaarlengte"},
      {course + kPid, "ControllerType"},
      {course + kController0 +
           R"(<coeff name="COURSECONTROL_P" value="1"/><coeff name="COURSECONTROL_I" value="1"/>)",
       "COURSECONTROL_D"},
      {course + R"(<coeff name="ControllerType" type="real" value="0"/>)" + kPid, "ControllerType"},
      {kCourseBase + R"(<coeff name="cLookAhead" type="real" value="-1"/>)", "cLookAhead"},
      {kCourseBase + R"(<coeff name="AANTAL_THRUSTERS" type="integer" value="3"/>)" +
           kThrusterTable,
       "AANTAL_THRUSTERS"},
      {kCourseBase + kThrusterTable, "AANTAL_THRUSTERS"},
      {kCourseBase + R"(<coeff name="AANTAL_ROEREN" type="integer" value="1"/>
         <col name="nr_roer" type="integer"/><col name="roerstand" unit="graden"/><col name="status" type="integer"/>
         <row>1; 0; 3</row>)",
       "status"},
      {kCourseBase + R"(<coeff name="AANTAL_ROEREN" type="integer" value="2"/>
         <col name="nr_roer" type="integer"/><col name="roerstand" unit="graden"/>
         <row>1; 0</row><row>1; 0</row>)",
       "nr_roer"},
      {kCourseBase + R"(<coeff name="AANTAL_ROEREN" type="integer" value="1"/>
         <col name="nr_roer" type="integer"/><col name="roerstand" unit="graden"/><col name="status" type="integer"/>
         <row>1; 0</row>)",
       "row has 2 cells"},
      {kCourseBase + R"(<coeff name="AANTAL_ROEREN" type="integer" value="1"/>
         <col name="roerstand" unit="m/s"/><row>1</row>)",
       "roerstand"},
      {kCourseBase + kSpeedTable + kSpeedControlOn, "Psnelheid"},
      {kCourseBase + kSpeedControlOn + kSpeedGains, "auto_positie"},
      {kCourseBase + R"(<coeff name="SpeedControl" type="integer" value="2"/>)", "SpeedControl"},
      {kCourseBase + R"(<col name="auto_positie" unit="m"/><col name="auto_snelheid" unit="m/s"/>
         <row>100; 2</row><row>50; 2</row>)",
       "auto_positie"},
      {kCourseBase + R"(<coeff name="Nlimiter" type="real" value="0.8"/>)" + kSpeedTable +
           kSpeedControlOn +
           R"(<coeff name="Psnelheid" value="1"/><coeff name="Isnelheid" value="0.1"/>
              <coeff name="Zelfpropulsie" value="4"/><coeff name="Vtrigger" value="0.01"/>
              <coeff name="Nlimiterlow" value="0.9"/>)",
       "Nlimiter"},
      {R"(<coeff name="type_auto" type="string" value="COURSECONTROL"/><coeff name="Heading" type="real" value="abc"/>)",
       "Heading"},
  };
  for (const auto& c : cases) {
    const std::string msg = error_of(c.body);
    EXPECT_NE(msg, "") << "no error for: " << c.body;
    EXPECT_NE(msg.find(c.must_contain), std::string::npos)
        << "message '" << msg << "' does not name '" << c.must_contain << "'";
    EXPECT_NE(msg.find("autopilot.xml"), std::string::npos) << msg;
  }
}

TEST(AutopilotConfig, ErrorsCarryTheLineOfTheField) {
  try {
    read(std::string(kCourseType) + "\n\n" +
         R"(<coeff name="ControllerType" type="integer" value="7"/>)");
    FAIL() << "no error";
  } catch (const InputError& e) {
    // line 1 <autopilot>, kCourseType on lines 2-9, a blank line 10, the field on line 11.
    EXPECT_EQ(e.where().line, 11) << e.what();
    EXPECT_NE(std::string(e.what()).find("ControllerType"), std::string::npos);
  }
}

TEST(AutopilotConfig, UnknownTypeAutoIsAnInputErrorOfTheRegistry) {
  const auto f = wrap(R"(<coeff name="type_auto" type="string" value="COURSECONTROLL"/>)");
  PilotContext ctx;
  try {
    make_pilot(f, ctx);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("type_auto"), std::string::npos) << m;
    EXPECT_NE(m.find("COURSECONTROLL"), std::string::npos) << m;
    EXPECT_NE(m.find("TRACKCONTROL"), std::string::npos) << m;  // lists the known types
  }
}

TEST(AutopilotConfig, RowsMustMatchTheShip) {
  const auto c = read(kCourseBase + kThrusterCount + kThrusterTable + kRudders);
  ShipModel ship;
  ship.particulars.name = "single screw";
  ship.rudders.push_back(RudderSpec{1, 0, 0, 0, 1, 1, units::deg(35), units::deg(2.3)});
  ship.propellers.push_back(PropellerSpec{1, PropellerKind::Main, 0, 0, 0, 1, 3, 0, true});
  try {
    check_against_ship(c, ship);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("AANTAL_THRUSTERS"), std::string::npos) << e.what();
  }
  ship.propellers.push_back(PropellerSpec{2, PropellerKind::Main, 0, 0, 0, 1, 3, 0, true});
  try {
    check_against_ship(c, ship);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("AANTAL_ROEREN"), std::string::npos) << e.what();
  }
  ship.rudders.push_back(RudderSpec{2, 0, 0, 0, 1, 1, units::deg(35), units::deg(2.3)});
  EXPECT_NO_THROW(check_against_ship(c, ship));
}

// 10.2.2.2 exactly as printed: one `toeren` column and rows of three cells (nr; toeren; type).
TEST(AutopilotConfig, ThrusterBlockAsPrintedIsRead) {
  const auto c =
      read(kCourseBase + kThrusterCount + std::string(kToerenCol) + kToerenRows + kRudders);
  ASSERT_EQ(c.thrusters.size(), 2u);
  EXPECT_EQ(c.thrusters[0].nr, 1);
  EXPECT_EQ(c.thrusters[1].nr, 2);
  EXPECT_DOUBLE_EQ(c.thrusters[1].rps, 1.0373);
  EXPECT_EQ(c.thrusters[1].kind, 0);
  EXPECT_TRUE(c.warnings.empty());
  // Any other table with rows longer than its header is still the parser's error (the printed
  // block shape is only accepted for the toeren and auto_positie/auto_snelheid blocks).
  const std::string e = error_of(kCourseBase + R"(<coeff name="AANTAL_ROEREN" value="1"/>
    <col name="roerstand" unit="graden"/><row>1; 0; 2</row>)");
  EXPECT_NE(e.find("row has 3 cells, table has 1 columns"), std::string::npos) << e;
  // A type code outside 0-4 is named.
  const std::string k = error_of(kCourseBase + kThrusterCount + std::string(kToerenCol) +
                                 "<row>1; 1.0; 7</row><row>2; 1.0; 0</row>");
  EXPECT_NE(k.find("thruster type code 7"), std::string::npos) << k;
}
