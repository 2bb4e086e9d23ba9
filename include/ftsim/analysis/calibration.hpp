#pragma once
// Calibration of a tabular ship against recorded tests (`ftsim calibrate SPEC`) and the
// recorded-test regression (`ftsim regression`).
//
// A calibration spec (docs/calibration.md, e.g. config/calibration/qflex_lng.xml) names a base
// ship, the ship to write, the model scale of the recorded data, and one or more STAGES. A stage
// is one water depth (UKC in % of the draft): its PARAMETERS are scale factors on named tables
// of the ship files, restricted to given T/h columns (e.g. X_beta at T/h=0.5 = the resistance at
// h/T = 2.0), and its TARGETS are recorded values at that depth:
//   self_propulsion  propeller rate (rps, model scale) at a speed                  thesis 6.6.1
//   overshoot1/2     1st/2nd overshoot (deg) of an a/b zigzag                       thesis 6.6.2
//   nomoto_K/T       Nomoto K (1/s) and T (s, model scale) identified from an a/b zigzag with
//                    identify_nomoto (thesis 5.2.2.2, 6.7.1)
// Model-scale values are compared with the full-scale simulation by Froude scaling only
// (lambda = scale): rps_m = rps_f sqrt(lambda), K_m = K_f sqrt(lambda), T_m = T_f / sqrt(lambda)
// (thesis 7.4.1). Each stage is fitted with NLopt (derivative-free) minimising
// sum_i w_i (error_i / tolerance_i)^2; stages touch disjoint columns, so they run in parallel.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/model/ship_model.hpp"

