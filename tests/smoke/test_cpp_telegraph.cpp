// A ship with a controllable-pitch propeller (tests/data/kvlcc2_cpp: the shipped tabular KVLCC2
// with a CPP at a constant 96 rpm) runs the thesis's thruster block (10.2.2.2, one `toeren`
// column, rows "nr; toeren; type" as printed) whose cell is a telegraph position: the pitch of
// that position is applied (the trajectory's pitch_ratio1 column), the shaft rate stays, and
// the steady speed the ship settles at increases with the pitch of the position.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ftsim/core/units.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/scenario/run_plan.hpp"
#include "ftsim/scenario/scenario_reader.hpp"

using namespace ftsim;

namespace {

const std::string kShip = std::string(FTSIM_SOURCE_DIR) + "/tests/data/kvlcc2_cpp";

std::string course_control(int position) {
  return R"(<autopilot>
<coeff name="type_auto" unit="-" type="string" value="COURSECONTROL"
comment="Kies het type autopilot"></coeff>
<coeff name="Heading" unit="deg" type="real" value="0" comment="gewenste koershoek"></coeff>
<coeff name="vaarlengte" unit="-" type="real" value="25000"/>
<coeff name="AANTAL_THRUSTERS" unit="-" type="integer" value="1"
comment="aantal THRUSTERS"></coeff>
<col name="toeren" type="real" unit="omw/s" comment="schroeftoerental in
omw/s of telegraafpositie bij CPP-propellers" />
<row>1; )" +
         std::to_string(position) +
         R"( ; 0</row>
<coeff name="ControllerType" type="integer" value="0" />
<coeff name="COURSECONTROL_P" unit="-" type="real" value="3.6171"/>
<coeff name="COURSECONTROL_I" unit="1/s" type="real" value="0.0"/>
<coeff name="COURSECONTROL_D" unit="s" type="real" value="30.0918"/>
</autopilot>)";
}

struct Steady {
  double speed_kn, last_change_kn, pitch, rpm;
};

Steady run_position(int position) {
  Scenario s;
  s.ship = kShip;
  s.pilot = read_autopilot(io::parse_xml(course_control(position), "cpp_autopilot.xml"), ".");
  s.speed = units::kn(12.0);
  s.output_period = 10.0;
  const RunOutput out = run_scenario(s);
  EXPECT_TRUE(out.result.failure.empty()) << out.result.failure;
  EXPECT_EQ(out.result.end_reason, "vaarlengte reached");
  EXPECT_TRUE(out.summary.contains("pitch_ratio"));
  const auto& tr = out.result.trajectory;
  const auto v = tr.series("speed");
  const std::size_t n = v.size();
  EXPECT_GT(n, 200u);
  return {v.back(), std::abs(v[n - 1] - v[n - 11]), tr.series("pitch_ratio1").back(),
          tr.series("n1").back()};
}

}  // namespace

TEST(CppTelegraph, SteadySpeedIncreasesWithThePitchOfThePosition) {
  const double pitch[4] = {0.721, 0.55, 0.40, 0.30};  // positions 1..4 of the test ship
  double previous = 1e9;
  for (int pos = 1; pos <= 4; ++pos) {
    SCOPED_TRACE("telegraph position " + std::to_string(pos));
    const Steady st = run_position(pos);
    EXPECT_EQ(st.pitch, pitch[pos - 1]);
    EXPECT_NEAR(st.rpm, 96.0, 1e-9);
    EXPECT_LT(st.last_change_kn, 0.01);  // settled: < 0.01 kn over the last 100 s
    EXPECT_LT(st.speed_kn, previous - 0.5);
    previous = st.speed_kn;
  }
}

// ACCELERATION with a telegraph position (toeren rows of a manoeuvre file) ends at the steady
// speed; a position the ship does not have is named with the valid ones.
TEST(CppTelegraph, AccelerationToAPositionAndAnUnknownPosition) {
  Scenario s;
  s.ship = kShip;
  s.pilot = read_autopilot(io::parse_xml(R"(<autopilot>
    <coeff name="type_auto" type="string" value="ACCELERATION"/>
    <col name="nr"/><col name="toeren" unit="omw/s"/><row>1; 1</row></autopilot>)",
                                         "acc.xml"),
                           ".");
  s.speed = units::kn(10.0);
  const RunOutput out = run_scenario(s);
  EXPECT_NE(out.result.end_reason.find("steady speed reached"), std::string::npos)
      << out.result.end_reason;
  EXPECT_EQ(out.result.final_actuators.pitch[0], 0.721);
  EXPECT_GT(out.result.trajectory.series("speed").back(), 13.5);
  s.pilot = read_autopilot(io::parse_xml(course_control(9), "cpp_autopilot.xml"), ".");
  try {
    run_scenario(s);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cpp_autopilot.xml:10: table row 1, column 'toeren': telegraph position 9 "
                     "is not in the ship's telegraph table"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("6 (P/D -0.45)"), std::string::npos) << m;
  }
}
