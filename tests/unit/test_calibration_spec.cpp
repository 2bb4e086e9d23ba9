// Calibration spec reading (every malformed input named), the spec's targets against the
// recorded data files, and the parameter application (a factor on one T/h column scales the
// hull force at that depth only).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ftsim/analysis/calibration.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/shipfile/ship_loader.hpp"

namespace {

using namespace ftsim;
using namespace ftsim::analysis;
namespace fs = std::filesystem;

const std::string kSrc = FTSIM_SOURCE_DIR;
const std::string kSpec = kSrc + "/config/calibration/qflex_lng.xml";

/// CSV rows (comment lines '#' skipped), as header -> value maps.
std::vector<std::map<std::string, std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::map<std::string, std::string>> rows;
  std::vector<std::string> head;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (head.empty()) {
      head = cells;
      continue;
    }
    std::map<std::string, std::string> m;
    for (std::size_t i = 0; i < head.size() && i < cells.size(); ++i) m[head[i]] = cells[i];
    rows.push_back(m);
  }
  return rows;
}

const CalibrationTarget* find_target(const CalibrationSpec& s, double ukc, TargetKind k,
                                     double speed, int side, double rudder = 20) {
  for (const auto& st : s.stages)
    if (st.ukc_pct == ukc)
      for (const auto& t : st.targets)
        if (t.kind == k && std::abs(t.speed_kn - speed) < 1e-9 &&
            (k == TargetKind::SelfPropulsion || (t.side == side && t.rudder_deg == rudder)))
          return &t;
  return nullptr;
}

TEST(CalibrationSpec, TargetsAreTheRecordedValues) {
  const CalibrationSpec s = read_calibration_spec(kSpec);
  const std::string rec = kSrc + "/config/calibration/recorded/";
  int n = 0;
  for (const auto& r : read_csv(rec + "lng_self_propulsion.csv")) {
    const auto* t = find_target(s, std::stod(r.at("ukc_pct")), TargetKind::SelfPropulsion,
                                std::stod(r.at("speed_kn_full")), 1);
    ASSERT_NE(t, nullptr) << "self-propulsion " << r.at("speed_kn_full") << " kn "
                          << r.at("ukc_pct");
    EXPECT_DOUBLE_EQ(t->recorded, std::stod(r.at("rps_model")));
    ++n;
  }
  for (const auto& r : read_csv(rec + "lng_zigzag_overshoots.csv")) {
    const double ukc = std::stod(r.at("ukc_pct"));
    const auto* o1 = find_target(s, ukc, TargetKind::Overshoot1, 8, 1);
    const auto* o2 = find_target(s, ukc, TargetKind::Overshoot2, 8, 1);
    ASSERT_TRUE(o1 && o2);
    EXPECT_DOUBLE_EQ(o1->recorded, std::stod(r.at("first_overshoot_deg")));
    EXPECT_DOUBLE_EQ(o2->recorded, std::stod(r.at("second_overshoot_deg")));
    EXPECT_EQ(o1->rudder_deg, 20);
    EXPECT_EQ(o1->heading_deg, 5);
    n += 2;
  }
  for (const auto& r : read_csv(rec + "lng_zigzag_nomoto.csv")) {
    const std::string m = r.at("manoeuvre");
    const int side = m[0] == '-' ? -1 : 1;
    const double rudder = m.find("10/2.5") != std::string::npos ? 10 : 20;
    const double ukc = std::stod(r.at("ukc_pct")), v = std::stod(r.at("speed_kn_full"));
    const auto* k = find_target(s, ukc, TargetKind::NomotoK, v, side, rudder);
    const auto* t = find_target(s, ukc, TargetKind::NomotoT, v, side, rudder);
    ASSERT_TRUE(k && t) << m << " " << v << " kn " << ukc;
    EXPECT_DOUBLE_EQ(k->recorded, std::stod(r.at("K_model_per_s")));
    EXPECT_DOUBLE_EQ(t->recorded, std::stod(r.at("T_model_s")));
    n += 2;
  }
  // The speed-trend targets: K'(8)/K'(4) = K8/K4 x 4/8 and T'(8)/T'(4) = T8/T4 x 8/4 of each 20/5
  // zigzag, from the same recorded values (rounded to 4 decimals in the spec).
  std::map<std::string, double> kt;
  for (const auto& r : read_csv(rec + "lng_zigzag_nomoto.csv"))
    for (const char* c : {"K_model_per_s", "T_model_s"})
      kt[r.at("ukc_pct") + r.at("manoeuvre") + r.at("speed_kn_full") + c] = std::stod(r.at(c));
  for (const auto& st : s.stages)
    for (const auto& t : st.targets) {
      if (t.kind != TargetKind::NomotoKRatio && t.kind != TargetKind::NomotoTRatio) continue;
      const bool k = t.kind == TargetKind::NomotoKRatio;
      char key[64];
      std::snprintf(key, sizeof key, "%g%s%g/%g", st.ukc_pct, t.side > 0 ? "+" : "-", t.rudder_deg,
                    t.heading_deg);
      const char* c = k ? "K_model_per_s" : "T_model_s";
      const double hi = kt.at(std::string(key) + "8" + c), lo = kt.at(std::string(key) + "4" + c);
      EXPECT_EQ(t.speed_kn, 8);
      EXPECT_EQ(t.ref_speed_kn, 4);
      EXPECT_NEAR(t.recorded, k ? hi / lo * 0.5 : hi / lo * 2.0, 5e-5) << key;
      ++n;
    }
  int total = 0;
  for (const auto& st : s.stages) total += static_cast<int>(st.targets.size());
  EXPECT_EQ(total, n) << "the spec has targets that are not in the recorded files";
  // Every case of Tables 6.8, 6.10 and 6.16 (+-20/5 and +-10/2.5 at 4, 6, 8 kn, four UKCs).
  EXPECT_EQ(n, 18 + 8 + 96 + 16);
}

