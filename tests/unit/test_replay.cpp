// ftsim replay (analysis/replay.hpp): a record that ftsim made itself replays with ~zero error
// (closed form: the same model, the same controls, the same initial state); bad mappings are
// named input errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "ftsim/analysis/replay.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "ftsim/sim/simulation.hpp"

namespace fs = std::filesystem;
using namespace ftsim;
using namespace ftsim::analysis;

namespace {

/// A sinusoidal rudder (within the gear's rate) and a propeller step: rich enough that any
/// misplaced tick, sign or unit in the replay shows.
class WavePilot : public Pilot {
 public:
  void update(const Measurement& m, double, Commands& cmd) override {
    for (auto& d : cmd.rudder) d = units::deg(20) * std::sin(2 * units::pi * m.t / 40);
    for (auto& n : cmd.rps) n = m.t < 30 ? 8.0 : 11.0;
  }
};

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / ("ftsim_replay_" + std::to_string(getpid()) + "_" + name);
}

RecordMapping ftsim_mapping() {
  MappingEntries e;
  e.columns = {{"time", "time"}, {"x", "x:m"}, {"y", "y"},       {"heading", "heading:deg"},
               {"u", "u:m/s"},   {"v", "v"},   {"r", "r:deg/s"}, {"rudder", "rudder1:deg"},
               {"rps", "n1:rpm"}};
  return make_mapping(e);
}

struct Made {
  std::string csv;
  Trajectory traj;
};

/// Record a 120 s run of the L7 KVLCC2 (MMG) at every tick.
Made make_record(const ShipModel& ship, const Environment& env) {
  SimConfig cfg;
  cfg.dt = default_dt(ship.particulars);
  cfg.output_every = 1;
  cfg.t_max = 120;
  cfg.record_forces = false;
  InitialCondition init;
  init.state.nu[kSurge] = 1.0;
  init.state.eta[kYaw] = units::deg(350);  // crosses north: the 0/360 seam of the output
  init.actuators.rudder.assign(ship.rudders.size(), 0.0);
  init.actuators.rps.assign(ship.propellers.size(), 8.0);
  WavePilot pilot;
  Made m;
  m.traj = Simulation(ship, env, cfg).run(init, pilot).trajectory;
  m.csv = temp_file("record.csv").string();
  io::write_trajectory_csv(m.csv, m.traj);
  return m;
}

}  // namespace

TEST(Replay, OwnRecordReplaysWithZeroError) {
  const auto ship = load_ship("config/ships/kvlcc2_mmg_l7");
  const auto env = make_environment(EnvironmentSpec{}, ship->particulars);
  const Made made = make_record(*ship, *env);
  const MeasuredRecord rec = read_record(made.csv, ftsim_mapping());
  ASSERT_EQ(rec.t.size(), made.traj.rows.size());
  ReplayOptions opt;
  opt.from = 60;
  opt.to = 100;
  const ReplayResult r = replay(*ship, *env, rec, opt);
  fs::remove(made.csv);
  EXPECT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  EXPECT_NEAR(r.dt, default_dt(ship->particulars), 1e-12);
  ASSERT_EQ(r.comparison.rows.size(), rec.t.size());
  EXPECT_EQ(r.errors.samples, static_cast<int>(rec.t.size()));
  // The ship turned (so the comparison is not trivially flat) ...
  double max_r = 0;
  for (double v : rec.r) max_r = std::max(max_r, std::abs(v));
  EXPECT_GT(units::to_deg(max_r), 0.3);
  // ... and replays to round-off.
  EXPECT_LT(r.errors.rmse_u_m_s, 1e-9);
  EXPECT_LT(r.errors.rmse_v_m_s, 1e-9);
  EXPECT_LT(r.errors.rmse_r_deg_s, 1e-8);
  EXPECT_LT(r.errors.rmse_heading_deg, 1e-8);
  EXPECT_LT(r.errors.max_position_error_m, 1e-7);
  ASSERT_TRUE(r.window.has_value());
  EXPECT_EQ(r.window->samples,
            static_cast<int>(std::count_if(rec.t.begin(), rec.t.end(), [](double t) {
              return t >= 60 - 1e-9 && t <= 100 + 1e-9;
            })));
  EXPECT_LT(r.window->max_position_error_m, 1e-7);
}

