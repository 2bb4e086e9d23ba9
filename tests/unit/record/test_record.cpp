// Streaming recorder (issue 9) and outputs that cannot mix (issue 8 item 6): CSV numbers read
// back bit-identical, partial files and folders never left behind, output failures are
// OutputError, a streamed run records exactly the rows of an in-memory run, and the on-the-fly
// turning-circle KPIs equal the ones computed from the whole trajectory.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "ftsim/core/output_error.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/manoeuvres/kpi.hpp"
#include "ftsim/manoeuvres/kpi_registry.hpp"
#include "ftsim/record/array_sink.hpp"
#include "ftsim/record/csv_sink.hpp"
#include "ftsim/record/output_folder.hpp"
#include "ftsim/record/safe_output.hpp"
#include "ftsim/scenario/run_plan.hpp"
#include "ftsim/scenario/scenario_reader.hpp"

using namespace ftsim;
using ftsim::manoeuvres::turning_kpis;
using ftsim::manoeuvres::TurningKpis;
using ftsim::manoeuvres::TurningKpiStream;
namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("ftsim_record_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
std::vector<fs::path> entries(const fs::path& d) {
  std::vector<fs::path> v;
  for (const auto& e : fs::directory_iterator(d)) v.push_back(e.path().filename());
  return v;
}
}  // namespace

TEST(RecordCsv, NumbersReadBackBitIdentical) {
  const fs::path d = scratch("bits");
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> rows = {
      {0.1, 1.0 / 3.0, -2.0 / 3.0, 1e-300, 5e-324, 1.7976931348623157e308},
      {std::nextafter(1.0, 2.0), 123456789.123456789, -0.0, 6.02214076e23, inf, -inf},
      {std::nan(""), 3.141592653589793, 2.718281828459045, 1e21, 1e-7, 299792458.0}};
  // and a few thousand pseudo-random doubles over many magnitudes
  std::uint64_t s = 0x9E3779B97F4A7C15ull;
  for (int r = 0; r < 2000; ++r) {
    std::vector<double> row;
    for (int c = 0; c < 6; ++c) {
      s ^= s << 13, s ^= s >> 7, s ^= s << 17;
      double v = std::bit_cast<double>(s);
      if (!std::isfinite(v)) v = static_cast<double>(s >> 11) * 0x1p-53;
      row.push_back(v);
    }
    rows.push_back(row);
  }
  {
    CsvSink csv((d / "t.csv").string());
    csv.begin({{"a", "m"}, {"b", "s"}, {"c", "-"}, {"d", "-"}, {"e", "-"}, {"f", "-"}});
    for (const auto& r : rows) csv.row(r);
    csv.end();
  }
  EXPECT_EQ(entries(d), std::vector<fs::path>{"t.csv"});  // no .part left
  const Trajectory back = io::read_trajectory_csv((d / "t.csv").string());
  ASSERT_EQ(back.rows.size(), rows.size());
  EXPECT_EQ(back.columns[1].name, "b");
  EXPECT_EQ(back.columns[1].unit, "s");
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < 6; ++c) {
      if (std::isnan(rows[r][c])) {
        EXPECT_TRUE(std::isnan(back.rows[r][c]));
        continue;
      }
      EXPECT_EQ(std::bit_cast<std::uint64_t>(back.rows[r][c]),
                std::bit_cast<std::uint64_t>(rows[r][c]))
          << "row " << r << " col " << c << ": " << rows[r][c];
    }
  fs::remove_all(d);
}

TEST(RecordCsv, UnfinishedSinkLeavesNothingAndFailuresAreOutputErrors) {
  const fs::path d = scratch("partial");
  {
    CsvSink csv((d / "t.csv").string());
    csv.begin({{"a", "m"}});
    csv.row(std::vector<double>{1.0});
    EXPECT_TRUE(fs::exists(d / "t.csv.part"));
  }  // destroyed without end(): the run failed
  EXPECT_TRUE(entries(d).empty());
  CsvSink bad("/proc/ftsim_cannot_write_here/t.csv");
  EXPECT_THROW(bad.begin({{"a", "m"}}), OutputError);
  EXPECT_THROW(io::write_file_atomic("/proc/ftsim_no/x.json", "{}"), OutputError);
  fs::remove_all(d);
}

