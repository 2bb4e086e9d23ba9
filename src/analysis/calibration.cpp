// Calibration of a tabular ship against recorded tests; see calibration.hpp.
#include "ftsim/analysis/calibration.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <mutex>
#include <nlopt.hpp>
#include <ostream>
#include <set>
#include <sstream>
#include <thread>

#include "ftsim/analysis/nomoto.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/core/path_checks.hpp"
#include "ftsim/core/text.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/io/xml_writer.hpp"
#include "ftsim/manoeuvres/manoeuvre_spec.hpp"
#include "ftsim/model/ship_loader.hpp"
#include "ftsim/scenario/scenario.hpp"

namespace ftsim::analysis {

namespace fs = std::filesystem;

namespace {

using text::lower;
using text::resolve;
std::vector<std::string> split_ws(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream is(s);
  for (std::string w; is >> w;) out.push_back(w);
  return out;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r\n");
  return s.substr(a, b - a + 1);
}

TargetKind parse_kind(const std::string& s, const SourceLocation& where) {
  const std::string k = lower(trim(s));
  if (k == "self_propulsion") return TargetKind::SelfPropulsion;
  if (k == "overshoot1") return TargetKind::Overshoot1;
  if (k == "overshoot2") return TargetKind::Overshoot2;
  if (k == "nomoto_k") return TargetKind::NomotoK;
  if (k == "nomoto_t") return TargetKind::NomotoT;
  throw InputError(where, "unknown target kind '" + s +
                              "' (known: self_propulsion, overshoot1, overshoot2, nomoto_K, "
                              "nomoto_T)");
}

/// "+20/5" or "-10/2.5": side, a, b.
void parse_zigzag(const std::string& text, const SourceLocation& where, CalibrationTarget& t) {
  std::string s = trim(text);
  int side = +1;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    side = s[0] == '-' ? -1 : +1;
    s = s.substr(1);
  }
  const auto slash = s.find('/');
  if (slash == std::string::npos)
    throw InputError(
        where, "zigzag must be written a/b with an optional sign, e.g. +20/5 (got '" + text + "')");
  t.side = side;
  t.rudder_deg = io::parse_real(s.substr(0, slash), where);
  t.heading_deg = io::parse_real(s.substr(slash + 1), where);
  if (!(t.rudder_deg > 0 && t.rudder_deg <= 90 && t.heading_deg > 0 && t.heading_deg < 90))
    throw InputError(where, "zigzag a/b needs 0 < a <= 90 and 0 < b < 90 (got '" + text + "')");
}

const std::set<std::string> kSpecFields = {
    "name",      "description",     "base_ship",     "output_ship", "report",         "scale",
    "algorithm", "max_evaluations", "rel_tolerance", "dt",          "zigzag_executes"};

}  // namespace

std::string target_kind_name(TargetKind k) {
  switch (k) {
    case TargetKind::SelfPropulsion:
      return "self_propulsion";
    case TargetKind::Overshoot1:
      return "overshoot1";
    case TargetKind::Overshoot2:
      return "overshoot2";
    case TargetKind::NomotoK:
      return "nomoto_K";
    case TargetKind::NomotoT:
      return "nomoto_T";
  }
  return "?";
}

