#pragma once
// The PMTC-vs-FuzzyTC study of thesis 7.7.3.2 (Tables 7.8, 7.9): run each scenario, reduce it to
// the Table 7.9 quantities (mean and max cross-track error of the midship in m and in ship
// breadths B, mean and max |rudder|, RunFreq, CPU time), and per environment select the PMTC
// setting with the smallest maximum cross-track error, as the thesis did (7.7.2.2).
#include <string>
#include <vector>

#include "ftsim/scenario/run_plan.hpp"

namespace ftsim::study {

struct StudyRun {
  std::string scenario;     // file
  std::string name;         // scenario name
  std::string environment;  // group: the scenario name without the controller suffix
  std::string controller;   // "PMTC 1".."PMTC 3" (VOLG_BAAN, PMTC_Setting) or "FuzzyTC" (other)
  bool is_pmtc = false;
  double beam = 0;                             // m
  double mean_xte = 0, max_xte = 0;            // m, |cross_track| over the output rows
  double mean_rudder = 0, max_rudder = 0;      // deg, |rudder 1|
  double run_freq = 0;                         // Hz (1 / control period)
  double cpu_s = 0, wall_s = 0, sailed_s = 0;  // s
  std::string end_reason;
  int bank_contacts = 0, groundings = 0;
  std::vector<double> t, xte, rudder, rpm;  // time histories (s, m, deg, rpm)
  bool completed() const {
    return end_reason == "end of track" && bank_contacts == 0 && groundings == 0;
  }
};

/// Run one scenario file (pilot threads: jobs) and reduce it. out_dir non-empty: also write the
/// run (trajectory.csv, summary.json, events.csv) there.
StudyRun run_study_case(const std::string& scenario, int jobs = 1, const std::string& out_dir = "");

/// Reduce a finished run of scenario sc (CPU and wall time of the run given).
StudyRun reduce_run(const Scenario& sc, const RunOutput& o, double cpu_s = 0, double wall_s = 0);

/// Index of the PMTC run with the smallest max cross-track error in `environment`, or -1.
int best_pmtc(const std::vector<StudyRun>& runs, const std::string& environment);

/// The environments in order of first appearance.
std::vector<std::string> environments(const std::vector<StudyRun>& runs);

/// Table 7.9 as text: every run, then per environment the selected PMTC against the FuzzyTC
/// with the variation (%, x and 1/x as the thesis prints them).
std::string table_7_9(const std::vector<StudyRun>& runs);
/// The same numbers as CSV (one row per run, a `selected` column).
std::string table_7_9_csv(const std::vector<StudyRun>& runs);

/// Box plot of |cross-track| (thesis Fig. 7.53(b)) and rudder / propeller time series (Fig. 7.54)
/// of one environment's runs as PNG files.
void plot_study(const std::vector<StudyRun>& runs, const std::string& environment,
                const std::string& box_png, const std::string& controls_png);

}  // namespace ftsim::study
