// The full 6-DOF tabular model (issue 15) leaves the shipped ships' results unchanged: zigzags
// of every shipped ship family give the KPIs and end positions recorded with ftsim before the
// change (commit 35a61c3, `ftsim run --json`, recorded 2026-12-17), within 0.5 % (the shipped
// ship files give t_R, so X_R keeps its MMG factor; none has the new terms). The calibrated
// config/ships/qflex_lng is not in the list since its recalibration on every recorded case
// (issue 15 item 3: new factors and speed factor tables, so its results changed on purpose); the
// LNG family is here through qflex_lng_base, whose tables did not change.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ftsim/core/units.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/scenario/run_plan.hpp"
#include "ftsim/scenario/scenario_reader.hpp"

using namespace ftsim;

namespace {

struct Case {
  const char* ship;
  double speed_kn, depth_m;  // depth 0 = deep
  double rudder_deg, heading_change_deg;
  int side;  // +1 starboard first
  // Recorded before the change:
  double first_overshoot_deg, second_overshoot_deg, period_s, x_end_m, y_end_m;
};

// clang-format off
const Case kCases[] = {
    {"kvlcc2", 15.5, 0, 20, 20, 1, 10.610856578055303, 15.945290222442543, 443.6489941820196, 5641.730797007303, -132.58649925223193},
    {"kvlcc2", 10, 31.2, 20, 5, -1, 4.3864362675098505, 6.434553330442502, 395.0723830675356, 3708.412538194254, -5.820348997822568},
    {"kvlcc2_l7", 1.179, 0, 20, 20, 1, 8.493253564631653, 13.818973751917857, 122.53882921651544, 120.54903596415815, -2.902731540343047},
    {"kvlcc2_mmg", 15.5, 0, 20, 20, 1, 10.613698781422588, 15.85025777959543, 443.5669193307655, 5636.216483082416, -129.76444426329724},
    {"qflex_lng_base", 8, 14.4, 20, 5, 1, 4.904216427957047, 6.576695570141574, 255.25323349798902, 2040.6440602761568, -15.383928245997108},
};
// clang-format on

void near_rel(double got, double want, const std::string& what) {
  EXPECT_NEAR(got, want, 0.005 * std::max(std::abs(want), 1.0)) << what;
}

}  // namespace

TEST(ShippedShipsUnchangedSlow, ZigzagKpisAndEndPositionsAsBeforeWithinHalfAPercent) {
  for (const Case& c : kCases) {
    Scenario s;
    s.ship = std::string(FTSIM_SOURCE_DIR) + "/config/ships/" + c.ship;
    s.pilot =
        read_autopilot(io::parse_xml(
                           R"(<autopilot><coeff name="type_auto" type="string" value="ZIGZAG"/>
        <coeff name="roerstand" unit="deg" value=")" +
                               std::to_string(-c.side * c.rudder_deg) + R"("/>
        <coeff name="heading_change" unit="deg" value=")" +
                               std::to_string(c.heading_change_deg) + R"("/></autopilot>)",
                           "zigzag"),
                       ".");
    s.environment = uniform_environment(
        c.depth_m > 0 ? std::optional<double>(c.depth_m) : std::nullopt, std::nullopt);
    s.speed = units::kn(c.speed_kn);
    s.duration = 1500.0;
    const RunOutput out = run_scenario(s);
    const std::string tag = std::string(c.ship) + " " + std::to_string(c.rudder_deg) + "/" +
                            std::to_string(c.heading_change_deg);
    near_rel(out.summary["first_overshoot_deg"].get<double>(), c.first_overshoot_deg,
             tag + " first overshoot");
    near_rel(out.summary["second_overshoot_deg"].get<double>(), c.second_overshoot_deg,
             tag + " second overshoot");
    near_rel(out.summary["period_s"].get<double>(), c.period_s, tag + " period");
    const auto& tr = out.result.trajectory;
    near_rel(tr.series("x").back(), c.x_end_m, tag + " x end");
    near_rel(tr.series("y").back(), c.y_end_m, tag + " y end");
  }
}