CalibrationSpec read_calibration_spec(const std::string& path) {
  if (!paths::is_file(path)) throw InputError({path, 0, ""}, "calibration spec not found");
  const io::XmlSection x = io::load_xml(path);
  CalibrationSpec spec;
  spec.file = path;
  const std::string base = fs::path(path).parent_path().string();
  for (const auto& c : x.coeffs)
    if (!kSpecFields.count(lower(c.name))) {
      std::string known;
      for (const auto& k : kSpecFields) known += (known.empty() ? "" : ", ") + k;
      throw InputError(x.where(c),
                       "unknown calibration field '" + c.name + "' (known: " + known + ")");
    }
  spec.name = x.attribute("name").value_or(x.string_or("name", fs::path(path).stem().string()));
  spec.base_ship = resolve(base, x.string("base_ship"));
  spec.output_ship = resolve(base, x.string("output_ship"));
  spec.report = resolve(base, x.string("report"));
  if (!paths::exists(spec.base_ship))
    throw InputError(x.where(x.require("base_ship")),
                     "base ship '" + spec.base_ship + "' does not exist");
  spec.scale = x.real("scale");
  if (!(spec.scale >= 1)) throw InputError(x.where(x.require("scale")), "scale must be >= 1");
  spec.algorithm = x.string_or("algorithm", spec.algorithm);
  // Looked up by name here: nlopt::opt(const char*) stores nlopt_algorithm_from_string's -1 for
  // an unknown name in the enum before it checks it (undefined behaviour, found by
  // fuzz_calibration).
  bool known = false;
  for (int a = 0; a < NLOPT_NUM_ALGORITHMS && !known; ++a)
    known = spec.algorithm == nlopt_algorithm_to_string(static_cast<nlopt_algorithm>(a));
  if (!known) {
    throw InputError(x.where(x.require("algorithm")),
                     "unknown NLopt algorithm '" + spec.algorithm +
                         "' (e.g. LN_BOBYQA, LN_NELDERMEAD, LN_COBYLA)");
  }
  spec.max_evaluations = static_cast<int>(x.integer_or("max_evaluations", spec.max_evaluations));
  if (spec.max_evaluations < 1)
    throw InputError(x.where(x.require("max_evaluations")), "max_evaluations must be >= 1");
  spec.rel_tolerance = x.real_or("rel_tolerance", spec.rel_tolerance);
  if (x.has("dt")) {
    spec.dt = x.real("dt", "s", "s");
    if (!(*spec.dt > 0)) throw InputError(x.where(x.require("dt")), "dt must be positive");
  }
  spec.zigzag_executes = static_cast<int>(x.integer_or("zigzag_executes", spec.zigzag_executes));
  if (spec.zigzag_executes < 3)
    throw InputError(x.where(x.require("zigzag_executes")),
                     "zigzag_executes must be >= 3 (two overshoots need three reversals)");
  for (const auto& t : x.tables) throw InputError(t.where(), "tables belong inside a <stage>");
  for (const auto& s : x.sections) {
    if (lower(s.tag) != "stage")
      throw InputError(s.where(), "unknown section <" + s.tag + "> (expected <stage>)");
    CalibrationStage st;
    st.name = s.attribute("name").value_or("stage " + std::to_string(spec.stages.size() + 1));
    const auto ukc = s.attribute("ukc");
    if (!ukc) throw InputError(s.where(), "a <stage> needs ukc=\"<percent of the draft>\"");
    st.ukc_pct = io::parse_real(*ukc, s.where());
    if (!(st.ukc_pct > 0)) throw InputError(s.where(), "ukc must be positive");
    const io::XmlTable& pt = s.require_table("parameters");
    for (std::size_t r = 0; r < pt.rows(); ++r) {
      CalibrationParameter p;
      p.where = pt.where(r);
      auto cell = [&](const char* col) {
        const auto c = pt.find_col(col);
        if (!c)
          throw InputError(pt.where(),
                           std::string("parameters table needs a column '") + col + "'");
        return trim(pt.cells[r][*c]);
      };
      p.name = cell("name");
      p.file = cell("file");
      p.table = cell("table");
      p.columns = split_ws(cell("columns"));
      p.lower = pt.number(r, "lower", "-");
      p.upper = pt.number(r, "upper", "-");
      p.initial = pt.find_col("initial") ? pt.number(r, "initial", "-") : 1.0;
      if (p.name.empty() || p.file.empty() || p.table.empty() || p.columns.empty())
        throw InputError(p.where, "a parameter needs name, file, table and columns");
      if (!(p.lower > 0 && p.lower < p.upper && p.initial >= p.lower && p.initial <= p.upper))
        throw InputError(p.where, "parameter '" + p.name +
                                      "': need 0 < lower <= initial <= upper, lower < upper");
      if (!paths::is_file(fs::path(spec.base_ship) / p.file))
        throw InputError(p.where, "parameter '" + p.name + "': file '" + p.file +
                                      "' is not in the base ship folder");
      st.parameters.push_back(p);
    }
    const io::XmlTable& tt = s.require_table("targets");
    for (std::size_t r = 0; r < tt.rows(); ++r) {
      CalibrationTarget t;
      t.where = tt.where(r);
      const auto kc = tt.find_col("kind");
      if (!kc) throw InputError(tt.where(), "targets table needs a column 'kind'");
      t.kind = parse_kind(tt.cells[r][*kc], t.where);
      t.speed_kn = tt.number(r, "speed", "m/s", "kn") / units::knot;
      if (!(t.speed_kn > 0)) throw InputError(t.where, "target speed must be positive");
      if (t.kind != TargetKind::SelfPropulsion) {
        const auto zc = tt.find_col("zigzag");
        if (!zc) throw InputError(tt.where(), "targets table needs a column 'zigzag'");
        parse_zigzag(tt.cells[r][*zc], t.where, t);
      }
      t.recorded = tt.number(r, "value", "-");
      t.weight = tt.find_col("weight") ? tt.number(r, "weight", "-") : 1.0;
      t.tolerance = tt.number(r, "tolerance", "-");
      const auto tc = tt.find_col("tolerance_type");
      const std::string tol_type = tc ? lower(trim(tt.cells[r][*tc])) : "absolute";
      if (tol_type != "absolute" && tol_type != "relative")
        throw InputError(t.where,
                         "tolerance_type must be absolute or relative (got '" + tol_type + "')");
      t.relative = tol_type == "relative";
      if (!(t.tolerance > 0)) throw InputError(t.where, "tolerance must be positive");
      if (!(t.weight >= 0)) throw InputError(t.where, "weight must be >= 0");
      char buf[96];
      if (t.kind == TargetKind::SelfPropulsion)
        std::snprintf(buf, sizeof buf, "%g kn", t.speed_kn);
      else
        std::snprintf(buf, sizeof buf, "%s%g/%g %g kn", t.side > 0 ? "+" : "-", t.rudder_deg,
                      t.heading_deg, t.speed_kn);
      t.label = buf;
      st.targets.push_back(t);
    }
    if (st.targets.empty()) throw InputError(s.where(), "stage '" + st.name + "' has no targets");
    spec.stages.push_back(std::move(st));
  }
  if (spec.stages.empty()) throw InputError(x.where(), "calibration spec has no <stage>");
  // Stages are fitted independently: they must not scale the same table column.
  std::set<std::string> used;
  for (const auto& st : spec.stages) {
    std::set<std::string> mine;
    for (const auto& p : st.parameters)
      for (const auto& c : p.columns) mine.insert(p.file + ":" + p.table + ":" + c);
    for (const auto& k : mine)
      if (!used.insert(k).second)
        throw InputError(x.where(), "two stages scale the same table column " + k +
                                        " (stages are fitted independently)");
  }
  return spec;
}