std::string write_spec(const std::string& body) {
  const fs::path dir =
      fs::temp_directory_path() /
      ("ftsim_calspec_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
       ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::create_directories(dir);
  const std::string p = (dir / "spec.xml").string();
  std::ofstream(p) << "<calibration>\n"
                   << "  <coeff name=\"base_ship\" type=\"string\" value=\"" << kSrc
                   << "/config/ships/qflex_lng_base\"/>\n"
                   << "  <coeff name=\"output_ship\" type=\"string\" value=\"out\"/>\n"
                   << "  <coeff name=\"report\" type=\"string\" value=\"out/report.md\"/>\n"
                   << "  <coeff name=\"scale\" value=\"75\"/>\n"
                   << body << "</calibration>\n";
  return p;
}

const char* kParams =
    "    <table name=\"parameters\"><col name=\"name\" type=\"string\"/><col name=\"file\" "
    "type=\"string\"/><col name=\"table\" type=\"string\"/><col name=\"columns\" "
    "type=\"string\"/><col name=\"lower\"/><col name=\"upper\"/>\n"
    "      <row>r; hull.xml; X_beta; T/h=0.5; 0.5; 2</row></table>\n";
const char* kTargetsHead =
    "    <table name=\"targets\"><col name=\"kind\" type=\"string\"/><col name=\"speed\" "
    "unit=\"kn\"/><col name=\"zigzag\" type=\"string\"/><col name=\"value\"/><col "
    "name=\"tolerance\"/><col name=\"tolerance_type\" type=\"string\"/>\n";

void expect_input_error(const std::string& body, const std::string& needle) {
  const std::string p = write_spec(body);
  try {
    read_calibration_spec(p);
    FAIL() << "no error for: " << needle;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("spec.xml"), std::string::npos) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what;
  }
}

TEST(CalibrationSpec, MinimalSpecReads) {
  const std::string p =
      write_spec(std::string("  <stage name=\"a\" ukc=\"100\">\n") + kParams + kTargetsHead +
                 "      <row>overshoot1; 8; -20/5; 5.8; 1.0; absolute</row></table>\n  </stage>\n");
  const CalibrationSpec s = read_calibration_spec(p);
  ASSERT_EQ(s.stages.size(), 1u);
  const auto& t = s.stages[0].targets.at(0);
  EXPECT_EQ(t.side, -1);
  EXPECT_EQ(t.rudder_deg, 20);
  EXPECT_EQ(t.heading_deg, 5);
  EXPECT_NEAR(t.speed_kn, 8, 1e-12);
  EXPECT_FALSE(t.relative);
}