TEST(Replay, SignAndUnitMappingsAreApplied) {
  // The same record read with the rudder flipped (as if positive to port) replays with a large
  // error: the flag is not ignored; degrees read as radians are refused by nothing, so the
  // factor itself is checked here.
  const auto ship = load_ship("config/ships/kvlcc2_mmg_l7");
  const auto env = make_environment(EnvironmentSpec{}, ship->particulars);
  const Made made = make_record(*ship, *env);
  RecordMapping m = ftsim_mapping();
  const MeasuredRecord a = read_record(made.csv, m);
  m.rudder_positive_port = true;
  const MeasuredRecord b = read_record(made.csv, m);
  fs::remove(made.csv);
  for (std::size_t i = 0; i < a.rudder.size(); ++i) ASSERT_EQ(b.rudder[i], -a.rudder[i]);
  EXPECT_NEAR(a.rps.front(), 8.0, 1e-12);  // rpm column read through :rpm
  const ReplayResult r = replay(*ship, *env, b);
  EXPECT_GT(r.errors.rmse_heading_deg, 1.0);
}

TEST(Replay, BadMappingsAreNamedInputErrors) {
  EXPECT_THROW(parse_column_ref("psi:grad", "--heading", Quantity::Angle), InputError);
  EXPECT_THROW(parse_column_ref("r:deg", "--r", Quantity::AngularRate), InputError);
  EXPECT_THROW(parse_column_ref(":rad", "--heading", Quantity::Angle), InputError);
  try {
    parse_column_ref("psi:degg", "--heading", Quantity::Angle);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'deg'"), std::string::npos) << e.what();
  }
  const ColumnRef c = parse_column_ref("t [s]:s", "--time", Quantity::Time);
  EXPECT_EQ(c.name, "t [s]");
  EXPECT_EQ(parse_column_ref("speed:kn", "--u", Quantity::Speed).to_si, units::knot);

  MappingEntries e;
  e.columns = {{"time", "t"}};
  try {
    make_mapping(e);
    FAIL();
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("--x"), std::string::npos) << err.what();
  }

  const fs::path csv = temp_file("bad.csv");
  {
    std::ofstream out(csv);
    out << "t,x,y,psi,u,v,r,d,n\n0,0,0,0,1,0,0,0,8\n0.2,0.2,0,0,1,0,0,0,8\n0.1,0.3,0,0,1,0,0,0,8\n";
  }
  MappingEntries ok;
  ok.columns = {{"time", "t"}, {"x", "x"}, {"y", "y"},      {"heading", "psi"}, {"u", "u"},
                {"v", "v"},    {"r", "r"}, {"rudder", "d"}, {"rps", "n"}};
  try {
    read_record(csv.string(), make_mapping(ok));
    FAIL();
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("time does not increase"), std::string::npos)
        << err.what();
    EXPECT_NE(std::string(err.what()).find(":4"), std::string::npos) << err.what();
  }
  ok.columns["heading"] = "psy";
  try {
    read_record(csv.string(), make_mapping(ok));
    FAIL();
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("did you mean 'psi'"), std::string::npos) << err.what();
  }
  fs::remove(csv);

  const fs::path map = temp_file("mapping.txt");
  {
    std::ofstream out(map);
    out << "# a mapping\ntime = t\nheadnig = psi:rad\n";
  }
  try {
    read_mapping_file(map.string());
    FAIL();
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("did you mean 'heading'"), std::string::npos)
        << err.what();
    EXPECT_NE(std::string(err.what()).find(":3"), std::string::npos) << err.what();
  }
  fs::remove(map);
}
