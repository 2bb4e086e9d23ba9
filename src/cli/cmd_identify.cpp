// ftsim identify CSV --model nomoto1|nomoto2|nonlinear [--method ls|nls|nlssvm-bas] [--scale L]
// Steering-model identification from a zigzag or rudder-step record (thesis 3.3, 5.2.2).
#include <iostream>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "ftsim/analysis/identification.hpp"
#include "ftsim/core/error.hpp"
#include "run_output.hpp"

namespace {

using namespace ftsim::analysis;
constexpr double kDeg = M_PI / 180.0;

struct IdentifyArgs {
  std::string csv, model = "nomoto1", method = "nls";
  RecordColumns cols;
  IdentOptions opt;
  double scale = 0;
  bool json = false;
  CLI::Option* scale_opt = nullptr;
};

/// The JSON keys of one parameter set (the names: K_per_s, T_s, T1_s.., alpha).
nlohmann::json params_json(SteeringModel m, const SteeringParams& p) {
  nlohmann::json j;
  j["K_per_s"] = p.K;
  if (m == SteeringModel::Nomoto2) {
    j["T1_s"] = p.T1;
    j["T2_s"] = p.T2;
    j["T3_s"] = p.T3;
    j["T_equivalent_s"] = p.T;  // T1 + T2 - T3, the first-order time constant it approximates
  } else {
    j["T_s"] = p.T;
  }
  if (m == SteeringModel::Nonlinear) {
    j["alpha"] = p.alpha * kDeg * kDeg;  // s^2/deg^2, the unit of thesis Tables 3.9-3.11
    j["alpha_s2_per_rad2"] = p.alpha;
  }
  j["delta0_deg"] = p.delta0 / kDeg;
  return j;
}

const ftsim::cli::Registrar reg("identify", [](CLI::App& app) {
  auto a = std::make_shared<IdentifyArgs>();
  auto* s = app.add_subcommand(
      "identify", "Identify a Nomoto / nonlinear steering model from a zigzag or step record");
  s->add_option("csv", a->csv, "record CSV (ftsim trajectory.csv or any CSV with named columns)")
      ->required();
  s->add_option("--model", a->model, "nomoto1 | nomoto2 | nonlinear (default nomoto1)");
  s->add_option("--method", a->method, "ls | nls | nlssvm-bas (default nls)");
  s->add_option("--time", a->cols.time, "time column (default 'time', s)");
  s->add_option("--yaw-rate", a->cols.yaw_rate, "yaw-rate column (default 'r', deg/s)");
  s->add_option("--rudder", a->cols.rudder, "rudder column (default 'rudder1', deg)");
  s->add_flag("--rudder-positive-port", a->cols.rudder_positive_port,
              "the rudder column is positive to port (thesis XML convention)");
  s->add_option("--from", a->cols.from, "start of the time window (s)");
  s->add_option("--to", a->cols.to, "end of the time window (s)");
  a->scale_opt = s->add_option(
      "--scale", a->scale, "the record is at model scale 1/lambda: also give full-scale values");
  s->add_option("--prefilter", a->opt.ls_prefilter,
                "ls: Gaussian prefilter width (s) on yaw rate and rudder; 0 = none "
                "(default: the width whose fit simulates the record best)");
  s->add_flag("--json", a->json, "print one JSON object on stdout");
  s->callback([a] {
    const SteeringModel m = parse_steering_model(a->model);
    const IdentMethod method = parse_ident_method(a->method);
    const SteeringRecord rec = read_steering_record(a->csv, a->cols);
    const SteeringFit f = identify_steering(rec, m, method, a->opt);
    nlohmann::json j = params_json(m, f.p);
    j["model"] = to_string(m);
    j["method"] = to_string(method);
    j["rmse_deg_s"] = f.rmse / kDeg;
    j["amplitude_deg_s"] = f.amplitude / kDeg;
    j["samples"] = rec.t.size();
    if (!f.std_error.empty()) {
      nlohmann::json se;
      for (const auto& [k, v] : f.std_error) {
        if (k == "K")
          se["K_per_s"] = v;
        else if (k == "delta0")
          se["delta0_deg"] = v / kDeg;
        else if (k == "alpha")
          se["alpha"] = v * kDeg * kDeg;
        else
          se[k + "_s"] = v;
      }
      j["std_error"] = se;
    }
    if (method == IdentMethod::LeastSquares) j["prefilter_s"] = f.prefilter;
    if (method == IdentMethod::NlssvmBas) {
      j["gamma"] = f.gamma;
      j["sigma_s"] = f.sigma;
      j["bas_iterations"] = f.iterations;
    }
    if (a->scale_opt->count()) {
      ftsim::require_finite(a->scale, "--scale");
      nlohmann::json sc = params_json(m, steering_to_full_scale(f.p, a->scale));
      sc["lambda"] = a->scale;
      j["scale"] = sc;
    }
    if (a->json) {
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::cout << to_string(m) << " by " << to_string(method) << " from " << rec.t.size()
              << " samples of " << a->csv << ":\n";
    for (const auto& [k, v] : j.items())
      if (v.is_number() && k != "samples") std::cout << "  " << k << " = " << v.dump() << "\n";
    if (j.contains("std_error"))
      for (const auto& [k, v] : j["std_error"].items())
        std::cout << "  std_error " << k << " = " << v.dump() << "\n";
    if (j.contains("scale"))
      for (const auto& [k, v] : j["scale"].items())
        std::cout << "  full scale " << k << " = " << v.dump() << "\n";
  });
});

}  // namespace