TEST(CalibrationSpec, MalformedInputsAreNamed) {
  const std::string stage =
      std::string("  <stage name=\"a\" ukc=\"100\">\n") + kParams + kTargetsHead;
  expect_input_error("  <coeff name=\"bogus\" value=\"1\"/>\n" + stage +
                         "<row>overshoot1; 8; 20/5; 5.8; 1; absolute</row></table></stage>\n",
                     "unknown calibration field 'bogus'");
  expect_input_error(stage + "<row>overshot; 8; 20/5; 5.8; 1; absolute</row></table></stage>\n",
                     "unknown target kind 'overshot'");
  expect_input_error(stage + "<row>overshoot1; 8; 20-5; 5.8; 1; absolute</row></table></stage>\n",
                     "zigzag must be written a/b");
  expect_input_error(stage + "<row>overshoot1; 8; 20/5; 5.8; 0; absolute</row></table></stage>\n",
                     "tolerance must be positive");
  expect_input_error(stage + "<row>overshoot1; 8; 20/5; 5.8; 1; percent</row></table></stage>\n",
                     "tolerance_type must be absolute or relative");
  expect_input_error(stage + "<row>overshoot1; 8; 20/5; 5.8; 1; absolute</row></table></stage>\n" +
                         stage +
                         "<row>overshoot1; 8; 20/5; 5.8; 1; absolute</row></table></stage>\n",
                     "two stages scale the same table column");
  expect_input_error("  <stage name=\"a\">" + std::string(kParams) + kTargetsHead +
                         "<row>overshoot1; 8; 20/5; 5.8; 1; absolute</row></table></stage>\n",
                     "ukc=");
  std::string bad_bounds = stage;
  bad_bounds.replace(bad_bounds.find("0.5; 2"), 6, "3; 2");
  expect_input_error(
      bad_bounds + "<row>overshoot1; 8; 20/5; 5.8; 1; absolute</row></table></stage>\n",
      "lower <= initial <= upper");
  expect_input_error("", "no <stage>");
  // An unknown algorithm is named (found by fuzz_calibration: NLopt's own lookup was UB for it).
  expect_input_error("  <coeff name=\"algorithm\" type=\"string\" value=\"LN_BOBYQ*\"/>\n" + stage +
                         "<row>overshoot1; 8; 20/5; 5.8; 1; absolute</row></table></stage>\n",
                     "unknown NLopt algorithm 'LN_BOBYQ*'");
  const std::string row = "<row>overshoot1; 8; 20/5; 5.8; 1; absolute</row></table></stage>\n";
  expect_input_error(
      "  <speed_factor file=\"hull.xml\" table=\"N_gamma\" Fn_h=\"0.4\"/>\n" + stage + row,
      "at least two Fn_h values");
  expect_input_error(
      "  <speed_factor file=\"hull.xml\" table=\"N_gamma\" Fn_h=\"0.4 0.1\"/>\n" + stage + row,
      "increasing");
  expect_input_error(
      "  <speed_factor file=\"hul.xml\" table=\"N_gamma\" Fn_h=\"0.1 0.4\"/>\n" + stage + row,
      "file 'hul.xml' is not in the base ship folder");
  expect_input_error(
      "  <speed_factor file=\"hull.xml\" tabel=\"N_gamma\" Fn_h=\"0.1 0.4\"/>\n" + stage + row,
      "unknown attribute 'tabel'");
  std::string bad_rows = stage;
  bad_rows.replace(bad_rows.find("<col name=\"lower\"/>"), 0,
                   "<col name=\"rows\" type=\"string\"/>");
  bad_rows.replace(bad_rows.find("T/h=0.5; 0.5; 2"), 15, "T/h=0.5; tapr:12; 0.5; 2");
  expect_input_error(bad_rows + row, "rows must be all, taper:<A> or at:<value>");
  expect_input_error(
      stage + "<row>nomoto_K_ratio; 8; 20/5; 1.1; 1; absolute</row></table></stage>\n",
      "needs a column 'ref_speed'");
}

TEST(CalibrationFactors, ScaleOneDepthColumnOnly) {
  ShipFiles files = load_ship_files(kSrc + "/config/ships/qflex_lng_base");
  CalibrationParameter p;
  p.name = "sway_1.1";
  p.file = "hull.xml";
  p.table = "Y_beta";
  p.columns = {"T/h=0.9091"};
  apply_factors(files, {p}, {2.0});
  const fs::path dir =
      fs::temp_directory_path() /
      ("ftsim_calfactor_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  write_ship_files(files, dir.string(), "test");
  const auto scaled = load_ship(dir.string());
  const auto base = load_ship(kSrc + "/config/ships/qflex_lng_base");
  auto sway = [](const ShipModel& m, double depth) {
    const ForceComponent* hull = m.find_component("hull");
    ForceInput in;
    in.nu_r << 4.0, -0.4, 0, 0, 0, 0;  // pure drift: only the beta table acts on Y
    in.nu = in.nu_r;
    EnvironmentSample es;
    es.rho = m.particulars.rho;
    es.depth = depth;
    Actuators act;
    act.rps.assign(m.propellers.size(), 1.0);
    act.rudder.assign(m.rudders.size(), 0.0);
    in.act = &act;
    in.env = &es;
    ForceScratch sc;
    sc.resize(m.propellers.size());
    return hull->forces(in, sc)[kSway];
  };
  const double T = base->particulars.draft;
  const double shallow = T / 0.9091, deep = INFINITY, mid = T / 0.5;
  EXPECT_NEAR(sway(*scaled, shallow) / sway(*base, shallow), 2.0, 1e-6);
  EXPECT_NEAR(sway(*scaled, deep) / sway(*base, deep), 1.0, 1e-9);
  EXPECT_NEAR(sway(*scaled, mid) / sway(*base, mid), 1.0, 1e-9);
  fs::remove_all(dir);
  // A column the table does not have is an error naming the parameter.
  p.columns = {"T/h=0.95"};
  EXPECT_THROW(apply_factors(files, {p}, {1.5}), InputError);
}

}  // namespace

