#include "ftsim/analysis/autotune.hpp"

#include <nlopt.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "ftsim/analysis/autopilot_edit.hpp"
#include "ftsim/analysis/grey_relational.hpp"
#include "ftsim/autopilot/io/autopilot_config.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/core/text.hpp"
#include "ftsim/study/batch.hpp"

namespace ftsim::analysis {

Scenario with_autopilot_values(const Scenario& s, const std::map<std::string, double>& values) {
  if (!s.pilot) throw InputError("autotune: the scenario '" + s.name + "' has no autopilot");
  Scenario c = s;
  // Typed edits of a copy of the spec, in SI (the fields' units: autopilot_fields()).
  for (const auto& [name, v] : values) {
    const auto* f = autopilot::autopilot_fields().find(name);
    c.pilot = c.pilot->with_field(name, v, f ? f->si : "");
  }
  return c;
}

namespace {

const char* kKpiKeys[5] = {"mTEI_m", "MTE_m", "mRI_deg", "mRTV_deg", "mHEI_deg"};

bool normal_end(const BatchResult& r) {
  return r.ok && r.end_reason != "grounding" && r.end_reason != "bank contact" &&
         r.end_reason != "outside domain" && r.end_reason != "non-finite state";
}

std::vector<std::optional<double>> indexes(const BatchResult& r) {
  std::vector<std::optional<double>> v;
  for (const char* k : kKpiKeys)
    if (r.kpis.is_object() && r.kpis.contains(k) && r.kpis[k].is_number())
      v.push_back(r.kpis[k].get<double>());
    else
      v.push_back(std::nullopt);
  return v;
}

struct Tuner {
  const AutotuneRequest& q;
  Resources* resources;  // ships and waterway data, loaded once for all evaluations
  std::vector<std::vector<std::optional<double>>> base;
  int evaluations = 0;
  double best_J = 1e300;
  std::vector<double> best_x;
  std::vector<BatchResult> best_results;

  std::map<std::string, double> values(const std::vector<double>& x) const {
    std::map<std::string, double> v = q.fixed;
    for (std::size_t k = 0; k < q.fields.size(); ++k)
      v[q.fields[k].name] = q.fields[k].start * std::exp(x[k]);  // log-space parameters
    return v;
  }
  std::vector<BatchResult> run(const std::vector<double>& x) const {
    std::vector<BatchCase> cases;
    const auto v = values(x);
    for (std::size_t i = 0; i < q.scenarios.size(); ++i)
      cases.push_back({std::to_string(i) + "_" + q.scenarios[i].name,
                       with_autopilot_values(q.scenarios[i], v), ""});
    return run_batch(cases, q.jobs, "", *resources);
  }
  double score(const std::vector<BatchResult>& rs) const {
    double J = 0;
    for (std::size_t s = 0; s < rs.size(); ++s) {
      if (!normal_end(rs[s])) {
        J += 10.0;
        continue;
      }
      const auto now = indexes(rs[s]);
      double num = 0, den = 0;
      for (std::size_t j = 0; j < 5; ++j)
        if (base[s][j] && *base[s][j] > 0 && now[j] && q.weights[j] > 0) {
          num += q.weights[j] * *now[j] / *base[s][j];
          den += q.weights[j];
        }
      J += den > 0 ? num / den : 1.0;
    }
    return J / static_cast<double>(rs.size());
  }
  static double objective(unsigned n, const double* x, double*, void* self) {
    auto* t = static_cast<Tuner*>(self);
    const std::vector<double> xv(x, x + n);
    const auto rs = t->run(xv);
    const double J = t->score(rs);
    ++t->evaluations;
    if (J < t->best_J) {
      t->best_J = J;
      t->best_x = xv;
      t->best_results = rs;
    }
    return J;
  }
};

}  // namespace

AutotuneResult autotune(const AutotuneRequest& q) {
  if (q.scenarios.empty()) throw InputError("autotune needs at least one scenario");
  if (q.fields.empty()) throw InputError("autotune: nothing to tune");
  if (q.weights.size() != 5) throw InputError("--weights: give 5 weights (mTEI,MTE,mRI,mRTV,mHEI)");
  for (const auto& f : q.fields)
    if (!(f.start > 0) || !(f.lower > 0) || !(f.lower <= f.start && f.start <= f.upper))
      throw InputError("autotune: field " + f.name + " needs 0 < lower <= start <= upper");
  Resources resources;
  Tuner t{q, &resources, {}, 0, 1e300, {}, {}};
  const std::vector<double> x0(q.fields.size(), 0.0);
  const auto start = t.run(x0);
  for (std::size_t s = 0; s < start.size(); ++s) {
    if (!normal_end(start[s]))
      throw InputError("autotune: scenario '" + q.scenarios[s].name +
                       "' does not run to its end with the start gains (" +
                       (start[s].ok ? start[s].end_reason : start[s].error) + ")");
    t.base.push_back(indexes(start[s]));
  }
  t.best_J = t.score(start);
  t.best_x = x0;
  t.best_results = start;
  t.evaluations = 1;
  const unsigned n = static_cast<unsigned>(q.fields.size());
  nlopt_opt opt = nlopt_create(NLOPT_LN_BOBYQA, n);
  std::vector<double> lb(n), ub(n), step(n), x(x0);
  for (unsigned k = 0; k < n; ++k) {
    lb[k] = std::log(q.fields[k].lower / q.fields[k].start);
    ub[k] = std::log(q.fields[k].upper / q.fields[k].start);
    step[k] = 0.25 * std::max(ub[k] - lb[k], 1e-3);
  }
  nlopt_set_lower_bounds(opt, lb.data());
  nlopt_set_upper_bounds(opt, ub.data());
  nlopt_set_initial_step(opt, step.data());
  nlopt_set_min_objective(opt, &Tuner::objective, &t);
  nlopt_set_maxeval(opt, std::max(1, q.max_evaluations - 1));
  nlopt_set_xtol_rel(opt, 1e-3);
  double f = 0;
  nlopt_optimize(opt, x.data(), &f);  // the best point is kept by the objective itself
  nlopt_destroy(opt);
  AutotuneResult r;
  r.start = t.values(x0);
  r.best = t.values(t.best_x);
  for (const auto& [k, v] : q.fixed) {
    r.start.erase(k);
    r.best.erase(k);
  }
  r.J_start = 1.0;
  r.J_best = t.best_J;
  r.evaluations = t.evaluations;
  for (std::size_t s = 0; s < start.size(); ++s) {
    ScenarioIndexes e;
    e.name = q.scenarios[s].name;
    e.ok = normal_end(t.best_results[s]);
    e.end_reason = t.best_results[s].ok ? t.best_results[s].end_reason : t.best_results[s].error;
    e.before = t.base[s];
    e.after = indexes(t.best_results[s]);
    r.table.push_back(e);
  }
  return r;
}

std::string autotune_table_csv(const AutotuneResult& r) {
  std::ostringstream o;
  o.precision(6);
  o << "scenario,index,before,after,change [%]\n";
  for (const auto& e : r.table)
    for (std::size_t j = 0; j < 5; ++j) {
      o << e.name << "," << index_names()[j] << ",";
      if (e.before[j]) o << *e.before[j];
      o << ",";
      if (e.after[j]) o << *e.after[j];
      o << ",";
      if (e.before[j] && e.after[j] && *e.before[j] > 0)
        o << 100.0 * (*e.after[j] / *e.before[j] - 1.0);
      o << "\n";
    }
  return o.str();
}

}  // namespace ftsim::analysis