namespace ftsim::analysis {

/// nomoto_K_ratio / nomoto_T_ratio: the speed trend of the nondimensional K' = K L/U and
/// T' = T U/L, K'(speed) / K'(ref_speed) of the same zigzag (thesis 6.7: how K' and T' change with
/// speed in shallow water); no extra runs (the zigzags at both speeds are the K/T targets' ones).
enum class TargetKind {
  SelfPropulsion,
  Overshoot1,
  Overshoot2,
  NomotoK,
  NomotoT,
  NomotoKRatio,
  NomotoTRatio
};

struct CalibrationTarget {
  TargetKind kind = TargetKind::SelfPropulsion;
  std::string label;        // e.g. "+20/5 8 kn"
  double speed_kn = 0;      // full-scale approach speed (kn)
  double rudder_deg = 0;    // zigzag a (deg); 0 for self-propulsion
  double heading_deg = 0;   // zigzag b (deg)
  double ref_speed_kn = 0;  // the *_ratio kinds: the reference speed (kn)
  int side = +1;            // first rudder order: +1 starboard, -1 port
  double recorded = 0;      // recorded value, MODEL scale units (rps, deg, 1/s, s)
  double weight = 1;
  double tolerance = 0;   // > 0
  bool relative = false;  // tolerance is a fraction of the recorded value
  SourceLocation where;
};

/// Which rows of a table a parameter scales (the `rows` cell of the parameters table):
///   all        every row (default)
///   taper:A    row x scaled by 1 + (f - 1) max(0, 1 - |x| / A) (x = the first column): the
///              factor at x = 0 fading to 1 at |x| = A, e.g. the small-angle slope of N_gamma
///   at:V       only the row whose first column is V (e.g. Fn_h=0.35 of a speed factor table)
struct RowSelect {
  enum class Kind { All, Taper, At };
  Kind kind = Kind::All;
  double value = 0;
};

struct CalibrationParameter {
  std::string name;
  std::string file;                  // ship-folder file holding the table(s), e.g. hull.xml
  std::string table;                 // every table of this name in the file is scaled
  std::vector<std::string> columns;  // column names to scale, e.g. "T/h=0.5"
  RowSelect rows;
  double lower = 0.2, upper = 5.0, initial = 1.0;
  SourceLocation where;
};

/// <speed_factor file="hull.xml" table="N_gamma" Fn_h="0.15 0.35"/>: before fitting, the base
/// ship's file gets a table <table>_speed_factor (docs/tabular_model.md) with one row per Fn_h
/// value and the T/h columns of <table>, all 1 (the Froude-similar model); parameters may then
/// scale its rows (rows = at:V) to give the table a depth-Froude-number dependence.
struct SpeedFactorTable {
  std::string file, table;
  std::vector<double> fn_h;
  SourceLocation where;
};

struct CalibrationStage {
  std::string name;
  double ukc_pct = 0;  // water depth = T (1 + ukc/100)
  std::vector<CalibrationParameter> parameters;
  std::vector<CalibrationTarget> targets;
};

struct CalibrationSpec {
  std::string file;
  std::string name;
  std::string base_ship;    // folder (resolved against the spec's folder)
  std::string output_ship;  // folder written by calibrate (and tested by regression)
  std::string report;       // markdown report path (a .csv with the same stem is written too)
  double scale = 1;         // lambda of the recorded data
  std::string algorithm = "LN_BOBYQA";
  int max_evaluations = 100;
  double rel_tolerance = 1e-3;  // stopping tolerance on the parameters
  std::optional<double> dt;     // integration step (s); default: default_dt(ship)
  int zigzag_executes = 5;
  /// Weight of the prior sum_k (ln f_k)^2 added to every stage's cost: it picks one point in a
  /// flat valley of the targets (the combinations they cannot separate) deterministically.
  double prior_weight = 0;
  std::vector<SpeedFactorTable> speed_factors;
  std::vector<CalibrationStage> stages;
};

CalibrationSpec read_calibration_spec(const std::string& path);
std::string target_kind_name(TargetKind k);

/// The ship files of `base_dir` (ship.xml and every file it references) with the parameters'
/// factors applied, as file name -> parsed section.
using ShipFiles = std::map<std::string, io::XmlSection>;
ShipFiles load_ship_files(const std::string& base_dir);
void apply_factors(ShipFiles& files, const std::vector<CalibrationParameter>& params,
                   const std::vector<double>& factors);
/// The ship of `files` as if they were the folder `dir` (nothing is read or written: a file
/// ship.xml references that is not in `files` is an InputError naming it in `dir`).
std::shared_ptr<const ShipModel> ship_from_files(const ShipFiles& files, const std::string& dir);
/// Write the files into dir (created if needed), each with the header comment.
void write_ship_files(const ShipFiles& files, const std::string& dir, const std::string& header);

struct TargetResult {
  CalibrationTarget target;
  std::string stage;
  double ukc_pct = 0;
  double simulated = 0;  // model-scale units; NaN if the run did not define it
  double error() const;  // simulated - recorded (absolute) or relative (fraction) if relative
  bool within() const;
};

/// Simulate every target of a stage with `ship` (runs shared between targets of the same
/// manoeuvre and speed; with jobs > 1 the distinct runs go on that many threads, same results).
std::vector<TargetResult> evaluate_stage(const ShipModel& ship, const CalibrationSpec& spec,
                                         const CalibrationStage& stage, int jobs = 1);
/// Weighted cost sum w (error / tolerance)^2 (NaN results cost 1e6 each).
double calibration_cost(const std::vector<TargetResult>& r);

/// Local identifiability of a stage's factors: the singular values of the Jacobian of the
/// normalised residuals sqrt(w_i) e_i / tol_i with respect to ln f_k at the fit (central
/// differences), and for the smallest ones the factor combination (right singular vector) the
/// targets cannot pin down. `all_cases` uses every target of the stage with weight 1, i.e. what
/// the recorded cases that are not fitted would add.
struct Identifiability {
  std::vector<double> singular_fitted, singular_all_cases;
  std::vector<std::vector<double>> weakest_fitted;  // unit vectors over the stage's factors
};

struct StageFit {
  std::string stage;
  std::vector<double> factors;
  double cost_before = 0, cost_after = 0;
  int evaluations = 0;
  std::vector<TargetResult> before, after;
  Identifiability identifiability;
};

struct CalibrationResult {
  std::vector<StageFit> stages;
  double seconds = 0;
};

struct CalibrateOptions {
  int threads = 2;
  std::ostream* progress = nullptr;
  /// Folder of the calibrated ship (default: the spec's output_ship); the report is written
  /// into it as calibration_report.md when this is given.
  std::string output_dir;
  /// Leave-one-speed-out: targets at this speed (kn) get weight 0 (predicted, not fitted).
  std::optional<double> exclude_speed_kn;
  bool identifiability = true;
};

/// Fit every stage (stages are independent: a spec holding one stage fits it exactly as in the
/// whole spec), in memory: nothing is written. StageFit::after is left empty.
CalibrationResult fit_calibration(const CalibrationSpec& spec, const CalibrateOptions& options);
/// The base ship with every stage's factors, and calibration_factors.csv, into `out_dir`.
void write_calibrated_ship(const CalibrationSpec& spec, const CalibrationResult& fitted,
                           const std::string& out_dir);
/// Fit every stage, write the calibrated ship (output_ship) and the report. `threads` > 1 runs
/// stages in parallel. progress: optional log stream.
CalibrationResult calibrate(const CalibrationSpec& spec, int threads, std::ostream* progress);
CalibrationResult calibrate(const CalibrationSpec& spec, const CalibrateOptions& options);
/// Factors are written rounded to this many decimals (the ship is exactly what the header says).
inline constexpr int kFactorDecimals = 4;

/// Evaluate every target of the spec with the ship in `ship_dir` (default: the output ship).
std::vector<TargetResult> regression(const CalibrationSpec& spec, const std::string& ship_dir = "");

/// Report table (markdown) and CSV rows for results (before optional).
std::string report_markdown(const CalibrationSpec& spec, const CalibrationResult& res);
std::string report_markdown(const CalibrationSpec& spec, const CalibrationResult& res,
                            const CalibrateOptions& options);
/// Adds the identity speed factor tables of the spec to the base ship's files.
void add_speed_factor_tables(ShipFiles& files, const std::vector<SpeedFactorTable>& tables);
std::string results_csv(const std::vector<TargetResult>& after,
                        const std::vector<TargetResult>* before = nullptr);

}  // namespace ftsim::analysis
