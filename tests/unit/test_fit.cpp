// ftsim fit (analysis/fit.hpp): a synthetic record made with known perturbed coefficients and
// noise is fitted back (recovery within stated tolerances); bad specs are named input errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "ftsim/analysis/fit.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "ftsim/sim/simulation.hpp"

namespace fs = std::filesystem;
using namespace ftsim;
using namespace ftsim::analysis;

namespace {

const std::string kShip = "config/ships/esso_osaka_model";
const std::string kMapping = "config/records/esso_osaka/replay_mapping.txt";

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("ftsim_fit_" + std::to_string(getpid()));
  fs::create_directories(d);
  return d;
}

/// Rudder sine of 25 deg, period 30 s, on a 10 rps propeller with a step to 8 rps.
class RichPilot : public Pilot {
 public:
  void update(const Measurement& m, double, Commands& cmd) override {
    for (auto& d : cmd.rudder) d = units::deg(25) * std::sin(2 * units::pi * m.t / 30);
    for (auto& n : cmd.rps) n = m.t < 80 ? 10.0 : 8.0;
  }
};

/// The base Esso ship with coeff `name` of <component type=...> multiplied (an independent
/// edit of the parsed files, not fit.cpp's).
std::shared_ptr<const ShipModel> perturbed_ship(
    const std::vector<std::tuple<std::string, std::string, double>>& edits) {
  ShipFiles files = load_ship_files(kShip);
  for (const auto& [type, name, f] : edits)
    for (auto& s : files.at("ship.xml").sections)
      if (s.attribute("type") == type)
        for (auto& c : s.coeffs)
          if (c.name == name) c.value = std::to_string(std::stod(c.value) * f);
  return load_ship(kShip + "/ship.xml", files.at("ship.xml"),
                   [&](const std::string& n) { return files.at(n); });
}

/// A 160 s record of `ship` at 10 Hz in the FRT-DS-ESSO columns, with Gaussian noise.
std::string write_synthetic_record(const ShipModel& ship, const fs::path& csv, double su, double sv,
                                   double sr_deg, double sh_deg) {
  const auto env = make_environment(EnvironmentSpec{}, ship.particulars);
  SimConfig cfg;
  cfg.dt = 0.05;
  cfg.output_every = 2;
  cfg.t_max = 160;
  cfg.record_forces = false;
  InitialCondition init;
  init.state.nu[kSurge] = 0.45;
  init.actuators.rudder.assign(ship.rudders.size(), 0.0);
  init.actuators.rps.assign(ship.propellers.size(), 10.0);
  RichPilot pilot;
  const Trajectory tr = Simulation(ship, *env, cfg).run(init, pilot).trajectory;
  std::mt19937 gen(20201014);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::ofstream o(csv);
  o << "t [s],x_position_mid [m],u_velo [m/s],y_position_mid [m],vm_velo [m/s],psi_hat [rad],"
       "r_angvelo [rad/s],n_prop [rps],delta_rudder [rad],wind_velo_true [m/s],"
       "wind_dir_true [rad]\n";
  o.precision(12);
  const auto t = tr.col("time"), x = tr.col("x"), y = tr.col("y"), h = tr.col("heading"),
             u = tr.col("u"), v = tr.col("v"), r = tr.col("r"), d = tr.col("rudder1"),
             n = tr.col("n1");
  for (const auto& row : tr.rows)
    o << row[t] << "," << row[x] << "," << row[u] + su * n01(gen) << "," << row[y] << ","
      << row[v] + sv * n01(gen) << "," << units::deg(row[h] + sh_deg * n01(gen)) << ","
      << units::deg(row[r] + sr_deg * n01(gen)) << "," << row[n] / 60 << "," << units::deg(row[d])
      << ",0,0\n";
  return csv.string();
}