// ------------------------------------------------------------------ ship files

ShipFiles load_ship_files(const std::string& base_dir) {
  ShipFiles files;
  const fs::path dir(base_dir);
  files["ship.xml"] = io::load_xml((dir / "ship.xml").string());
  for (const auto* c : files["ship.xml"].sections_named("component"))
    if (const auto f = c->attribute("file")) files[*f] = io::load_xml((dir / *f).string());
  return files;
}

namespace {
int scale_tables(io::XmlSection& s, const CalibrationParameter& p, double f) {
  int n = 0;
  for (auto& t : s.tables) {
    if (t.name != p.table) continue;
    for (const auto& col : p.columns) {
      const auto c = t.find_col(col);
      if (!c)
        throw InputError(p.where, "parameter '" + p.name + "': table " + p.table +
                                      " has no column '" + col + "'");
      for (std::size_t r = 0; r < t.rows(); ++r) {
        const double v = io::parse_real(t.cells[r][*c], t.where(r));
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.10g", v * f);
        t.cells[r][*c] = buf;
      }
    }
    ++n;
  }
  for (auto& sub : s.sections) n += scale_tables(sub, p, f);
  return n;
}
}  // namespace

void apply_factors(ShipFiles& files, const std::vector<CalibrationParameter>& params,
                   const std::vector<double>& factors) {
  if (params.size() != factors.size())
    throw SimulationError("apply_factors: one factor per parameter expected");
  for (std::size_t i = 0; i < params.size(); ++i) {
    const auto& p = params[i];
    const auto it = files.find(p.file);
    if (it == files.end())
      throw InputError(p.where, "parameter '" + p.name + "': '" + p.file +
                                    "' is not ship.xml or a file it references");
    if (scale_tables(it->second, p, factors[i]) == 0)
      throw InputError(p.where,
                       "parameter '" + p.name + "': no table '" + p.table + "' in " + p.file);
  }
}

