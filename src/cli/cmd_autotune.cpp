// ftsim autotune SCENARIO... --controller CODE --out DIR: NLopt over the heading controller's
// gains (and the filter's TuningParameter, and optionally the LOS cLookAhead) on a set of
// scenarios run in parallel, from the IMC gains; writes the best autopilot file(s) and a
// before/after table of every index per scenario (beyond the thesis; docs/design_workflow.md).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "command.hpp"
#include "ftsim/analysis/autopilot_edit.hpp"
#include "ftsim/analysis/autotune.hpp"
#include "ftsim/analysis/grey_relational.hpp"
#include "ftsim/analysis/identification.hpp"
#include "ftsim/autopilot/controllers/tuning.hpp"
#include "ftsim/autopilot/io/autopilot_config.hpp"
#include "ftsim/autopilot/pilots/heading_pilots.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/core/input_file.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/record/safe_output.hpp"
#include "run_output.hpp"

namespace {

using namespace ftsim;
using namespace ftsim::analysis;
using ftsim::require_finite;

struct AutotuneArgs {
  std::vector<std::string> scenarios;
  int controller = 10;
  std::string out, zigzag;
  std::vector<double> weights{1, 1, 1, 1, 1};
  double K = 0, T = 0, beta = 0, scale = 0, n = 0, range = 5;
  int max_evals = 40, jobs = 2;
  bool tune_guidance = false, json = false;
  CLI::Option *o_K, *o_T, *o_zig, *o_beta, *o_scale, *o_n;
};

std::string slurp(const std::string& path) { return paths::read_input_file(path); }

/// The start values of the controller's fields: IMC gains for 0/10/20, the file's scalings for 30.
std::vector<TunedField> start_fields(const AutotuneArgs& a, const Scenario& first,
                                     nlohmann::json& j) {
  std::vector<TunedField> f;
  auto field = [&](const std::string& name, double v) {
    if (!(v > 0) || !std::isfinite(v))
      throw InputError("autotune: the start value of " + name + " must be > 0 (got " +
                       std::to_string(v) + ")");
    f.push_back({name, v, v / a.range, v * a.range});
  };
  const autopilot::AutopilotConfig* tuned =
      first.pilot ? autopilot::config_of(*first.pilot) : nullptr;
  if (!tuned)
    throw InputError("autotune tunes a heading controller: the autopilot of '" + first.name +
                     "' is " + (first.pilot ? "a " + first.pilot->type() : "missing"));
  const autopilot::AutopilotConfig& cfg = *tuned;
  if (a.controller == 30) {
    field("MaxMainError", cfg.fuzzy.max_main_error);
    field("MaxDerivedError", cfg.fuzzy.max_derived_error);
  } else {
    double K = 0, T = 0;
    if (a.o_zig->count()) {
      const auto fit = identify_steering(read_steering_record(a.zigzag), SteeringModel::Nomoto1,
                                         IdentMethod::NonlinearLeastSquares);
      K = fit.p.K;
      T = fit.p.T;
      j["identified_from"] = a.zigzag;
    } else if (a.o_K->count() && a.o_T->count()) {
      K = require_finite(a.K, "--K");
      T = require_finite(a.T, "--T");
    } else {
      throw InputError("autotune --controller " + std::to_string(a.controller) +
                       " starts from the IMC gains: give --zigzag CSV or --K and --T");
    }
    if (!a.o_beta->count()) throw InputError("autotune: give --beta (IMC beta_c, s)");
    double bc = require_finite(a.beta, "--beta");
    if (a.o_scale->count())
      bc = autopilot::beta_c_full_scale(bc, require_finite(a.scale, "--scale"));
    auto g = autopilot::imc_pid(K, T, bc);
    j["K_per_s"] = K;
    j["T_s"] = T;
    j["beta_c_s"] = bc;
    if (a.controller == 10) {
      if (!a.o_n->count()) throw InputError("autotune --controller 10: give --n (rps)");
      g = autopilot::adaptive_coefficients(g, require_finite(a.n, "--n"));
    }
    field("COURSECONTROL_P", g.kp);
    field("COURSECONTROL_I", g.ki);
    field("COURSECONTROL_D", g.kd);
  }
  if (cfg.strategy != autopilot::FilterCode::None) field("TuningParameter", cfg.tuning_parameter);
  if (a.tune_guidance)  // the thesis's recommended range 0.5-2.0 (10.2.2.4)
    f.push_back({"cLookAhead", cfg.c_look_ahead, 0.5, 2.0});
  return f;
}

nlohmann::json index_json(const std::vector<std::optional<double>>& v) {
  nlohmann::json j;
  for (std::size_t k = 0; k < 5; ++k)
    j[index_names()[k]] = v[k] ? nlohmann::json(*v[k]) : nlohmann::json(nullptr);
  return j;
}

const ftsim::cli::Registrar reg("autotune", [](CLI::App& app) {
  auto a = std::make_shared<AutotuneArgs>();
  auto* s = app.add_subcommand(
      "autotune", "Tune a heading controller's gains over scenarios (NLopt, parallel runs)");
  s->add_option("scenarios", a->scenarios, "scenario XML files (the tuning set)")->required();
  s->add_option("--controller", a->controller, "ControllerType 0 | 10 | 20 | 30")
      ->check(CLI::IsMember({0, 10, 20, 30}));
  s->add_option("--out,-o", a->out, "output folder")->required();
  s->add_option("--weights", a->weights, "weights of mTEI,MTE,mRI,mRTV,mHEI (default 1 each)")
      ->delimiter(',');
  a->o_zig = s->add_option("--zigzag", a->zigzag, "identify K, T for the IMC start from this CSV");
  a->o_K = s->add_option("--K", a->K, "Nomoto K (1/s) for the IMC start");
  a->o_T = s->add_option("--T", a->T, "Nomoto T (s) for the IMC start");
  a->o_beta = s->add_option("--beta", a->beta, "IMC beta_c (s)");
  a->o_scale = s->add_option("--scale", a->scale, "beta is a 1/lambda model value (10.3)");
  a->o_n = s->add_option("--n", a->n, "propeller rate (rps) of the adaptive gains (code 10)");
  s->add_option("--range", a->range, "each gain stays within start/range .. start*range (5)");
  s->add_flag("--tune-guidance", a->tune_guidance, "also tune cLookAhead (0.5-2.0)");
  s->add_option("--max-evals", a->max_evals, "evaluations of the whole set (default 40)");
  s->add_option("--jobs,-j", a->jobs, "threads (default 2)");
  s->add_flag("--json", a->json, "print one JSON object on stdout");
  s->callback([a] {
    namespace fs = std::filesystem;
    if (!(a->range > 1)) throw InputError("--range must be > 1");
    AutotuneRequest q;
    for (const auto& f : a->scenarios) q.scenarios.push_back(load_scenario(f));
    nlohmann::json j;
    q.fields = start_fields(*a, q.scenarios.front(), j);
    q.fixed["ControllerType"] = a->controller;
    q.weights = a->weights;
    q.max_evaluations = a->max_evals;
    q.jobs = a->jobs;
    const output::OutputDir od(a->out);  // checked and locked before the tuning runs
    const AutotuneResult r = autotune(q);
    // The best autopilot file(s): each scenario's file with the tuned fields edited in place.
    std::map<std::string, std::string> values;
    for (const auto& [k, v] : r.best) values[k] = format_gain(v);
    values["ControllerType"] = std::to_string(a->controller);
    nlohmann::json written = nlohmann::json::array();
    std::set<std::string> done;
    for (const auto& sc : q.scenarios) {
      if (sc.autopilot_file.empty() || !done.insert(sc.autopilot_file).second) continue;
      const std::string dst = od.file(fs::path(sc.autopilot_file).filename().string());
      io::write_file_atomic(dst,
                            set_coeff_values(slurp(sc.autopilot_file), values, sc.autopilot_file));
      written.push_back(dst);
    }
    io::write_file_atomic(a->out + "/before_after.csv", autotune_table_csv(r));
    j["controller"] = a->controller;
    j["start"] = r.start;
    j["best"] = r.best;
    j["weighted_index_start"] = r.J_start;
    j["weighted_index_best"] = r.J_best;
    j["improvement_pct"] = 100.0 * (1.0 - r.J_best / r.J_start);
    j["evaluations"] = r.evaluations;
    j["autopilot_files"] = written;
    nlohmann::json table = nlohmann::json::array();
    for (const auto& e : r.table)
      table.push_back({{"scenario", e.name},
                       {"end_reason", e.end_reason},
                       {"before", index_json(e.before)},
                       {"after", index_json(e.after)}});
    j["scenarios"] = table;
    io::write_file_atomic(a->out + "/autotune.json", j.dump(2) + "\n");
    if (a->json) {
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::cout << "weighted index " << r.J_start << " -> " << r.J_best << " ("
              << j["improvement_pct"].get<double>() << " % better) after " << r.evaluations
              << " evaluations\n";
    for (const auto& [k, v] : r.best)
      std::cout << "  " << k << ": " << r.start.at(k) << " -> " << v << "\n";
    std::cout << autotune_table_csv(r);
    std::cout << "wrote " << a->out << "/before_after.csv, autotune.json";
    for (const auto& w : written) std::cout << ", " << w.get<std::string>();
    std::cout << "\n";
  });
});

}  // namespace