namespace {
double cell(const ShipFiles& f, const std::string& table, double x, const std::string& col) {
  for (const auto& t : f.at("hull.xml").tables)
    if (t.name == table)
      for (std::size_t r = 0; r < t.rows(); ++r)
        if (std::abs(std::stod(t.cells[r][0]) - x) < 1e-9)
          return std::stod(t.cells[r][*t.find_col(col)]);
  return NAN;
}
}  // namespace

// rows = taper:A scales row x by 1 + (f - 1) max(0, 1 - |x|/A): the small-angle slope only.
TEST(CalibrationFactors, TaperScalesSmallAnglesOnly) {
  const ShipFiles base = load_ship_files(kSrc + "/config/ships/qflex_lng_base");
  ShipFiles files = base;
  CalibrationParameter p;
  p.name = "yaw_damping_small";
  p.file = "hull.xml";
  p.table = "N_gamma";
  p.columns = {"T/h=0.8333"};
  p.rows = {RowSelect::Kind::Taper, 12.0};
  apply_factors(files, {p}, {2.0});
  for (double g : {-10.0, -6.0, -2.0, 4.0, 8.0}) {
    const double expect = 1.0 + (2.0 - 1.0) * (1.0 - std::abs(g) / 12.0);
    EXPECT_NEAR(cell(files, "N_gamma", g, "T/h=0.8333") / cell(base, "N_gamma", g, "T/h=0.8333"),
                expect, 1e-8)
        << g;
  }
  for (double g : {-30.0, -12.0, 14.0, 90.0})
    EXPECT_DOUBLE_EQ(cell(files, "N_gamma", g, "T/h=0.8333"),
                     cell(base, "N_gamma", g, "T/h=0.8333"));
  EXPECT_DOUBLE_EQ(cell(files, "N_gamma", 6, "T/h=0.9091"), cell(base, "N_gamma", 6, "T/h=0.9091"));
}

// <speed_factor>: an identity table <table>_speed_factor(Fn_h, T/h) is added to the base ship;
// rows = at:V scales that row only, and the ship with it loads.
TEST(CalibrationFactors, SpeedFactorTableIsAddedAndScaledAtOneFroudeNumber) {
  ShipFiles files = load_ship_files(kSrc + "/config/ships/qflex_lng_base");
  SpeedFactorTable sf;
  sf.file = "hull.xml";
  sf.table = "N_gamma";
  sf.fn_h = {0.1, 0.4};
  add_speed_factor_tables(files, {sf});
  EXPECT_THROW(add_speed_factor_tables(files, {sf}), InputError);  // already there: named
  CalibrationParameter p;
  p.name = "yaw_damping_speed";
  p.file = "hull.xml";
  p.table = "N_gamma_speed_factor";
  p.columns = {"T/h=0.8333"};
  p.rows = {RowSelect::Kind::At, 0.4};
  apply_factors(files, {p}, {0.8});
  EXPECT_DOUBLE_EQ(cell(files, "N_gamma_speed_factor", 0.4, "T/h=0.8333"), 0.8);
  EXPECT_DOUBLE_EQ(cell(files, "N_gamma_speed_factor", 0.1, "T/h=0.8333"), 1.0);
  EXPECT_DOUBLE_EQ(cell(files, "N_gamma_speed_factor", 0.4, "T/h=0.9091"), 1.0);
  p.rows = {RowSelect::Kind::At, 0.3};  // no such row: named
  EXPECT_THROW(apply_factors(files, {p}, {0.8}), InputError);
  const fs::path dir =
      fs::temp_directory_path() /
      ("ftsim_calspeed_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  write_ship_files(files, dir.string(), "test");
  EXPECT_NO_THROW(load_ship(dir.string()));
  fs::remove_all(dir);
}