void write_ship_files(const ShipFiles& files, const std::string& dir, const std::string& header) {
  fs::create_directories(dir);
  for (const auto& [name, sec] : files)
    io::write_file_atomic((fs::path(dir) / name).string(), io::xml_document(sec, header));
}

// ------------------------------------------------------------------ evaluation

double TargetResult::error() const {
  const double e = simulated - target.recorded;
  return target.relative ? e / target.recorded : e;
}
bool TargetResult::within() const {
  return std::isfinite(simulated) && std::abs(error()) <= target.tolerance;
}

namespace {

struct ZigzagOutcome {
  double o1 = NAN, o2 = NAN, K = NAN, T = NAN;  // deg, deg, 1/s, s (full scale)
};

PilotSpecPtr zigzag_spec(double a_deg, double b_deg, int side, int executes) {
  auto z = std::make_shared<manoeuvres::ZigzagSpec>();
  z->rudder = units::deg(a_deg);
  z->heading_change = units::deg(b_deg);
  z->side = side > 0 ? +1 : -1;
  z->executes = executes;
  return z;
}

ZigzagOutcome run_zigzag(const std::shared_ptr<const ShipModel>& ship, const CalibrationSpec& spec,
                         double ukc, const CalibrationTarget& t) {
  Scenario s;
  s.name = "calibration zigzag";
  s.pilot = zigzag_spec(t.rudder_deg, t.heading_deg, t.side, spec.zigzag_executes);
  s.environment = uniform_environment(std::nullopt, ukc, "calibration");
  s.speed = t.speed_kn * units::knot;
  s.dt = spec.dt;
  if (spec.dt) s.output_period = *spec.dt * std::max(1.0, std::round(1.0 / *spec.dt));
  s.duration = 40.0 * ship->particulars.lpp / s.speed;  // safety limit
  ZigzagOutcome z;
  RunOutput out;
  try {
    out = run_scenario(s, ship);
  } catch (const SimulationError&) {
    return z;  // e.g. the speed cannot be reached at max_rps: every KPI undefined (NaN)
  }
  auto get = [&](const char* key) {
    const auto& k = out.kpis;
    return k.contains(key) && k[key].is_number() ? k[key].get<double>() : NAN;
  };
  z.o1 = get("first_overshoot_deg");
  z.o2 = get("second_overshoot_deg");
  const Trajectory& tr = out.result.trajectory;
  const auto time = tr.series("time");
  auto r = tr.series("r");
  auto d = tr.series("rudder1");
  std::vector<double> tt, rr, dd;
  for (std::size_t i = 0; i < time.size(); ++i) {
    tt.push_back(time[i]);
    rr.push_back(units::deg(r[i]));
    dd.push_back(units::deg(d[i]));
  }
  if (tt.size() >= 10) {
    try {
      const NomotoFit f = identify_nomoto(tt, rr, dd);
      z.K = f.K;
      z.T = f.T;
    } catch (const std::exception&) {
    }
  }
  return z;
}

}  // namespace