std::string spec_text(const std::string& record, const std::string& params,
                      const std::string& extra = "") {
  return "<fit name=\"synthetic\">\n"
         "  <coeff name=\"base_ship\" type=\"string\" value=\"" +
         fs::absolute(kShip).string() +
         "\"/>\n"
         "  <coeff name=\"output_ship\" type=\"string\" value=\"out_ship\"/>\n"
         "  <coeff name=\"mapping\" type=\"string\" value=\"" +
         fs::absolute(kMapping).string() +
         "\"/>\n"
         "  <coeff name=\"segment\" unit=\"s\" value=\"5\"/>\n"
         "  <coeff name=\"segment_every\" unit=\"s\" value=\"5\"/>\n"
         "  <coeff name=\"noise_u\" unit=\"m/s\" value=\"0.005\"/>\n"
         "  <coeff name=\"noise_v\" unit=\"m/s\" value=\"0.0025\"/>\n"
         "  <coeff name=\"noise_r\" unit=\"deg/s\" value=\"0.1\"/>\n"
         "  <coeff name=\"noise_heading\" unit=\"deg\" value=\"0.25\"/>\n"
         "  <coeff name=\"prior_weight\" value=\"0.01\"/>\n"
         "  <coeff name=\"dt\" unit=\"s\" value=\"0.05\"/>\n"
         "  <coeff name=\"max_iterations\" value=\"20\"/>\n" +
         extra +
         "  <table name=\"parameters\">\n"
         "    <col name=\"name\" type=\"string\"/><col name=\"target\" type=\"string\"/>"
         "<col name=\"lower\"/><col name=\"upper\"/><col name=\"initial\"/>\n" +
         params +
         "  </table>\n"
         "  <table name=\"records\">\n"
         "    <col name=\"file\" type=\"string\"/><col name=\"role\" type=\"string\"/>\n"
         "    <row>" +
         record +
         "; fit</row>\n"
         "  </table>\n"
         "</fit>\n";
}

const std::string kParams =
    "    <row>Yv; mmg_hull.Yv; 0.3; 3; 1</row>\n"
    "    <row>Nr; mmg_hull.Nr; 0.3; 3; 1</row>\n"
    "    <row>f_alpha; mmg_rudder.f_alpha; 0.3; 3; 1</row>\n";

std::string write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p.string();
}

}  // namespace

TEST(Fit, RecoversPerturbedCoefficientsFromASyntheticRecord) {
  // Truth: Y'_v x 0.8, N'_r x 1.25, f_alpha x 1.15 (a 15-25 % error of the empirical formulas).
  // Noise-free record: the fit from the base ship recovers each factor within 1 % and the cost
  // falls by three orders of magnitude (a wrong residual sign, a restart from the wrong state or
  // a factor applied to the wrong coefficient fails it).
  const fs::path dir = temp_dir();
  const auto truth = perturbed_ship(
      {{"mmg_hull", "Yv", 0.8}, {"mmg_hull", "Nr", 1.25}, {"mmg_rudder", "f_alpha", 1.15}});
  const std::string csv = write_synthetic_record(*truth, dir / "synthetic.csv", 0, 0, 0, 0);
  const FitSpec spec = read_fit_spec(write(dir / "fit.xml", spec_text(csv, kParams)));
  FitOptions o;
  o.leave_one_out = false;
  if (std::getenv("FTSIM_FIT_DEBUG")) o.progress = &std::cerr;
  const FitResult r = fit(spec, o);
  ASSERT_EQ(r.factors.size(), 3u);
  EXPECT_NEAR(r.factors[0], 0.8, 0.01 * 0.8);
  EXPECT_NEAR(r.factors[1], 1.25, 0.01 * 1.25);
  EXPECT_NEAR(r.factors[2], 1.15, 0.01 * 1.15);
  EXPECT_LT(r.cost_after, 1e-3 * r.cost_before);
  EXPECT_EQ(r.segments, 32);
  ASSERT_EQ(r.singular.size(), 3u);
  EXPECT_GT(r.singular.back(), 0.0);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(r.correlation[k][k], 1.0, 1e-9);
  ASSERT_EQ(r.records.size(), 1u);
  EXPECT_LT(r.records[0].after.rmse_r_deg_s, 0.1 * r.records[0].before.rmse_r_deg_s);

  // With Gaussian noise at the spec's levels on u, v, r and heading, the segments restart from
  // NOISY measured states (errors in variables): the factors move towards the truth (each
  // within 15 %, against 15-25 % at the start) and the cost falls, but the noise of the
  // initial states biases the estimate (measured: Y'_v 0.89, f_alpha 1.085): a known limit of
  // multiple shooting from measured states, which the docs state.
  const std::string noisy =
      write_synthetic_record(*truth, dir / "noisy.csv", 0.005, 0.0025, 0.1, 0.25);
  const FitResult n = fit(read_fit_spec(write(dir / "noisy.xml", spec_text(noisy, kParams))), o);
  fs::remove_all(dir);
  EXPECT_NEAR(n.factors[0], 0.8, 0.15 * 0.8);
  EXPECT_NEAR(n.factors[1], 1.25, 0.15 * 1.25);
  EXPECT_NEAR(n.factors[2], 1.15, 0.15 * 1.15);
  EXPECT_LT(n.cost_after, n.cost_before);
}