TEST(RecordOutputFolder, ReplacesOnlyOnCommitAndNeverMixes) {
  const fs::path d = scratch("folder");
  const fs::path target = d / "run";
  {
    OutputFolder f(target.string());
    std::ofstream(f.file("summary.json")) << "old";
    std::ofstream(f.file("events.csv")) << "old";
    f.commit();
  }
  ASSERT_TRUE(fs::exists(target / "events.csv"));
  {
    OutputFolder f(target.string());
    std::ofstream(f.file("summary.json")) << "new";
    // the run fails before commit: the old results stay, whole
  }
  EXPECT_EQ(entries(d), std::vector<fs::path>{"run"});  // no temporary folder left
  {
    std::ifstream in(target / "summary.json");
    std::string s;
    in >> s;
    EXPECT_EQ(s, "old");
  }
  {
    OutputFolder f(target.string());
    std::ofstream(f.file("summary.json")) << "new";
    f.commit();
  }
  auto in_target = entries(target);
  std::sort(in_target.begin(), in_target.end());
  // old events.csv gone; the marker of ftsim's own folders (record/safe_output.hpp)
  EXPECT_EQ(in_target, (std::vector<fs::path>{".ftsim-output", "summary.json"}));
  EXPECT_EQ(entries(d), std::vector<fs::path>{"run"});
  // A folder with files ftsim did not write is never replaced.
  std::ofstream(target / "my_notes.txt") << "keep";
  EXPECT_THROW(OutputFolder{target.string()}, OutputError);  // at once, before any run
  EXPECT_TRUE(fs::exists(target / "my_notes.txt"));
  EXPECT_THROW(OutputFolder("."), OutputError);
  EXPECT_THROW(OutputFolder("/proc/ftsim_no/run"), OutputError);
  fs::remove_all(d);
}

// The safe writer's name rules (issue 24 item 2): a case id is a plain name or is mapped to one.
TEST(RecordSafeOutput, CaseIdsAreNamesNotPaths) {
  for (const char* bad : {"", ".", "..", "../x", "/tmp/x", "a/b", "a\\b", ".hidden", "CON",
                          "nul.txt", "com1", "LPT9.csv", "batch.csv", "stats", "a\tb"})
    EXPECT_FALSE(output::name_problem(bad).empty()) << bad;
  EXPECT_FALSE(output::name_problem(std::string(101, 'a')).empty());
  for (const char* good : {"c0001", "kvlcc2_12kn_ukc20", "a..b", "CONSOLE", "com10", "ü"})
    EXPECT_TRUE(output::name_problem(good).empty()) << good;
  EXPECT_TRUE(output::name_problem(std::string(100, 'a')).empty());
  EXPECT_EQ(output::safe_name("../escaped"), "_._escaped");
  EXPECT_EQ(output::safe_name("/tmp/x"), "_tmp_x");
  EXPECT_EQ(output::safe_name(""), "unnamed");
  EXPECT_EQ(output::safe_name("CON"), "_CON");
  EXPECT_EQ(output::safe_name("ok_name"), "ok_name");
  EXPECT_EQ(output::safe_name(std::string(300, 'n')).size(), 90u);
  for (const char* hostile : {"../..", "/", "//", "..\\..", "\n", "a/../../b", "NUL"})
    EXPECT_TRUE(output::name_problem(output::safe_name(hostile)).empty()) << hostile;
  // Writes inside a folder stay inside it; root and dot folders are refused at once.
  EXPECT_THROW(output::inside("out", "../x"), OutputError);
  EXPECT_THROW(output::inside("out", "/etc/passwd"), OutputError);
  EXPECT_EQ(output::inside("out", "c0001/case.json"), "out/c0001/case.json");
  for (const char* odd : {"", "/", "//", "///", ".", "..", "x/..", "./", "x/./"})
    EXPECT_THROW(output::normalise_folder(odd), OutputError) << odd;
  EXPECT_EQ(output::normalise_folder("out//"), "out");
  EXPECT_EQ(output::normalise_folder("/tmp/run"), "/tmp/run");
}

TEST(RecordSinks, ChannelSelectionKeepsNamedColumnsInOrder) {
  TrajectorySink keep(std::vector<std::string>{"c", "a", "missing"});
  keep.begin({{"a", "m"}, {"b", "s"}, {"c", "deg"}});
  keep.row(std::vector<double>{1, 2, 3});
  keep.row(std::vector<double>{4, 5, 6});
  const Trajectory t = keep.take();
  ASSERT_EQ(t.columns.size(), 2u);
  EXPECT_EQ(t.columns[0].name, "c");
  EXPECT_EQ(t.rows[1], (std::vector<double>{6, 4}));
}

namespace {
Scenario turn_scenario(double duration, double dt) {
  Scenario s;
  s.ship = std::string(FTSIM_SOURCE_DIR) + "/config/ships/kvlcc2";
  s.speed = units::kn(15.5);
  s.dt = dt;
  s.output_period = dt;
  s.duration = duration;
  s.pilot = read_autopilot(
      io::parse_xml("<autopilot><coeff name=\"type_auto\" type=\"string\" value=\"TURNINGCIRCLE\"/>"
                    "<coeff name=\"rudder_angle\" unit=\"deg\" value=\"35\"/>"
                    "<coeff name=\"end_heading_change\" unit=\"deg\" value=\"1e9\"/></autopilot>",
                    "<test>"),
      ".");
  return s;
}
}  // namespace