std::vector<TargetResult> evaluate_stage(const ShipModel& ship_ref, const CalibrationSpec& spec,
                                         const CalibrationStage& stage) {
  // A non-owning shared_ptr: run_scenario wants one, the caller owns the model.
  std::shared_ptr<const ShipModel> ship(&ship_ref, [](const ShipModel*) {});
  const double sq = std::sqrt(spec.scale);
  std::map<std::string, ZigzagOutcome> runs;
  std::vector<TargetResult> out;
  UniformEnvironment env;
  env.rho = ship->particulars.rho;
  env.depth = ship->particulars.draft * (1.0 + stage.ukc_pct / 100.0);
  for (const auto& t : stage.targets) {
    TargetResult r;
    r.target = t;
    r.stage = stage.name;
    r.ukc_pct = stage.ukc_pct;
    r.simulated = NAN;
    if (t.kind == TargetKind::SelfPropulsion) {
      try {
        r.simulated = self_propulsion_rps(*ship, env, t.speed_kn * units::knot) * sq;
      } catch (const SimulationError&) {
      }
    } else {
      char key[96];
      std::snprintf(key, sizeof key, "%g|%g|%g|%d", t.speed_kn, t.rudder_deg, t.heading_deg,
                    t.side);
      auto it = runs.find(key);
      if (it == runs.end()) it = runs.emplace(key, run_zigzag(ship, spec, stage.ukc_pct, t)).first;
      const ZigzagOutcome& z = it->second;
      switch (t.kind) {
        case TargetKind::Overshoot1:
          r.simulated = z.o1;
          break;
        case TargetKind::Overshoot2:
          r.simulated = z.o2;
          break;
        case TargetKind::NomotoK:
          r.simulated = z.K * sq;
          break;
        case TargetKind::NomotoT:
          r.simulated = z.T / sq;
          break;
        default:
          break;
      }
    }
    out.push_back(r);
  }
  return out;
}

double calibration_cost(const std::vector<TargetResult>& rs) {
  double c = 0;
  for (const auto& r : rs) {
    if (!std::isfinite(r.simulated)) {
      c += 1e6;
      continue;
    }
    const double e = r.error() / r.target.tolerance;
    c += r.target.weight * e * e;
  }
  return c;
}

// ------------------------------------------------------------------ fitting

namespace {

std::shared_ptr<const ShipModel> ship_with(const ShipFiles& base, const CalibrationStage& st,
                                           const std::vector<double>& f, const std::string& dir) {
  ShipFiles files = base;
  apply_factors(files, st.parameters, f);
  write_ship_files(files, dir, "");
  return load_ship(dir);
}

StageFit fit_stage(const CalibrationSpec& spec, const CalibrationStage& st, const ShipFiles& base,
                   const std::string& work_dir, std::ostream* log, std::mutex& log_mutex) {
  StageFit fit;
  fit.stage = st.name;
  const std::size_t n = st.parameters.size();
  std::vector<double> x0(n), lo(n), hi(n);
  for (std::size_t i = 0; i < n; ++i) {
    x0[i] = st.parameters[i].initial;
    lo[i] = st.parameters[i].lower;
    hi[i] = st.parameters[i].upper;
  }
  {
    const auto ship = ship_with(base, st, std::vector<double>(n, 1.0), work_dir);
    fit.before = evaluate_stage(*ship, spec, st);
    fit.cost_before = calibration_cost(fit.before);
  }
  // Targets of weight 0 are reported but not fitted (and not simulated while fitting).
  CalibrationStage fitted = st;
  fitted.targets.clear();
  for (const auto& t : st.targets)
    if (t.weight > 0) fitted.targets.push_back(t);
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_x = x0;
  int evals = 0;
  auto objective = [&](const std::vector<double>& x) {
    const auto ship = ship_with(base, st, x, work_dir);
    const double c = calibration_cost(evaluate_stage(*ship, spec, fitted));
    ++evals;
    if (c < best) {
      best = c;
      best_x = x;
    }
    if (log) {
      std::lock_guard<std::mutex> lk(log_mutex);
      *log << "  [" << st.name << "] eval " << evals << " cost " << c << "  x =";
      for (double v : x) *log << " " << v;
      *log << "\n" << std::flush;
    }
    return c;
  };
  if (n > 0) {
    nlopt::opt opt(spec.algorithm.c_str(), static_cast<unsigned>(n));
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    opt.set_maxeval(spec.max_evaluations);
    opt.set_xtol_rel(spec.rel_tolerance);
    std::vector<double> step(n);
    for (std::size_t i = 0; i < n; ++i)
      step[i] = 0.25 * std::min(hi[i] - x0[i], x0[i] - lo[i]) + 1e-3;
    opt.set_initial_step(step);
    std::function<double(const std::vector<double>&)> fn = objective;
    opt.set_min_objective(
        [](unsigned m, const double* x, double*, void* data) {
          const auto& f = *static_cast<std::function<double(const std::vector<double>&)>*>(data);
          return f(std::vector<double>(x, x + m));
        },
        &fn);
    std::vector<double> x = x0;
    double fx = 0;
    try {
      opt.optimize(x, fx);
    } catch (const nlopt::roundoff_limited&) {
    } catch (const std::runtime_error& e) {
      // NLopt stops with an exception on some failures; the best point seen is kept.
      if (log) {
        std::lock_guard<std::mutex> lk(log_mutex);
        *log << "  [" << st.name << "] optimizer stopped: " << e.what() << "\n";
      }
    }
  }
  fit.factors = best_x;
  fit.evaluations = evals;
  return fit;
}

}  // namespace

