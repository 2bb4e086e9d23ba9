#include "ftsim/study/pmtc_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "ftsim/autopilot/pilots/heading_pilots.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/core/text.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/record/safe_output.hpp"
#include "ftsim/scenario/run_plan.hpp"

namespace ftsim::study {

namespace fs = std::filesystem;

namespace {

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::string strip_controller(const std::string& name) {
  for (const char* suf : {"_pmtc1", "_pmtc2", "_pmtc3", "_fuzzytc"}) {
    const std::string s = suf;
    if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0)
      return name.substr(0, name.size() - s.size());
  }
  return name;
}

}  // namespace

StudyRun run_study_case(const std::string& scenario, int jobs, const std::string& out_dir) {
  Scenario sc = load_scenario(scenario);
  sc.pilot_jobs = std::max(1, jobs);
  const double c0 = cpu_seconds();
  const auto w0 = std::chrono::steady_clock::now();
  const RunOutput o = run_scenario(sc);
  const double cpu = cpu_seconds() - c0;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  if (!out_dir.empty()) {
    output::create_folders(out_dir);
    write_run(o, out_dir);
  }
  return reduce_run(sc, o, cpu, wall);
}

StudyRun reduce_run(const Scenario& sc, const RunOutput& o, double cpu_s, double wall_s) {
  StudyRun r;
  r.scenario = sc.file;
  r.name = sc.name;
  r.environment = strip_controller(sc.name);
  const auto* cfg = sc.pilot ? autopilot::config_of(*sc.pilot) : nullptr;
  r.is_pmtc = sc.pilot && sc.pilot->type() == "VOLG_BAAN";
  r.controller =
      r.is_pmtc && cfg ? "PMTC " + std::to_string(cfg->pmtc.setting) : std::string("FuzzyTC");
  r.cpu_s = cpu_s;
  r.wall_s = wall_s;
  r.beam = o.ship->particulars.beam;
  r.sailed_s = o.result.sailed_time;
  r.end_reason = o.result.end_reason;
  r.run_freq = 1.0 / (o.config.dt * o.config.control_every);
  for (const auto& e : o.result.events) {
    if (e.kind == "bank_contact") ++r.bank_contacts;
    if (e.kind == "grounding") ++r.groundings;
  }
  const auto& tr = o.result.trajectory;
  r.t = tr.series("time");
  r.xte = tr.series("cross_track");
  r.rudder = tr.series("rudder1");
  r.rpm = tr.series("n1");
  double sx = 0, sr = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    if (!std::isfinite(r.xte[i])) continue;
    r.xte[i] = std::abs(r.xte[i]);
    sx += r.xte[i];
    sr += std::abs(r.rudder[i]);
    r.max_xte = std::max(r.max_xte, r.xte[i]);
    r.max_rudder = std::max(r.max_rudder, std::abs(r.rudder[i]));
    ++n;
  }
  if (n == 0) throw SimulationError(sc.name + ": the run has no cross-track samples");
  r.mean_xte = sx / static_cast<double>(n);
  r.mean_rudder = sr / static_cast<double>(n);
  return r;
}

std::vector<std::string> environments(const std::vector<StudyRun>& runs) {
  std::vector<std::string> out;
  for (const auto& r : runs)
    if (std::find(out.begin(), out.end(), r.environment) == out.end()) out.push_back(r.environment);
  return out;
}

int best_pmtc(const std::vector<StudyRun>& runs, const std::string& env) {
  int best = -1;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& r = runs[i];
    if (!r.is_pmtc || r.environment != env || !r.completed()) continue;
    if (best < 0 || r.max_xte < runs[static_cast<std::size_t>(best)].max_xte)
      best = static_cast<int>(i);
  }
  return best;
}

