// Every shipped scenario in config/scenarios runs (duration shortened) and writes its CSV and
// summary; and whole-run checks of the manoeuvre pipeline on the MMG KVLCC2.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "ftsim/core/units.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/scenario/run_plan.hpp"
#include "ftsim/scenario/scenario_reader.hpp"
#include "ftsim/shipfile/ship_loader.hpp"

namespace fs = std::filesystem;
using namespace ftsim;

namespace {
/// Removes the folders the tests made when the test program exits.
struct TempDirs {
  std::vector<fs::path> dirs;
  ~TempDirs() {
    std::error_code ec;
    for (const auto& d : dirs) fs::remove_all(d, ec);
  }
};
TempDirs& temp_dirs() {
  static TempDirs t;
  return t;
}

fs::path temp_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("ftsim_smoke_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(d);
  temp_dirs().dirs.push_back(d);
  return d;
}
Scenario cli_like(const std::string& autopilot_body, double speed_kn) {
  Scenario s;
  s.ship = "config/ships/kvlcc2_mmg";
  s.pilot =
      read_autopilot(io::parse_xml("<autopilot>" + autopilot_body + "</autopilot>", "test"), ".");
  s.environment = uniform_environment(std::nullopt, std::nullopt);
  s.speed = units::kn(speed_kn);
  return s;
}
}  // namespace

TEST(SmokeScenarios, EveryShippedScenarioRunsAndWritesItsOutputs) {
  int count = 0;
  for (const auto& e : fs::directory_iterator("config/scenarios")) {
    if (e.path().extension() != ".xml") continue;
    SCOPED_TRACE(e.path().string());
    Scenario s = load_scenario(e.path().string());
    s.duration = 120.0;  // short: this checks that it runs, not what it computes
    const RunOutput out = run_scenario(s);
    const fs::path dir = temp_dir(e.path().stem().string());
    write_run(out, dir.string());
    ASSERT_TRUE(fs::exists(dir / "trajectory.csv"));
    ASSERT_TRUE(fs::exists(dir / "summary.json"));
    const auto traj = io::read_trajectory_csv((dir / "trajectory.csv").string());
    EXPECT_GE(traj.rows.size(), 2u);
    EXPECT_TRUE(fs::exists(dir / "events.csv"));
    // The CSV keeps 9 significant digits.
    EXPECT_NEAR(traj.rows.back()[traj.col("time")], out.result.sailed_time,
                1e-8 * std::max(1.0, out.result.sailed_time));
    std::ifstream in(dir / "summary.json");
    const auto j = nlohmann::json::parse(in);
    EXPECT_NEAR(j.at("sailed_time_s").get<double>(), out.result.sailed_time, 1e-9);
    EXPECT_GT(j.at("rps").get<double>(), 0.0);
    EXPECT_TRUE(j.contains("events") && j.contains("end_reason") && j.contains("ship"));
    ++count;
  }
  EXPECT_GE(count, 1);
  EXPECT_TRUE(fs::exists("config/scenarios/default.xml"));
}

// The default scenario in full: a 20/20 zigzag ends after 5 reversals with all zigzag KPIs
// defined, and the reversal times the pilot recorded agree with the ones the KPI extractor finds
// in the trajectory (within one output period).
TEST(SmokeScenarios, DefaultZigzagIsCompleteAndConsistent) {
  const RunOutput out = run_scenario(load_scenario("config/scenarios/default.xml"));
  EXPECT_EQ(out.manoeuvre, "ZIGZAG");
  EXPECT_NE(out.result.end_reason.find("5 rudder reversals"), std::string::npos);
  for (const char* k : {"first_overshoot_deg", "second_overshoot_deg", "third_overshoot_deg",
                        "period_s", "time_to_first_execute_s"})
    ASSERT_TRUE(out.summary.at(k).is_number()) << k;
  EXPECT_GT(out.summary["first_overshoot_deg"].get<double>(), 0.0);
  std::vector<double> pilot_exec;
  for (const auto& e : out.result.events)
    if (e.kind == "execute") pilot_exec.push_back(e.t);
  const auto kpi_exec = out.kpis.at("execute_times_s").get<std::vector<double>>();
  ASSERT_EQ(pilot_exec.size(), 5u);
  ASSERT_EQ(kpi_exec.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(kpi_exec[i], pilot_exec[i], 1.0) << i;
  // A symmetric-rudder zigzag has the period of one full swing: between the 2nd and 4th
  // reversal (same side) within a few seconds.
  EXPECT_NEAR(out.summary["period_s"].get<double>(), pilot_exec[3] - pilot_exec[1], 15.0);
}

// Turning circle physics on the MMG KVLCC2 (published MMG simulations give advance ~3.1 L and
// tactical diameter ~3.2 L at 35 deg; here only robust invariants are asserted): the turn slows
// the ship, more rudder turns tighter, and the steady diameter is smaller than the tactical one.
TEST(SmokeScenarios, TurningCircleInvariants) {
  auto ship = load_ship("config/ships/kvlcc2_mmg");
  const auto body = [](int rudder) {
    return R"(<coeff name="type_auto" type="string" value="TURNINGCIRCLE"/>
      <coeff name="rudder_angle" unit="deg" value=")" +
           std::to_string(rudder) + R"("/>)";
  };
  const RunOutput t35 = run_scenario(cli_like(body(35), 15.5), ship);
  const RunOutput t20 = run_scenario(cli_like(body(20), 15.5), ship);
  const double L = ship->particulars.lpp;
  const auto& k = t35.kpis;
  EXPECT_GT(k["advance_m"].get<double>(), 2.0 * L);
  EXPECT_LT(k["advance_m"].get<double>(), 5.0 * L);
  EXPECT_GT(k["tactical_diameter_m"].get<double>(), k["transfer_m"].get<double>());
  EXPECT_LT(k["steady_turning_diameter_m"].get<double>(), k["tactical_diameter_m"].get<double>());
  EXPECT_LT(k["steady_speed_ms"].get<double>(), units::kn(15.5));
  EXPECT_LT(k["tactical_diameter_m"].get<double>(), t20.kpis["tactical_diameter_m"].get<double>());
}

// The zigzag KPIs do not depend on the integrator: fixed-step RK4 and adaptive CVODE (tight
// tolerances) agree on the overshoots within 0.05 deg and on the period within 1 s.
TEST(SmokeScenarios, ZigzagKpisAgreeBetweenRk4AndCvode) {
  Scenario s = load_scenario("config/scenarios/default.xml");
  const RunOutput rk4 = run_scenario(s);
  s.integrator = "cvode";
  const RunOutput cv = run_scenario(s, rk4.ship);
  for (const char* k : {"first_overshoot_deg", "second_overshoot_deg", "third_overshoot_deg"})
    EXPECT_NEAR(rk4.kpis[k].get<double>(), cv.kpis[k].get<double>(), 0.05) << k;
  EXPECT_NEAR(rk4.kpis["period_s"].get<double>(), cv.kpis["period_s"].get<double>(), 1.0);
}
