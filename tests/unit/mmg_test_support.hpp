#pragma once
// Helpers shared by the MMG tests: the KVLCC2 ship folders, a fixed-rudder run from a steady
// approach, and turning-circle KPIs computed directly from the trajectory.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "ftsim/core/units.hpp"
#include "ftsim/environment/environment.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "ftsim/sim/pilot.hpp"
#include "ftsim/sim/simulation.hpp"
#include "ftsim/sim/steady_state.hpp"

namespace ftsim::mmgtest {

inline std::string ship_dir(const std::string& name) {
  return std::string(FTSIM_SOURCE_DIR) + "/config/ships/" + name;
}

inline constexpr double kLambda = 45.714;  // KVLCC2 L7 model scale, Y&Y (2015)

inline std::string read_text(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// Load a ship from ship.xml text (after edits) written to a temporary file, named after the
/// running test so that tests running in parallel (ctest -j) never share a file.
inline std::shared_ptr<const ShipModel> load_ship_text(const std::string& text,
                                                       const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string test = info ? std::string(info->test_suite_name()) + "." + info->name() : "";
  const std::string path = std::string(FTSIM_BINARY_DIR) + "/mmg_test_" + tag + "_" + test + ".xml";
  {
    std::ofstream f(path);
    f << text;
  }
  return load_ship(path);
}

/// Replace the value of the first coeff named `name` in ship.xml text.
inline std::string set_coeff(std::string text, const std::string& name, const std::string& value) {
  const std::string key = "name=\"" + name + "\"";
  const auto at = text.find(key);
  if (at == std::string::npos) throw std::runtime_error("no coeff " + name);
  const auto v = text.find("value=\"", at);
  const auto end = text.find('"', v + 7);
  return text.replace(v + 7, end - (v + 7), value);
}

struct FixedRun {
  RunResult result;
  double rps = 0;
  double dt = 0;
};

/// From a steady approach at `speed` (m/s), order rudder `delta` (rad) at t = 0 and hold it.
inline FixedRun run_fixed_rudder(const ShipModel& ship, double speed, double delta, double t_max,
                                 int output_every = 1, const std::string& integrator = "rk4") {
  UniformEnvironment env;
  env.rho = ship.particulars.rho;
  const SteadyApproach a = steady_approach(ship, env, speed);
  SimConfig cfg;
  cfg.dt = default_dt(ship.particulars);
  cfg.output_every = output_every;
  cfg.t_max = t_max;
  cfg.record_forces = false;
  cfg.integrator = integrator;
  Commands c;
  c.rudder = {delta};
  c.rps = {a.rps};
  FixedPilot pilot(c);
  Simulation sim(ship, env, cfg);
  return {sim.run(a.init, pilot), a.rps, cfg.dt};
}

/// Unwrapped heading change (rad) from the first row.
inline std::vector<double> heading_change(const Trajectory& tr) {
  const auto h = tr.series("heading");
  std::vector<double> out;
  double prev = 0, acc = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const double a = units::deg(h[i]);
    if (i > 0) acc += units::wrap_pi(a - prev);
    prev = a;
    out.push_back(acc);
  }
  return out;
}

/// Value of column `col` where |heading change| first reaches `angle` (linear interpolation).
inline double at_heading_change(const Trajectory& tr, const std::string& col, double angle) {
  const auto dpsi = heading_change(tr);
  const auto c = tr.series(col);
  for (std::size_t i = 1; i < dpsi.size(); ++i)
    if (std::abs(dpsi[i]) >= angle) {
      const double a0 = std::abs(dpsi[i - 1]), a1 = std::abs(dpsi[i]);
      const double s = (angle - a0) / (a1 - a0);
      return c[i - 1] + s * (c[i] - c[i - 1]);
    }
  return std::nan("");
}

struct TurningKpi {
  double advance = 0;   // x at 90 deg heading change (m), initial heading north
  double transfer = 0;  // y at 90 deg
  double tactical = 0;  // |y| at 180 deg
  double t90 = 0, t180 = 0;
};

inline TurningKpi turning_kpi(const Trajectory& tr) {
  TurningKpi k;
  k.advance = at_heading_change(tr, "x", units::pi / 2);
  k.transfer = at_heading_change(tr, "y", units::pi / 2);
  k.tactical = std::abs(at_heading_change(tr, "y", units::pi));
  k.t90 = at_heading_change(tr, "time", units::pi / 2);
  k.t180 = at_heading_change(tr, "time", units::pi);
  return k;
}

}  // namespace ftsim::mmgtest
