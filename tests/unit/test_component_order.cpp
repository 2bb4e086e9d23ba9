// Explicit wiring: a rudder listed before the propeller it binds to gives the same ship. The
// model evaluates components in dependency order whatever the file order (issue 8: the tabular
// rudder once saw zero thrust and the ship sailed straight with 35 deg of rudder).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "ftsim/core/units.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/scenario/run_plan.hpp"
#include "ftsim/scenario/scenario_reader.hpp"
#include "ftsim/shipfile/ship_loader.hpp"

namespace fs = std::filesystem;
using namespace ftsim;

TEST(ComponentOrder, RudderBeforeItsPropellerGivesTheSameTrajectory) {
  const fs::path dir = fs::temp_directory_path() / ("ftsim_order_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& e : fs::directory_iterator("config/ships/kvlcc2"))
    fs::copy_file(e.path(), dir / e.path().filename());
  std::stringstream ss;
  ss << std::ifstream(dir / "ship.xml").rdbuf();
  std::string text = ss.str();
  const auto r0 = text.find("<component type=\"tabular_rudder\"");
  const auto r1 = text.find("</component>", r0) + std::string("</component>").size();
  const std::string rudder = text.substr(r0, r1 - r0);
  text.erase(r0, r1 - r0);
  text.insert(text.find("<component type=\"tabular_propeller\""), rudder + "\n");
  std::ofstream(dir / "ship.xml") << text;

  auto run = [&](const std::string& ship) {
    Scenario s;
    s.ship = ship;
    s.pilot = load_autopilot("config/autopilots/zigzag_20_20.xml");
    s.autopilot_file = "config/autopilots/zigzag_20_20.xml";
    s.speed = units::kn(15.5);
    s.duration = 300.0;
    return run_scenario(s).result.trajectory;
  };
  const auto a = run("config/ships/kvlcc2"), b = run(dir.string());
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) ASSERT_EQ(a.rows[i], b.rows[i]) << "row " << i;
  // And the rudder does act: the heading changes by more than the 20 deg check angle.
  const auto h = a.series("heading");
  double max_dev = 0;
  for (double v : h) max_dev = std::max(max_dev, std::abs(std::remainder(v - h.front(), 360.0)));
  EXPECT_GT(max_dev, 20.0);
  fs::remove_all(dir);
}
