// ftsim tune --method fossen|imc|speed ...: heading-controller gains from a Nomoto model (thesis
// 5.2.3 Fossen, 5.3 IMC, 5.4 adaptive; Tables 10.2-10.4), the speed-controller gains from
// acceleration runs (5.58-5.59), and (--sweep) the gains across speed (Table 5.1, Fig. 5.7).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "command.hpp"
#include "ftsim/analysis/autopilot_edit.hpp"
#include "ftsim/analysis/gain_schedule.hpp"
#include "ftsim/analysis/gain_sweep.hpp"
#include "ftsim/analysis/identification.hpp"
#include "ftsim/analysis/pid_tuning.hpp"
#include "ftsim/autopilot/controllers/tuning.hpp"
#include "ftsim/autopilot/io/autopilot_config.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/core/input_file.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/record/safe_output.hpp"
#include "ftsim/scenario/scenario.hpp"
#include "run_output.hpp"

namespace {

using namespace ftsim;
using namespace ftsim::analysis;
using ftsim::require_finite;

struct TuneArgs {
  std::string method = "imc";
  double K = 0, T = 0, omega_n = 0, omega_b = 0, zeta = 1, beta = 0, scale = 0, n = 0;
  std::string zigzag, ident_method = "nls", write;
  std::vector<std::string> acceleration;
  bool json = false, sweep = false;
  // sweep
  std::string ship, out;
  std::vector<double> speeds_kn;
  double depth = 0, ukc = 0, rudder = 20, heading = 20, beta_ratio = 0;
  CLI::Option* o_ratio = nullptr;
  int jobs = 2;
  CLI::Option *o_K, *o_T, *o_wn, *o_wb, *o_beta, *o_scale, *o_n, *o_zig, *o_depth, *o_ukc;
};

std::string slurp(const std::string& path) {
  return paths::read_input_file(path, paths::kMaxTextInputBytes, "--write-autopilot");
}

/// Update the gain fields of an autopilot file in place (everything else byte for byte).
void write_autopilot(const std::string& path, const std::map<std::string, double>& gains) {
  std::map<std::string, std::string> v;
  for (const auto& [k, g] : gains) v[k] = format_gain(g);
  io::write_file_atomic(path, set_coeff_values(slurp(path), v, path));
}

/// K, T from --K/--T or identified from --zigzag.
std::pair<double, double> nomoto(const TuneArgs& a, nlohmann::json& j) {
  if (a.o_zig->count()) {
    if (a.o_K->count() || a.o_T->count())
      throw InputError("give either --K and --T or --zigzag, not both");
    const auto f = identify_steering(read_steering_record(a.zigzag), SteeringModel::Nomoto1,
                                     parse_ident_method(a.ident_method));
    j["identified_from"] = a.zigzag;
    j["rmse_deg_s"] = units::to_deg(f.rmse);
    return {f.p.K, f.p.T};
  }
  if (!a.o_K->count() || !a.o_T->count())
    throw InputError("tune --method " + a.method + " needs --K and --T (or --zigzag CSV)");
  return {require_finite(a.K, "--K"), require_finite(a.T, "--T")};
}

nlohmann::json tune_pid(const TuneArgs& a) {
  nlohmann::json j;
  j["method"] = a.method;
  const auto [K, T] = nomoto(a, j);
  PidTuningRequest q;
  q.method = a.method;
  q.K = K;
  q.T = T;
  q.zeta = a.zeta;
  const auto given = [](CLI::Option* o, double v) {
    return o->count() ? std::optional<double>(v) : std::nullopt;
  };
  q.beta = given(a.o_beta, a.beta);
  q.scale = given(a.o_scale, a.scale);
  q.omega_n = given(a.o_wn, a.omega_n);
  q.omega_b = given(a.o_wb, a.omega_b);
  q.n = given(a.o_n, a.n);
  const PidTuning tuned = tune_heading_pid(q);
  for (const auto& [k, v] : tuned.values) j[k] = v;
  const std::map<std::string, double>& fields = tuned.autopilot_fields;
  if (!a.write.empty()) {
    const auto cfg = autopilot::read_autopilot_config(io::load_xml(a.write));
    const bool adaptive = cfg.controller == autopilot::ControllerCode::AdaptivePid;
    if (cfg.controller == autopilot::ControllerCode::Fuzzy ||
        cfg.controller == autopilot::ControllerCode::Backstepping)
      throw InputError("--write-autopilot: " + a.write + " has ControllerType " +
                       std::to_string(static_cast<int>(cfg.controller)) +
                       ", which has no PID gains");
    if (adaptive != static_cast<bool>(a.o_n->count()))
      throw InputError("--write-autopilot: " + a.write + " has ControllerType " +
                       std::to_string(static_cast<int>(cfg.controller)) +
                       (adaptive ? ", whose gains are Kpn, Kin, Kdn: give --n (rps)"
                                 : ", whose gains are Kp, Ki, Kd: leave out --n"));
    write_autopilot(a.write, fields);
    j["written"] = a.write;
  }
  return j;
}

nlohmann::json tune_speed(const TuneArgs& a) {
  // Each acceleration run contributes its final (steady) state: u and the propeller rate.
  if (a.acceleration.empty())
    throw InputError("tune --method speed needs --acceleration CSV... (ftsim accel runs)");
  std::vector<double> n, u;
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& f : a.acceleration) {
    const Trajectory tr = io::read_trajectory_csv(f);
    if (tr.rows.empty()) throw InputError(f + ": no rows");
    const auto us = tr.series("u");
    const auto ns = tr.series("n1");  // rpm in ftsim's CSV
    n.push_back(units::rpm(ns.back()));
    u.push_back(us.back());
    pts.push_back({{"file", f}, {"n_rps", n.back()}, {"u_m_s", u.back()}});
  }
  const SpeedGains g = speed_controller_gains(n, u);
  nlohmann::json j{{"method", "speed"}, {"alpha_m", g.alpha}, {"Kpu", g.kpu},
                   {"Kiu", g.kiu},      {"r2", g.r2},         {"points", pts}};
  if (!a.write.empty()) {
    write_autopilot(a.write,
                    {{"Psnelheid", g.kpu}, {"Isnelheid", g.kiu}, {"Zelfpropulsie", g.alpha}});
    j["written"] = a.write;
  }
  return j;
}

