// The C interface's equivalence with `ftsim run` (issue 22): a host loop written against
// include/ftsim/c/ftsim.h alone drives the ship model and a controller through it at the
// scenario's control rate (or at every tick) and must give the bit-identical trajectory of the
// in-process run of the same scenario (run_scenario, the code of `ftsim run`): every recorded row
// the host sees (the rows on its time grid) equal in x, y, z, u, v, w, heading, r, rudder and
// propeller rate, the same end time, and the same final state.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "ftsim/autopilot/pilots/heading_pilots.hpp"
#include "ftsim/c/ftsim.h"
#include "ftsim/core/units.hpp"
#include "ftsim/scenario/run_plan.hpp"

namespace {

using namespace ftsim;

struct HostRun {
  std::vector<ftsim_measurement> rows;
  std::string end;  // "controller" (finished), "ship" (an event stopped it), "time limit"
};

/// The host loop: only the C interface. every_tick: call both at the ship's tick rate (the
/// controller holds its orders between its own control ticks); otherwise at the control rate.
HostRun host_loop(const std::string& scenario, const std::string& autopilot,
                  const std::string& ship_folder, const std::string& track, double duration,
                  bool every_tick) {
  HostRun out;
  char msg[512];
  ftsim_ship* ship = nullptr;
  EXPECT_EQ(ftsim_ship_open_scenario(scenario.c_str(), &ship, msg, sizeof msg), FTSIM_OK) << msg;
  if (!ship) return out;
  ftsim_ship_info info;
  EXPECT_EQ(ftsim_ship_get_info(ship, &info), FTSIM_OK);
  ftsim_controller_options o;
  ftsim_controller_options_init(&o);
  o.control_period = info.control_period;
  o.environment_scenario = scenario.c_str();
  if (!track.empty()) o.track_file = track.c_str();
  ftsim_controller* ctl = nullptr;
  EXPECT_EQ(
      ftsim_controller_open(autopilot.c_str(), ship_folder.c_str(), &o, &ctl, msg, sizeof msg),
      FTSIM_OK)
      << msg;
  if (!ctl) {
    ftsim_ship_close(&ship);
    return out;
  }
  const long every = std::lround(info.control_period / info.tick);
  const long step_ticks = every_tick ? 1 : every;
  const long max_ticks = static_cast<long>(std::ceil(duration / info.tick - 1e-9));
  ftsim_measurement m;
  EXPECT_EQ(ftsim_ship_get_state(ship, &m), FTSIM_OK);
  out.rows.push_back(m);
  long tick = 0;
  ftsim_orders orders;
  for (;;) {
    const ftsim_status cs = ftsim_controller_step(ctl, m.t, &m, &orders);
    if (cs == FTSIM_ERR_STOPPED) {
      out.end = "controller";
      break;
    }
    EXPECT_EQ(cs, FTSIM_OK) << ftsim_controller_message(ctl);
    if (cs != FTSIM_OK || tick >= max_ticks) {
      out.end = "time limit";
      break;
    }
    const long n = std::min(step_ticks, max_ticks - tick);
    const ftsim_status ss = ftsim_ship_step(ship, &orders, static_cast<double>(n) * info.tick, &m);
    tick += n;
    out.rows.push_back(m);
    if (ss == FTSIM_ERR_STOPPED) {
      out.end = "ship";
      break;
    }
    EXPECT_EQ(ss, FTSIM_OK) << ftsim_ship_message(ship);
    if (ss != FTSIM_OK) break;
  }
  ftsim_controller_close(&ctl);
  ftsim_ship_close(&ship);
  return out;
}

void expect_same_run(const std::string& path, std::optional<double> duration, bool every_tick) {
  Scenario s = load_scenario(path);
  if (duration) s.duration = duration;
  const RunOutput ref = run_scenario(s);
  std::string track;
  if (const auto* cfg = autopilot::config_of(*s.pilot)) track = cfg->track_written;
  if (!track.empty() && !s.autopilot_file.empty() && track.front() != '/')
    track = (std::filesystem::path(s.autopilot_file).parent_path() / track).string();
  const HostRun host =
      host_loop(path, s.autopilot_file, s.ship, track, ref.config.t_max, every_tick);
  ASSERT_FALSE(host.rows.empty());
  const Trajectory& tr = ref.result.trajectory;
  const auto col = [&](const char* name) { return tr.col(name); };
  const std::size_t ix = col("x"), iy = col("y"), iz = col("z"), iu = col("u"), iv = col("v"),
                    iw = col("w"), ipsi = col("heading"), ir = col("r"), id = col("rudder1"),
                    in = col("n1"), it = col("time");
  std::size_t matched = 0, k = 0;
  for (std::size_t row = 0; row < tr.rows.size(); ++row) {
    const double t = tr.rows[row][it];
    while (k < host.rows.size() && host.rows[k].t < t) ++k;
    if (k == host.rows.size()) break;
    const ftsim_measurement& m = host.rows[k];
    if (m.t != t) continue;  // a row between the host's calls
    ++matched;
    const auto& r = tr.rows[row];
    ASSERT_EQ(m.eta[0], r[ix]) << path << " t = " << t;
    ASSERT_EQ(m.eta[1], r[iy]) << path << " t = " << t;
    ASSERT_EQ(m.eta[2], r[iz]) << path << " t = " << t;
    ASSERT_EQ(units::to_deg(units::wrap_2pi(m.eta[5])), r[ipsi]) << path << " t = " << t;
    ASSERT_EQ(m.nu[0], r[iu]) << path << " t = " << t;
    ASSERT_EQ(m.nu[1], r[iv]) << path << " t = " << t;
    ASSERT_EQ(m.nu[2], r[iw]) << path << " t = " << t;
    ASSERT_EQ(units::to_deg(m.nu[5]), r[ir]) << path << " t = " << t;
    ASSERT_EQ(units::to_deg(m.rudder[0]), r[id]) << path << " t = " << t;
    ASSERT_EQ(units::to_rpm(m.rps[0]), r[in]) << path << " t = " << t;
  }
  // Every output row on the host's grid was seen (at the control rate: the rows at control
  // ticks; the last row is always one), and the run ended at the same time in the same state.
  EXPECT_GE(matched, every_tick ? tr.rows.size() : 2u) << path;
  const ftsim_measurement& last = host.rows.back();
  EXPECT_EQ(last.t, ref.result.sailed_time)
      << path << " ended " << host.end << " vs " << ref.result.end_reason;
  for (int j = 0; j < 6; ++j) {
    EXPECT_EQ(last.eta[j], ref.result.final_state.eta[j]) << path << " eta " << j;
    EXPECT_EQ(last.nu[j], ref.result.final_state.nu[j]) << path << " nu " << j;
  }
  if (ref.result.end_reason == "time limit")
    EXPECT_EQ(host.end, "time limit") << path;
  else if (ref.result.end_reason == "end of track" || ref.result.end_reason == "vaarlengte reached")
    EXPECT_EQ(host.end, "controller") << path;
  else
    EXPECT_EQ(host.end, "ship") << path << ": " << ref.result.end_reason;
  std::cout << path << ": " << host.rows.size() << " host steps, " << matched << " of "
            << tr.rows.size() << " rows compared, bit-identical; end " << ref.result.end_reason
            << " at " << ref.result.sailed_time << " s\n";
}

}  // namespace