std::string table_7_9(const std::vector<StudyRun>& runs) {
  std::string s;
  char b[512];
  auto row = [&](const StudyRun& r, const char* mark) {
    std::snprintf(
        b, sizeof b,
        "%-14s %-9s %7.2f (%4.2f B) %7.2f (%4.2f B) %6.2f %6.2f %7.1f %9.2f %8.0f  %s%s\n",
        r.environment.c_str(), r.controller.c_str(), r.mean_xte, r.mean_xte / r.beam, r.max_xte,
        r.max_xte / r.beam, r.mean_rudder, r.max_rudder, r.run_freq, r.cpu_s, r.sailed_s,
        r.end_reason.c_str(), mark);
    s += b;
  };
  s += "Table 7.9 layout: cross-track error of the midship, |rudder| and CPU time per run\n";
  std::snprintf(b, sizeof b, "%-14s %-9s %-16s %-16s %-6s %-6s %-7s %-9s %-8s  %s\n", "environment",
                "control", "mean XTE m (B)", "max XTE m (B)", "mean|d|", "max|d|", "RunFreq",
                "CPU s", "sailed s", "end");
  s += b;
  for (const auto& env : environments(runs)) {
    const int best = best_pmtc(runs, env);
    for (std::size_t i = 0; i < runs.size(); ++i)
      if (runs[i].environment == env)
        row(runs[i], static_cast<int>(i) == best ? "  <- selected PMTC (smallest max XTE)" : "");
  }
  for (const auto& env : environments(runs)) {
    const int bi = best_pmtc(runs, env);
    const StudyRun* fz = nullptr;
    for (const auto& r : runs)
      if (r.environment == env && !r.is_pmtc) fz = &r;
    if (bi < 0 || !fz) continue;
    const auto& p = runs[static_cast<std::size_t>(bi)];
    std::snprintf(b, sizeof b,
                  "\n%s: %s vs FuzzyTC\n  mean XTE %.2f m (%.2f B) -> %.2f m (%.2f B): %+.2f%%\n"
                  "  max XTE  %.2f m (%.2f B) -> %.2f m (%.2f B): %+.2f%%\n"
                  "  RunFreq  %.0f Hz -> %.0f Hz: x%.0f\n  CPU time %.2f s -> %.2f s: x%.3g\n",
                  env.c_str(), p.controller.c_str(), p.mean_xte, p.mean_xte / p.beam, fz->mean_xte,
                  fz->mean_xte / fz->beam, 100.0 * (fz->mean_xte / p.mean_xte - 1.0), p.max_xte,
                  p.max_xte / p.beam, fz->max_xte, fz->max_xte / fz->beam,
                  100.0 * (fz->max_xte / p.max_xte - 1.0), p.run_freq, fz->run_freq,
                  fz->run_freq / p.run_freq, p.cpu_s, fz->cpu_s, fz->cpu_s / p.cpu_s);
    s += b;
  }
  return s;
}

std::string table_7_9_csv(const std::vector<StudyRun>& runs) {
  std::string s =
      "environment,controller,scenario,mean_xte [m],mean_xte [B],max_xte [m],max_xte [B],"
      "mean_abs_rudder [deg],max_abs_rudder [deg],run_freq [Hz],cpu_time [s],wall_time [s],"
      "sailed_time [s],end_reason,bank_contacts,selected\n";
  char b[512];
  for (const auto& env : environments(runs)) {
    const int best = best_pmtc(runs, env);
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const auto& r = runs[i];
      if (r.environment != env) continue;
      std::snprintf(b, sizeof b,
                    "%s,%s,%s,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.3f,%.3f,%.3f,%.1f,%s,%d,%d\n",
                    r.environment.c_str(), r.controller.c_str(), r.scenario.c_str(), r.mean_xte,
                    r.mean_xte / r.beam, r.max_xte, r.max_xte / r.beam, r.mean_rudder, r.max_rudder,
                    r.run_freq, r.cpu_s, r.wall_s, r.sailed_s, r.end_reason.c_str(),
                    r.bank_contacts, static_cast<int>(i) == best ? 1 : 0);
      s += b;
    }
  }
  return s;
}

}  // namespace ftsim::study
