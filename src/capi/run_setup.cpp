#include "ftsim/capi/run_setup.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>

#include "ftsim/core/text.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/scenario/run_plan.hpp"

namespace ftsim::capi {

std::unique_ptr<Environment> scenario_environment(const Scenario& s, const ShipModel& m) {
  EnvironmentSpec env_spec = s.environment;
  env_spec.start_time = s.start_time;
  env_spec.water_level_offset += s.water_level_offset;
  return make_environment(env_spec, m.particulars);
}

double autopilot_period(const PilotSpec& autopilot, const ShipModel& m) {
  Scenario s;
  s.pilot = std::shared_ptr<const PilotSpec>(&autopilot, [](const PilotSpec*) {});  // not owned
  const SimConfig c = run_config(s, m);
  return c.dt * c.control_every;
}

void set_constant_speed(io::XmlSection& autopilot, double speed) {
  const std::string type = text::upper(autopilot.require("type_auto").value);
  const auto* sc = autopilot.find("SpeedControl");
  std::string v = sc ? sc->value : "";
  v.erase(std::remove_if(v.begin(), v.end(), [](unsigned char c) { return std::isspace(c); }),
          v.end());
  const bool on = v == "1";
  if (!on && type != "VOLG_BAAN")
    throw InputError(autopilot.where(),
                     "the autopilot has no speed control (SpeedControl 1, thesis 10.2.4): it "
                     "holds the propeller rate, so a desired speed has no effect");
  auto& t = autopilot.tables;
  t.erase(std::remove_if(t.begin(), t.end(),
                         [](const io::XmlTable& x) {
                           return x.find_col("auto_positie") || x.find_col("auto_snelheid");
                         }),
          t.end());
  io::XmlTable table;
  table.file = autopilot.where().file;
  io::XmlColumn pos, spd;
  pos.name = "auto_positie";
  pos.unit = "m";
  pos.type = "real";
  spd.name = "auto_snelheid";
  spd.unit = "m/s";
  spd.type = "real";
  table.cols = {pos, spd};
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, speed);
  table.cells = {{"0", std::string(buf, res.ptr)}};
  table.row_lines = {0};
  t.push_back(table);
}

}  // namespace ftsim::capi