TEST(CApiEquivalence, FoldingLineInputListTrackControl) {
  expect_same_run("config/scenarios/appendix_folding_line.xml", std::nullopt, false);
}

TEST(CApiEquivalence, PmtcCalledAtEveryTickHoldsItsOrders) {
  // VOLG_BAAN at RunFreq 5 Hz on a 1/15 s tick: the host calls the controller at every tick, the
  // controller decides every third call and holds its orders in between (shortened run).
  expect_same_run("config/scenarios/panama_canal_pmtc1.xml", 120.0, true);
}

TEST(CApiEquivalence, VolgBaanFoldingLine) {
  expect_same_run("config/scenarios/l7_volg_baan_folding.xml", std::nullopt, false);
}

TEST(CApiEquivalence, PanamaTrackControlWholeTransit) {
  expect_same_run("config/scenarios/panama_canal.xml", std::nullopt, false);
}

TEST(CApiEquivalence, PanamaPmtcShortened) {
  expect_same_run("config/scenarios/panama_canal_pmtc1.xml", 300.0, false);
}

TEST(CApiEquivalence, PanamaFuzzyTcShortened) {
  expect_same_run("config/scenarios/panama_canal_fuzzytc.xml", 300.0, false);
}

TEST(CApiEquivalence, CourseControlEachControllerCode) {
  for (const char* f :
       {"l7_course_pid", "l7_course_adaptive_pid", "l7_course_fuzzy_pid", "l7_course_fuzzy"})
    expect_same_run(std::string("config/scenarios/") + f + ".xml", std::nullopt, false);
}