TEST(Fit, BadSpecsAreNamedInputErrors) {
  const fs::path dir = temp_dir();
  const std::string csv =
      fs::absolute("../shared/data/esso_osaka/berthing/berthing_12-Nov-2020_13_37_05.csv").string();
  auto expect_error = [&](const std::string& text, const std::string& needle) {
    const std::string p = write(dir / "bad.xml", text);
    try {
      read_fit_spec(p);
      ADD_FAILURE() << "no error for " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.xml"), std::string::npos) << e.what();
    }
  };
  // The good spec reads.
  EXPECT_NO_THROW(read_fit_spec(write(dir / "good.xml", spec_text(csv, kParams))));
  // Unknown field, with the near miss.
  expect_error(spec_text(csv, kParams, "  <coeff name=\"segmnet\" unit=\"s\" value=\"5\"/>\n"),
               "did you mean 'segment'");
  // A coefficient the component does not have.
  expect_error(spec_text(csv, "    <row>Yv; mmg_hull.Yvv; 0.3; 3; 1</row>\n"), "did you mean 'Yv'");
  // A component the ship does not have.
  expect_error(spec_text(csv, "    <row>Yv; mmg_hul.Yv; 0.3; 3; 1</row>\n"),
               "did you mean 'mmg_hull'");
  // A target of neither form.
  expect_error(spec_text(csv, "    <row>Yv; Yv; 0.3; 3; 1</row>\n"), "COMPONENT.COEFF");
  // Bounds.
  expect_error(spec_text(csv, "    <row>Yv; mmg_hull.Yv; 3; 0.3; 1</row>\n"), "lower <= initial");
  expect_error(spec_text(csv, "    <row>Yv; mmg_hull.Yv; 0.5; 3; 0.2</row>\n"), "lower <= initial");
  // The same parameter twice.
  expect_error(spec_text(csv,
                         "    <row>Yv; mmg_hull.Yv; 0.3; 3; 1</row>\n"
                         "    <row>Yv; mmg_hull.Nr; 0.3; 3; 1</row>\n"),
               "given twice");
  // A missing record, a bad role, a bad noise level, a bad derivative scheme.
  expect_error(spec_text("/nonexistent/record.csv", kParams), "not found");
  {
    std::string t = spec_text(csv, kParams);
    t.replace(t.find("; fit</row>"), 11, "; fitt</row>");
    expect_error(t, "role must be fit or holdout");
  }
  expect_error(spec_text(csv, kParams, "  <coeff name=\"step\" value=\"0\"/>\n"),
               "step must be > 0");
  expect_error(
      spec_text(csv, kParams, "  <coeff name=\"derivatives\" type=\"string\" value=\"ad\"/>\n"),
      "forward or central");
  // A table target without columns.
  expect_error(spec_text(csv, "    <row>t; hull.xml:X_beta; 0.3; 3; 1</row>\n"),
               "needs the columns to scale");
  // No fit records.
  {
    std::string t = spec_text(csv, kParams);
    t.replace(t.find("; fit</row>"), 11, "; holdout</row>");
    expect_error(t, "no record with role fit");
  }
  // Wrong root.
  expect_error("<calibration/>\n", "fit");
  fs::remove_all(dir);
}
