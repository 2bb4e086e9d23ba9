#pragma once
// Fit of a ship's coefficients to free-running records by output error over the time series
// (`ftsim fit SPEC.xml`, docs/fit.md).
//
// Multiple shooting: every record is cut into segments of `segment` seconds (one segment
// starting every `segment_every` seconds, segments crossing a gap in the record or slower than
// `min_speed` left out); each segment is replayed (analysis/replay.hpp: recorded rudder and
// propeller rate) from the MEASURED state at its start, and the residuals are the simulated minus
// measured u, v, r and heading at every record sample of the segment, divided by the stated noise
// levels. The parameters are factors f_k on MMG coefficients (`mmg_hull.Yv`: the coefficient Yv
// of every <component type="mmg_hull"> of ship.xml) or on tables (`hull.xml:N_gamma` with
// columns, the factors of `ftsim calibrate`); Ceres minimises over x_k = ln f_k within
// [ln lower, ln upper] with the weak prior residuals sqrt(prior_weight) x_k (towards the base
// ship), Jacobians by forward or central differences in x. The ship is rebuilt in memory for
// every trial point (load_ship from edited sections): nothing is written during a fit.
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "ftsim/analysis/calibration.hpp"
#include "ftsim/analysis/replay.hpp"

namespace ftsim::analysis {

struct FitParameter {
  std::string name;
  /// MMG coefficient: the <component> type and the coeff name (table empty).
  std::string component, coeff;
  /// Tabular factor (as in calibrate): file, table, columns, rows.
  std::optional<CalibrationParameter> table;
  double lower = 0.2, upper = 5, initial = 1;
  SourceLocation where;
  std::string target() const;  // "mmg_hull.Yv" or "hull.xml:N_gamma"
};

struct FitRecord {
  std::string file;      // resolved against the spec's folder
  std::string label;     // the file's stem
  bool holdout = false;  // replayed before/after only, never fitted
  SourceLocation where;
};

struct FitSpec {
  std::string file, name;
  std::string base_ship, output_ship;
  std::string mapping_file;
  RecordMapping mapping;
  std::vector<FitParameter> parameters;
  std::vector<FitRecord> records;
  double segment_s = 5, segment_every_s = 20, min_speed = 0.1;  // s, s, m/s
  double noise_u = 0.01, noise_v = 0.005, noise_r = 0.2 * 3.14159265358979323846 / 180,
         noise_heading = 0.5 * 3.14159265358979323846 / 180;  // SI (m/s, rad/s, rad)
  bool fit_heading = true;
  double prior_weight = 0.01;
  std::optional<double> dt;  // integration tick (s) of segments and replays
  int max_iterations = 30;
  bool central = false;  // central differences (else forward)
  double step = 1e-4;    // difference step in ln f
  bool leave_one_out = true;
  /// Leave-one-record-out: 0 = one Gauss-Newton step from the optimum without the record's
  /// residuals (the linearised refit, no extra runs); N > 0 = a Ceres refit of N iterations
  /// warm-started from the optimum.
  int loo_iterations = 0;
};

/// Strict reader: unknown fields and misspellings are named InputErrors (file:line, did you
/// mean), as are bad bounds, unknown targets, missing record files, a missing mapping.
FitSpec read_fit_spec(const std::string& path);

/// The base ship's files with the factors applied (MMG coefficients and tables).
ShipFiles fitted_files(const FitSpec& spec, const ShipFiles& base, const std::vector<double>& f);

struct FitRecordResult {
  std::string label, file;
  bool holdout = false;
  int segments = 0;
  ReplayErrors before, after;       // whole-record replay with the base / fitted ship
  std::optional<ReplayErrors> loo;  // replay with the ship refitted without this record
  std::vector<double> loo_factors;
};

struct FitResult {
  std::vector<double> initial, factors;    // f_k
  double cost_before = 0, cost_after = 0;  // 0.5 sum of squared weighted residuals + prior
  int iterations = 0, segments = 0, residuals = 0, evaluations = 0;
  std::string termination;
  /// Identifiability at the optimum: singular values of the weighted Jacobian d res / d ln f
  /// (largest first), the right singular vectors (columns over parameters, same order), the
  /// correlation matrix of ln f from (J^T J)^-1 (prior included).
  std::vector<double> singular;
  std::vector<std::vector<double>> singular_vectors;
  std::vector<std::vector<double>> correlation;
  std::vector<FitRecordResult> records;
  std::string wind_note;
  double seconds = 0;
};

struct FitOptions {
  std::ostream* progress = nullptr;
  int threads = 2;
  bool leave_one_out = true;  // and the spec's leave_one_out
  /// Only evaluate the cost and the identifiability at these factors (no optimisation).
  std::optional<std::vector<double>> evaluate_at;
  bool replays = true;  // whole-record replays before/after
};

FitResult fit(const FitSpec& spec, const FitOptions& options = {});

/// The cost (as FitResult::cost_after) of the spec's fit records at factors f.
double fit_cost(const FitSpec& spec, const std::vector<double>& f, int threads = 2);

nlohmann::json fit_report_json(const FitSpec& spec, const FitResult& r);
std::string fit_report_markdown(const FitSpec& spec, const FitResult& r);
/// Fitted ship (output_dir), fit_report.json and fit_report.md into it.
void write_fit(const FitSpec& spec, const FitResult& r, const std::string& output_dir);

}  // namespace ftsim::analysis
