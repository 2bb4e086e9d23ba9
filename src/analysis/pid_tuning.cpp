#include "ftsim/analysis/pid_tuning.hpp"

#include "ftsim/autopilot/controllers/tuning.hpp"
#include "ftsim/core/error.hpp"

namespace ftsim::analysis {

namespace {

/// The value, which must be finite and > 0 (InputError naming `option` otherwise).
double positive(double v, const char* option, const char* why = "") {
  if (!(require_finite(v, option) > 0))
    throw InputError(std::string(option) + " must be > 0" + why);
  return v;
}

}  // namespace

PidTuning tune_heading_pid(const PidTuningRequest& q) {
  PidTuning out;
  auto& j = out.values;
  const double K = require_finite(q.K, "--K"), T = require_finite(q.T, "--T");
  if (!(K > 0)) throw InputError("K must be > 0 (starboard rudder gives a starboard yaw rate)");
  if (!(T > 0)) throw InputError("T must be > 0");
  j["K_per_s"] = K;
  j["T_s"] = T;
  autopilot::TunedPid g;
  if (q.method == "fossen") {
    const double zeta = positive(q.zeta, "--zeta");
    if (q.omega_n && q.omega_b) throw InputError("give --omega-n or --omega-b, not both");
    if (q.omega_n) {
      g = autopilot::fossen_pid_wn(K, T, zeta, positive(*q.omega_n, "--omega-n"));  // Table 10.2
    } else {
      const double wb = q.omega_b ? positive(*q.omega_b, "--omega-b") : 1.0 / T;  // (5.8)
      g = autopilot::fossen_pid(K, T, zeta, wb);
      j["omega_b_rad_s"] = wb;
    }
    j["omega_n_rad_s"] = g.wn;
    j["zeta"] = zeta;
  } else if (q.method == "imc") {
    if (!q.beta) throw InputError("tune --method imc needs --beta (s)");
    double bc = positive(*q.beta, "--beta");
    if (q.scale) {
      // (10.3): beta_c tuned on the 1/lambda model, used on full scale.
      j["beta_c_model_s"] = bc;
      j["scale"] = positive(*q.scale, "--scale");
      bc = autopilot::beta_c_full_scale(bc, *q.scale);
    }
    j["beta_c_s"] = bc;
    g = autopilot::imc_pid(K, T, bc);
  } else {
    throw InputError("unknown tuning method '" + q.method + "' (imc, fossen)");
  }
  j["Kp"] = g.kp;
  j["Ki"] = g.ki;
  j["Kd"] = g.kd;
  out.autopilot_fields = {
      {"COURSECONTROL_P", g.kp}, {"COURSECONTROL_I", g.ki}, {"COURSECONTROL_D", g.kd}};
  if (q.n) {
    const auto ad = autopilot::adaptive_coefficients(g, positive(*q.n, "--n", " (rps)"));
    j["n_rps"] = *q.n;  // Table 10.4 steps 6-8
    j["Kpn"] = ad.kp;
    j["Kin"] = ad.ki;
    j["Kdn"] = ad.kd;
    out.autopilot_fields = {
        {"COURSECONTROL_P", ad.kp}, {"COURSECONTROL_I", ad.ki}, {"COURSECONTROL_D", ad.kd}};
  }
  return out;
}

}  // namespace ftsim::analysis
