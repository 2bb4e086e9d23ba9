#include "ftsim/capi/run_setup.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>

#include "ftsim/core/text.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/environment/environment_loader.hpp"

namespace ftsim::capi {

namespace {

/// The step and the control period of run_scenario (its default-step rule).
std::pair<double, int> step_and_control(const Scenario& s, const io::XmlSection* autopilot,
                                        const ShipModel& m) {
  std::optional<double> control_period = s.control_period;
  if (const auto* rf = autopilot ? autopilot->find("RunFreq") : nullptr) {
    const double f = autopilot->real("RunFreq", "1/s", "1/s");
    if (!(f > 0)) throw InputError(autopilot->where(*rf), "RunFreq must be > 0 Hz");
    if (control_period && std::abs(*control_period * f - 1.0) > 1e-9)
      throw InputError(autopilot->where(*rf),
                       "RunFreq " + rf->value +
                           " Hz disagrees with the scenario's control_period " +
                           std::to_string(*control_period) + " s");
    control_period = 1.0 / f;
  }
  const double dt_ship = default_dt(m.particulars);
  const double unit = control_period.value_or(1.0);
  const double dt = s.dt.value_or(dt_ship < unit ? unit / std::ceil(unit / dt_ship - 1e-9) : unit);
  if (!(dt > 0) || !std::isfinite(dt)) throw InputError("dt must be a positive number");
  const int every = control_period ? ticks_for_period(*control_period, dt, "control period") : 1;
  return {dt, every};
}

}  // namespace

std::unique_ptr<Environment> scenario_environment(const Scenario& s, const ShipModel& m) {
  EnvironmentSpec env_spec = s.environment;
  env_spec.start_time = s.start_time;
  env_spec.water_level_offset += s.water_level_offset;
  return make_environment(env_spec, m.particulars);
}

RunSetup prepare_run(const Scenario& s, const ShipModel& m) {
  if (!std::isfinite(s.speed) || s.speed < 0)
    throw InputError("approach speed must be a finite number >= 0");
  if (s.rps && !std::isfinite(*s.rps)) throw InputError("propeller rate must be a finite number");
  if (!std::isfinite(s.heading) || !std::isfinite(s.x0) || !std::isfinite(s.y0))
    throw InputError("initial position and heading must be finite numbers");
  RunSetup r;
  r.environment = scenario_environment(s, m);
  SimConfig& cfg = r.config;
  const auto [dt, every] = step_and_control(s, s.pilot ? nullptr : &s.autopilot, m);
  cfg.dt = dt;
  cfg.control_every = every;
  cfg.output_every = s.output_period ? ticks_for_period(*s.output_period, cfg.dt, "output period")
                                     : std::max(1, static_cast<int>(std::lround(1.0 / cfg.dt)));
  cfg.t_max = s.duration.value_or(3600.0);
  cfg.integrator = s.integrator;
  cfg.stop_on_bank_contact = s.stop_on_bank_contact;
  cfg.bank_sampling = s.bank_sampling;
  r.approach =
      steady_approach(m, *r.environment, s.speed, s.rps, units::wrap_2pi(s.heading), s.x0, s.y0);
  return r;
}

double autopilot_period(const io::XmlSection& autopilot, const ShipModel& m) {
  const Scenario none;
  const auto [dt, every] = step_and_control(none, &autopilot, m);
  return dt * every;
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