// A streamed run records the same rows, and its on-the-fly turning KPIs are the ones computed
// from the whole trajectory, bit for bit (the window of the last circle moves along here: the
// run turns ~6 circles).
TEST(RecordStreaming, StreamedRunAndOnTheFlyTurningKpisEqualInMemory) {
  const Scenario s = turn_scenario(2400.0, 0.25);
  const RunOutput mem = run_scenario(s);
  ASSERT_GT(mem.result.trajectory.rows.size(), 9000u);
  TrajectorySink rows;
  const RunOutput str = run_scenario(s, mem.ship, RunRecording{&rows, false});
  EXPECT_TRUE(str.result.trajectory.rows.empty());
  EXPECT_EQ(rows.trajectory().rows, mem.result.trajectory.rows);
  ASSERT_TRUE(mem.kpis.contains("steady_turning_diameter_m"));
  ASSERT_TRUE(mem.kpis["steady_turning_diameter_m"].is_number());
  EXPECT_EQ(str.kpis.dump(), mem.kpis.dump());
}

// The contiguous buffer of ArraySink (what the Python package hands to NumPy) holds exactly the
// rows of an in-memory run, row-major, and the same columns.
TEST(RecordStreaming, ArraySinkHoldsTheRowsOfAnInMemoryRun) {
  const Scenario s = turn_scenario(300.0, 0.25);
  const RunOutput mem = run_scenario(s);
  ArraySink arr;
  run_scenario(s, mem.ship, RunRecording{&arr, false});
  const auto& rows = mem.result.trajectory.rows;
  ASSERT_GT(rows.size(), 1000u);
  ASSERT_EQ(arr.rows(), rows.size());
  ASSERT_EQ(arr.columns().size(), mem.result.trajectory.columns.size());
  for (std::size_t j = 0; j < arr.columns().size(); ++j) {
    EXPECT_EQ(arr.columns()[j].name, mem.result.trajectory.columns[j].name);
    EXPECT_EQ(arr.columns()[j].unit, mem.result.trajectory.columns[j].unit);
  }
  const std::size_t nc = arr.columns().size();
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < nc; ++j) {
      const double a = arr.data()[i * nc + j], b = rows[i][j];
      EXPECT_TRUE(std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b))
          << "row " << i << " column " << j;
    }
}

// On a synthetic circle of known radius turning ~30 circles (the stream's window moves on many
// times), every KPI of the stream equals the whole-series function's, for both sides.
TEST(RecordStreaming, TurningStreamEqualsSeriesOnSyntheticTracks) {
  for (int side : {+1, -1}) {
    std::vector<double> t, x, y, psi, sp, dr;
    const double R = 500, w = 0.01;
    for (int i = 0; i <= 20000; ++i) {
      const double ti = 0.1 * i, a = w * std::max(0.0, ti - 10.0);
      t.push_back(ti);
      x.push_back(R * std::sin(a));
      y.push_back(side * R * (1 - std::cos(a)));
      psi.push_back(units::wrap_2pi(side * a));
      sp.push_back(R * w);
      dr.push_back(0.1);
    }
    const TurningKpis ref = turning_kpis(t, x, y, psi, sp, dr, side, 10.0);
    TurningKpiStream st(side, 10.0);
    for (std::size_t i = 0; i < t.size(); ++i) st.push(t[i], x[i], y[i], psi[i], sp[i], dr[i]);
    const TurningKpis k = st.finish();
    ASSERT_TRUE(ref.steady_diameter && k.steady_diameter);
    EXPECT_EQ(*k.steady_diameter, *ref.steady_diameter);
    EXPECT_NEAR(*k.steady_diameter, 2 * R, 1e-6);
    EXPECT_EQ(*k.steady_yaw_rate, *ref.steady_yaw_rate);
    EXPECT_EQ(*k.steady_speed, *ref.steady_speed);
    EXPECT_EQ(*k.steady_drift, *ref.steady_drift);
    EXPECT_EQ(*k.advance, *ref.advance);
    EXPECT_EQ(*k.transfer, *ref.transfer);
    EXPECT_EQ(*k.tactical_diameter, *ref.tactical_diameter);
    EXPECT_EQ(*k.time_to_180, *ref.time_to_180);
    EXPECT_EQ(*k.max_advance, *ref.max_advance);
    EXPECT_EQ(*k.max_transfer, *ref.max_transfer);
  }
}
