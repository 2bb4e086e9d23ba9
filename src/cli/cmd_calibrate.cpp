// ftsim calibrate SPEC: fit scale factors of a tabular ship to recorded tests (NLopt), write the
// calibrated ship and its report. ftsim regression [SPEC] [--json]: compare a calibrated ship
// with the recorded tests of the spec, one row per case, within the stated tolerances.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "ftsim/analysis/calibration.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "regression_records.hpp"

namespace {

struct CalibrateArgs {
  std::string spec;
  int threads = 2;
  bool quiet = false;
  std::string output;
  std::vector<double> exclude_speed;
  bool no_identifiability = false;
};

const ftsim::cli::Registrar kCalibrate("calibrate", [](CLI::App& app) {
  auto args = std::make_shared<CalibrateArgs>();
  auto* s = app.add_subcommand("calibrate", "Calibrate a ship against recorded tests (spec file)");
  s->add_option("spec", args->spec, "calibration spec (e.g. config/calibration/qflex_lng.xml)")
      ->required();
  s->add_option("--threads", args->threads, "stages fitted in parallel (default 2)");
  s->add_flag("--quiet", args->quiet, "no per-evaluation log");
  s->add_option("--output", args->output,
                "write the calibrated ship (and its calibration_report.md) into this folder "
                "instead of the spec's output_ship, e.g. to compare it with the committed one");
  s->add_option("--exclude-speed", args->exclude_speed,
                "leave-one-speed-out: do not fit the targets at this speed (kn); the report "
                "shows them as predictions (use with --output)")
      ->expected(1);
  s->add_flag("--no-identifiability", args->no_identifiability,
              "skip the Jacobian / singular-value analysis (2 x parameters runs per stage)");
  s->callback([args] {
    using namespace ftsim::analysis;
    const CalibrationSpec spec = read_calibration_spec(args->spec);
    CalibrateOptions o;
    o.threads = args->threads;
    o.progress = args->quiet ? nullptr : &std::cerr;
    o.output_dir = args->output;
    if (!args->exclude_speed.empty()) {
      if (args->output.empty())
        throw ftsim::InputError(
            "--exclude-speed writes a different ship: give --output DIR so that the spec's "
            "output_ship is not overwritten");
      o.exclude_speed_kn = args->exclude_speed[0];
    }
    o.identifiability = !args->no_identifiability;
    const CalibrationResult res = calibrate(spec, o);
    std::cout << report_markdown(spec, res, o);
    const std::string out = args->output.empty() ? spec.output_ship : args->output;
    std::cout << "\nwrote " << out
              << " (ship, calibration_factors.csv, calibration_report.md/.csv) in "
              << std::lround(res.seconds) << " s\n";
  });
});

struct RegressionArgs {
  std::string spec = "config/calibration/qflex_lng.xml";
  std::string ship;
  std::vector<double> predict_kn;
  bool json = false;
  std::string records, junit;
  CLI::Option* spec_opt = nullptr;
};

/// Predictions at speeds without recorded data: for each stage (depth), the self-propulsion
/// rate and the 20/5 zigzag KPIs (first/second overshoot, Nomoto K, T) at each speed.
void print_predictions(const ftsim::analysis::CalibrationSpec& spec, const std::string& ship_dir,
                       const std::vector<double>& speeds, bool json) {
  using namespace ftsim::analysis;
  const auto ship = ftsim::load_ship(ship_dir.empty() ? spec.output_ship : ship_dir);
  nlohmann::json j = nlohmann::json::array();
  std::string text;  // printed when every prediction has run
  if (!json)
    text =
        "UKC%   speed_kn  rps_model  rpm_full  overshoot1_deg  overshoot2_deg  K_model_1/s  "
        "T_model_s   (20/5 zigzag, starboard first; model-scale values by Froude scaling)\n";
  for (const auto& st : spec.stages) {
    CalibrationStage p = st;
    p.targets.clear();
    for (double v : speeds) {
      CalibrationTarget t;
      t.speed_kn = v;
      t.tolerance = 1;
      t.recorded = NAN;
      t.kind = TargetKind::SelfPropulsion;
      p.targets.push_back(t);
      t.rudder_deg = 20;
      t.heading_deg = 5;
      for (TargetKind k : {TargetKind::Overshoot1, TargetKind::Overshoot2, TargetKind::NomotoK,
                           TargetKind::NomotoT}) {
        t.kind = k;
        p.targets.push_back(t);
      }
    }
    const auto r = evaluate_stage(*ship, spec, p);
    for (std::size_t i = 0; i < speeds.size(); ++i) {
      const double* v = nullptr;
      double vals[5];
      for (int k = 0; k < 5; ++k) vals[k] = r[5 * i + static_cast<std::size_t>(k)].simulated;
      v = vals;
      if (!std::isfinite(v[0]))
        throw ftsim::InputError("--predict " + std::to_string(speeds[i]) +
                                " kn: the ship has no self-propulsion rate for this speed at UKC " +
                                std::to_string(st.ukc_pct) +
                                " % (beyond what its propellers reach); give speeds the ship "
                                "sails");
      if (json) {
        auto num = [](double x) {
          return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
        };
        j.push_back({{"ukc_pct", st.ukc_pct},
                     {"speed_kn", speeds[i]},
                     {"rps_model", num(v[0])},
                     {"rpm_full", num(v[0] / std::sqrt(spec.scale) * 60)},
                     {"first_overshoot_deg", num(v[1])},
                     {"second_overshoot_deg", num(v[2])},
                     {"K_model_per_s", num(v[3])},
                     {"T_model_s", num(v[4])}});
      } else {
        char line[256];
        std::snprintf(line, sizeof line, "%-6g %8g %10.4g %9.4g %15.3g %15.3g %12.4g %10.4g\n",
                      st.ukc_pct, speeds[i], v[0], v[0] / std::sqrt(spec.scale) * 60, v[1], v[2],
                      v[3], v[4]);
        text += line;
      }
    }
  }
  std::cout << text;
  if (json) std::cout << nlohmann::json{{"spec", spec.file}, {"predictions", j}}.dump(2) << "\n";
}

const ftsim::cli::Registrar kRegression("regression", [](CLI::App& app) {
  auto args = std::make_shared<RegressionArgs>();
  auto* s =
      app.add_subcommand("regression",
                         "Compare the calibrated ship with the recorded tests (case, recorded, "
                         "simulated, error, tolerance)");
  args->spec_opt = s->add_option("spec", args->spec,
                                 "calibration spec (default config/calibration/qflex_lng.xml)");
  s->add_option("--ship", args->ship, "ship folder to test (default: the spec's output ship)");
  s->add_flag("--json", args->json, "JSON output");
  s->add_option("--records", args->records,
                "instead of the spec: every record of this folder (calibration specs *.xml, "
                "records.lst of time series replayed with its replay_mapping.txt) against --ship; "
                "exit 4 if a case fails");
  s->add_option("--junit", args->junit,
                "with --records: JUnit XML, one testcase per record and "
                "quantity");
  s->add_option("--predict", args->predict_kn,
                "instead of the recorded cases: predictions at these speeds (kn), e.g. "
                "--predict 11 13 16");
  s->callback([args] {
    using namespace ftsim::analysis;
    if (!args->records.empty()) {
      if (args->spec_opt->count() > 0 || !args->predict_kn.empty())
        throw ftsim::InputError("--records takes no spec and no --predict");
      ftsim::cli::exit_code() =
          ftsim::cli::records_regression(args->records, args->ship, args->junit, args->json);
      return;
    }
    if (!args->junit.empty()) throw ftsim::InputError("--junit needs --records");
    const CalibrationSpec spec = read_calibration_spec(args->spec);
    if (!args->predict_kn.empty()) {
      for (double v : args->predict_kn)
        if (!(v > 0) || !std::isfinite(v))
          throw ftsim::InputError("--predict speeds must be positive");
      print_predictions(spec, args->ship, args->predict_kn, args->json);
      return;
    }
    const auto rows = regression(spec, args->ship);
    int failed = 0;
    for (const auto& r : rows) failed += r.within() ? 0 : 1;
    if (args->json) {
      nlohmann::json j = nlohmann::json::array();
      for (const auto& r : rows)
        j.push_back(
            {{"stage", r.stage},
             {"ukc_pct", r.ukc_pct},
             {"kind", target_kind_name(r.target.kind)},
             {"case", r.target.label},
             {"recorded", r.target.recorded},
             {"simulated", std::isfinite(r.simulated) ? nlohmann::json(r.simulated) : nullptr},
             {"error", std::isfinite(r.simulated) ? nlohmann::json(r.error()) : nullptr},
             {"tolerance", r.target.tolerance},
             {"tolerance_type", r.target.relative ? "relative" : "absolute"},
             {"within", r.within()}});
      std::cout << nlohmann::json{{"spec", spec.file}, {"cases", j}, {"failed", failed}}.dump(2)
                << "\n";
    } else {
      std::cout << std::left << std::setw(7) << "UKC%" << std::setw(17) << "target" << std::setw(16)
                << "case" << std::right << std::setw(10) << "recorded" << std::setw(11)
                << "simulated" << std::setw(10) << "error" << std::setw(10) << "tolerance"
                << "  ok\n";
      for (const auto& r : rows) {
        char err[32], tol[32], sim[32];
        if (std::isfinite(r.simulated)) {
          std::snprintf(sim, sizeof sim, "%.4g", r.simulated);
          if (r.target.relative)
            std::snprintf(err, sizeof err, "%+.1f%%", 100 * r.error());
          else
            std::snprintf(err, sizeof err, "%+.2f", r.error());
        } else {
          std::snprintf(sim, sizeof sim, "n/a");
          std::snprintf(err, sizeof err, "n/a");
        }
        if (r.target.relative)
          std::snprintf(tol, sizeof tol, "%.0f%%", 100 * r.target.tolerance);
        else
          std::snprintf(tol, sizeof tol, "%.2f", r.target.tolerance);
        std::cout << std::left << std::setw(7) << r.ukc_pct << std::setw(17)
                  << target_kind_name(r.target.kind) << std::setw(16) << r.target.label
                  << std::right << std::setw(10) << r.target.recorded << std::setw(11) << sim
                  << std::setw(10) << err << std::setw(10) << tol << "  "
                  << (r.within() ? "yes" : "NO") << "\n";
      }
      std::cout << rows.size() - static_cast<std::size_t>(failed) << "/" << rows.size()
                << " cases within tolerance\n";
    }
    if (failed) ftsim::cli::exit_code() = 1;
  });
});

}  // namespace