nlohmann::json tune_sweep(const TuneArgs& a) {
  SweepRequest q;
  q.ship = a.ship;
  for (double k : a.speeds_kn) q.speeds.push_back(units::kn(require_finite(k, "--speeds-kn")));
  const std::optional<double> depth =
      a.o_depth->count() ? std::optional<double>(require_finite(a.depth, "--depth")) : std::nullopt;
  const std::optional<double> ukc =
      a.o_ukc->count() ? std::optional<double>(require_finite(a.ukc, "--ukc")) : std::nullopt;
  q.environment = uniform_environment(depth, ukc, "--depth/--ukc");
  q.rudder_deg = require_finite(a.rudder, "--zigzag-rudder");
  q.heading_deg = require_finite(a.heading, "--zigzag-heading");
  if (a.o_ratio->count()) {
    if (a.o_beta->count()) throw InputError("give --beta or --beta-ratio, not both");
    q.beta_ratio = require_finite(a.beta_ratio, "--beta-ratio");
  } else {
    if (!a.o_beta->count()) throw InputError("tune --sweep needs --beta (s) or --beta-ratio");
    q.beta_c = require_finite(a.beta, "--beta");
    if (a.o_scale->count())
      q.beta_c = autopilot::beta_c_full_scale(q.beta_c, require_finite(a.scale, "--scale"));
  }
  q.method = parse_ident_method(a.ident_method);
  q.out_dir = a.out;
  q.jobs = a.jobs;
  // Checked and locked before the zigzags run (record/safe_output.hpp).
  const std::optional<output::OutputDir> od =
      a.out.empty() ? std::nullopt : std::optional<output::OutputDir>(std::in_place, a.out);
  const SweepResult r = sweep_gains(q);
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& p : r.points)
    pts.push_back({{"speed_kn", units::to_kn(p.speed)},
                   {"n_rps", p.n},
                   {"K_per_s", p.fit.p.K},
                   {"T_s", p.fit.p.T},
                   {"beta_c_s", p.beta_c},
                   {"rmse_deg_s", units::to_deg(p.fit.rmse)},
                   {"Kp", p.kp},
                   {"Ki", p.ki},
                   {"Kd", p.kd},
                   {"Ki_over_n", p.ki / p.n},
                   {"Kd_times_n", p.kd * p.n}});
  nlohmann::json fit{{"Kpn", r.fit.Kpn},
                     {"Kin", r.fit.Kin},
                     {"Kdn", r.fit.Kdn},
                     {"Kp_slope", r.fit.kp_line.slope},
                     {"Kp_intercept", r.fit.kp_line.intercept},
                     {"Kp_r2", r.fit.kp_line.r2},
                     {"Ki_r2", r.fit.ki_fit.r2},
                     {"Kd_r2", r.fit.kd_fit.r2}};
  nlohmann::json j{{"method", "imc"}, {"sweep", true}, {"speeds", pts}, {"fit", fit}};
  io::write_file_atomic(a.out + "/sweep.json", j.dump(2) + "\n");
  return j;
}

