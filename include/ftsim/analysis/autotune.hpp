#pragma once
// Automatic tuning of a heading controller over a set of scenarios (ftsim autotune; beyond the
// thesis): NLopt (BOBYQA, derivative-free) over the controller's gains in log space, starting
// from the given (IMC) gains, minimising the weighted mean of the five performance indexes of
// 5.10.2 normalised by their values at the start:
//   J = 1/S sum_s  sum_j w_j I_sj / I_sj(start) / sum_j w_j     (J = 1 at the start)
// Every evaluation runs all scenarios in parallel on the batch thread pool. A run that does not
// reach its normal end (grounding, bank contact, failure) scores J_fail = 10 + its share.
#include <map>
#include <string>
#include <vector>

#include "ftsim/scenario/scenario.hpp"

namespace ftsim::analysis {

/// A tuned field of the autopilot file: the coeff name, its start value and bounds.
struct TunedField {
  std::string name;  // e.g. COURSECONTROL_P, TuningParameter, cLookAhead
  double start = 0;
  double lower = 0, upper = 0;  // absolute bounds (> 0)
};

struct AutotuneRequest {
  std::vector<Scenario> scenarios;
  std::vector<TunedField> fields;
  std::map<std::string, double> fixed;  // set in every scenario's autopilot (e.g. ControllerType)
  std::vector<double> weights{1, 1, 1, 1, 1};  // mTEI, MTE, mRI, mRTV, mHEI
  int max_evaluations = 40;
  int jobs = 2;
};

struct ScenarioIndexes {
  std::string name;
  bool ok = false;
  std::string end_reason;
  std::vector<std::optional<double>> before, after;  // per index (nullopt: not defined)
};

struct AutotuneResult {
  std::map<std::string, double> start, best;  // field -> value
  double J_start = 1, J_best = 1;
  int evaluations = 0;
  std::vector<ScenarioIndexes> table;
};

/// A scenario with the given coeffs set in its autopilot section (added when missing).
Scenario with_autopilot_values(const Scenario& s, const std::map<std::string, double>& values);

/// InputError when the start runs fail (nothing to normalise by) or the request is malformed.
AutotuneResult autotune(const AutotuneRequest& req);

/// before/after table as CSV: scenario,index,before,after,change [%].
std::string autotune_table_csv(const AutotuneResult& r);

}  // namespace ftsim::analysis