CalibrationResult calibrate(const CalibrationSpec& spec, int threads, std::ostream* log) {
  const auto t0 = std::chrono::steady_clock::now();
  const ShipFiles base = load_ship_files(spec.base_ship);
  CalibrationResult res;
  res.stages.resize(spec.stages.size());
  std::mutex log_mutex;
  const fs::path work =
      fs::temp_directory_path() / ("ftsim_calibrate_" + std::to_string(::getpid()));
  std::atomic<std::size_t> next{0};
  std::vector<std::string> errors(spec.stages.size());
  auto worker = [&]() {
    for (std::size_t i = next++; i < spec.stages.size(); i = next++) {
      try {
        res.stages[i] = fit_stage(spec, spec.stages[i], base,
                                  (work / ("stage" + std::to_string(i))).string(), log, log_mutex);
      } catch (const std::exception& e) {
        errors[i] = e.what();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int k = 0; k < std::max(1, threads); ++k) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  for (std::size_t i = 0; i < errors.size(); ++i)
    if (!errors[i].empty())
      throw SimulationError("calibration stage '" + spec.stages[i].name + "' failed: " + errors[i]);

  // The calibrated ship: every stage's factors on the base ship.
  ShipFiles files = base;
  std::ostringstream hdr;
  hdr << "Written by `ftsim calibrate " << spec.file << "` from " << spec.base_ship
      << " (do not edit by hand). Factors:";
  for (std::size_t i = 0; i < spec.stages.size(); ++i) {
    apply_factors(files, spec.stages[i].parameters, res.stages[i].factors);
    for (std::size_t k = 0; k < spec.stages[i].parameters.size(); ++k) {
      char buf[160];
      std::snprintf(buf, sizeof buf, " %s=%.4f", spec.stages[i].parameters[k].name.c_str(),
                    res.stages[i].factors[k]);
      hdr << buf;
    }
  }
  hdr << ". See calibration_report.md.";
  write_ship_files(files, spec.output_ship, hdr.str());
  fs::remove_all(work);

  // "After": the written ship, evaluated exactly as the regression does.
  const auto ship = load_ship(spec.output_ship);
  for (std::size_t i = 0; i < spec.stages.size(); ++i) {
    res.stages[i].after = evaluate_stage(*ship, spec, spec.stages[i]);
    res.stages[i].cost_after = calibration_cost(res.stages[i].after);
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  io::write_file_atomic(spec.report, report_markdown(spec, res));
  std::vector<TargetResult> after, before;
  for (const auto& s : res.stages) {
    after.insert(after.end(), s.after.begin(), s.after.end());
    before.insert(before.end(), s.before.begin(), s.before.end());
  }
  io::write_file_atomic(fs::path(spec.report).replace_extension(".csv").string(),
                        results_csv(after, &before));
  return res;
}

std::vector<TargetResult> regression(const CalibrationSpec& spec, const std::string& ship_dir) {
  const auto ship = load_ship(ship_dir.empty() ? spec.output_ship : ship_dir);
  std::vector<TargetResult> all;
  for (const auto& st : spec.stages) {
    auto r = evaluate_stage(*ship, spec, st);
    all.insert(all.end(), r.begin(), r.end());
  }
  return all;
}

namespace {
std::string fmt(const char* f, double v) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
std::string unit_of(TargetKind k) {
  switch (k) {
    case TargetKind::SelfPropulsion:
      return "rps (model)";
    case TargetKind::Overshoot1:
    case TargetKind::Overshoot2:
      return "deg";
    case TargetKind::NomotoK:
      return "1/s (model)";
    case TargetKind::NomotoT:
      return "s (model)";
  }
  return "";
}
std::string err_text(const TargetResult& r) {
  if (!std::isfinite(r.simulated)) return "n/a";
  return r.target.relative ? fmt("%+.1f %%", 100 * r.error()) : fmt("%+.2f", r.error());
}
std::string tol_text(const CalibrationTarget& t) {
  return t.relative ? fmt("+-%.0f %%", 100 * t.tolerance) : fmt("+-%.2f", t.tolerance);
}
}  // namespace

std::string report_markdown(const CalibrationSpec& spec, const CalibrationResult& res) {
  std::ostringstream o;
  o << "# Calibration report: " << spec.name << "\n\n";
  o << "Written by `ftsim calibrate " << spec.file << "` (" << spec.algorithm << ", at most "
    << spec.max_evaluations << " evaluations per stage). Run time " << fmt("%.0f", res.seconds)
    << " s.\n\n";
  o << "Base ship `" << spec.base_ship << "`, calibrated ship `" << spec.output_ship << "`.\n"
    << "Recorded values are MODEL scale (1/" << spec.scale
    << "); the full-scale simulation is Froude-scaled (rps x sqrt(lambda), K x sqrt(lambda), "
       "T / sqrt(lambda)); overshoots are angles. K and T come from `identify_nomoto` on the "
       "simulated zigzag (rudder order to the last reversal). 'before' = base ship (all factors "
       "1), 'after' = the written ship.\n\n";
  o << "## Factors\n\n| stage | parameter | table | columns | factor | bounds "
       "|\n|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < spec.stages.size(); ++i)
    for (std::size_t k = 0; k < spec.stages[i].parameters.size(); ++k) {
      const auto& p = spec.stages[i].parameters[k];
      std::string cols;
      for (const auto& c : p.columns) cols += (cols.empty() ? "" : " ") + c;
      o << "| " << spec.stages[i].name << " | " << p.name << " | " << p.file << ":" << p.table
        << " | " << cols << " | " << fmt("%.4f", res.stages[i].factors[k]) << " | [" << p.lower
        << ", " << p.upper << "] |\n";
    }
  o << "\n## Targets\n\n| stage | UKC % | target | case | unit | recorded | before | after | error "
       "| tolerance | ok |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : res.stages)
    for (std::size_t j = 0; j < s.after.size(); ++j) {
      const auto& a = s.after[j];
      const auto& b = s.before[j];
      o << "| " << s.stage << " | " << a.ukc_pct << " | " << target_kind_name(a.target.kind)
        << " | " << a.target.label << " | " << unit_of(a.target.kind) << " | "
        << fmt("%.4g", a.target.recorded) << " | " << fmt("%.4g", b.simulated) << " | "
        << fmt("%.4g", a.simulated) << " | " << err_text(a) << " | " << tol_text(a.target) << " | "
        << (a.within() ? "yes" : "NO") << " |\n";
    }
  o << "\n## Cost per stage\n\n| stage | cost before | cost after | evaluations "
       "|\n|---|---|---|---|\n";
  for (const auto& s : res.stages)
    o << "| " << s.stage << " | " << fmt("%.4g", s.cost_before) << " | "
      << fmt("%.4g", s.cost_after) << " | " << s.evaluations << " |\n";
  return o.str();
}

std::string results_csv(const std::vector<TargetResult>& after,
                        const std::vector<TargetResult>* before) {
  std::ostringstream o;
  o << "stage,ukc_pct,kind,case,recorded,";
  if (before) o << "before,";
  o << "simulated,error,tolerance,tolerance_type,within\n";
  for (std::size_t i = 0; i < after.size(); ++i) {
    const auto& a = after[i];
    o << "\"" << a.stage << "\"," << a.ukc_pct << "," << target_kind_name(a.target.kind) << ","
      << a.target.label << "," << fmt("%.6g", a.target.recorded) << ",";
    if (before) o << fmt("%.6g", (*before)[i].simulated) << ",";
    o << fmt("%.6g", a.simulated) << "," << fmt("%.6g", a.error()) << ","
      << fmt("%.6g", a.target.tolerance) << "," << (a.target.relative ? "relative" : "absolute")
      << "," << (a.within() ? 1 : 0) << "\n";
  }
  return o.str();
}

}  // namespace ftsim::analysis