void print_table(const nlohmann::json& j) {
  if (j.contains("speeds")) {
    std::printf("%8s %8s %10s %8s %8s %9s %9s %9s %9s %9s\n", "speed kn", "n rps", "K 1/s", "T s",
                "beta s", "Kp", "Ki 1/s", "Kd s", "Ki/n", "Kd*n");
    for (const auto& p : j["speeds"])
      std::printf("%8.2f %8.4f %10.5f %8.2f %8.2f %9.4f %9.5f %9.3f %9.5f %9.3f\n",
                  p["speed_kn"].get<double>(), p["n_rps"].get<double>(), p["K_per_s"].get<double>(),
                  p["T_s"].get<double>(), p["beta_c_s"].get<double>(), p["Kp"].get<double>(),
                  p["Ki"].get<double>(), p["Kd"].get<double>(), p["Ki_over_n"].get<double>(),
                  p["Kd_times_n"].get<double>());
    const auto& f = j["fit"];
    std::printf(
        "Kp = %.4f n + %.4f (R2 %.3f): Kpn = %.4f\nKi = %.5f n (R2 %.3f)\nKd = %.3f / n "
        "(R2 %.3f)\n",
        f["Kp_slope"].get<double>(), f["Kp_intercept"].get<double>(), f["Kp_r2"].get<double>(),
        f["Kpn"].get<double>(), f["Kin"].get<double>(), f["Ki_r2"].get<double>(),
        f["Kdn"].get<double>(), f["Kd_r2"].get<double>());
    return;
  }
  for (const auto& [k, v] : j.items())
    if (!v.is_array()) std::cout << k << " = " << v.dump() << "\n";
}

const ftsim::cli::Registrar reg("tune", [](CLI::App& app) {
  auto a = std::make_shared<TuneArgs>();
  auto* s = app.add_subcommand("tune",
                               "Controller gains: Fossen / IMC / adaptive PID, speed "
                               "controller, gains across speed (--sweep)");
  s->add_option("--method", a->method, "fossen | imc | speed (default imc)")
      ->check(CLI::IsMember({"fossen", "imc", "speed"}));
  a->o_K = s->add_option("--K", a->K, "Nomoto gain K (1/s)");
  a->o_T = s->add_option("--T", a->T, "Nomoto time constant T (s)");
  a->o_zig = s->add_option("--zigzag", a->zigzag, "identify K, T from this zigzag CSV first");
  s->add_option("--ident-method", a->ident_method, "ls | nls | nlssvm-bas for --zigzag/--sweep");
  a->o_wn = s->add_option("--omega-n", a->omega_n, "Fossen: natural frequency (rad/s)");
  a->o_wb = s->add_option("--omega-b", a->omega_b, "Fossen: bandwidth (rad/s), default 1/T (5.8)");
  s->add_option("--zeta", a->zeta, "Fossen: relative damping ratio (default 1)");
  a->o_beta = s->add_option("--beta", a->beta, "IMC design parameter beta_c (s)");
  a->o_scale = s->add_option("--scale", a->scale,
                             "beta is tuned on a 1/lambda model: beta_cF = sqrt(lambda) beta_cM");
  a->o_n = s->add_option("--n", a->n, "propeller rate (rps): adaptive gains Kpn, Kin, Kdn");
  s->add_option("--acceleration", a->acceleration, "speed: ftsim accel trajectory CSVs");
  s->add_option("--write-autopilot", a->write, "update this autopilot file's gain fields in place");
  s->add_flag("--sweep", a->sweep, "gains across speed from simulated zigzags (Table 5.1)");
  s->add_option("--ship", a->ship, "sweep: ship folder");
  s->add_option("--speeds-kn", a->speeds_kn, "sweep: approach speeds (kn)")->delimiter(',');
  a->o_depth = s->add_option("--depth", a->depth, "sweep: water depth (m)");
  a->o_ukc = s->add_option("--ukc", a->ukc, "sweep: under-keel clearance (% of draft)");
  a->o_ratio = s->add_option("--beta-ratio", a->beta_ratio,
                             "sweep: beta_c = ratio x T at each speed (instead of one --beta)");
  s->add_option("--zigzag-rudder", a->rudder, "sweep: zigzag rudder angle (deg, default 20)");
  s->add_option("--zigzag-heading", a->heading, "sweep: zigzag heading change (deg, default 20)");
  s->add_option("--out,-o", a->out, "sweep: folder for the zigzag runs and sweep.json");
  s->add_option("--jobs,-j", a->jobs, "sweep: threads (default 2)");
  s->add_flag("--json", a->json, "print one JSON object on stdout");
  s->callback([a] {
    nlohmann::json j;
    if (a->sweep) {
      if (a->method != "imc") throw InputError("tune --sweep uses --method imc");
      j = tune_sweep(*a);
    } else if (a->method == "speed") {
      j = tune_speed(*a);
    } else {
      j = tune_pid(*a);
    }
    if (a->json)
      std::cout << j.dump(2) << "\n";
    else
      print_table(j);
  });
});

}  // namespace
