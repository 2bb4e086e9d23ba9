// Calibration of a tabular ship against recorded tests; see calibration.hpp.
#include "ftsim/analysis/calibration.hpp"

#include <unistd.h>

#include <Eigen/Dense>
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
#include "ftsim/record/safe_output.hpp"
#include "ftsim/scenario/run_plan.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "ftsim/sim/steady_state.hpp"
#include "ftsim/sim/unreachable_speed.hpp"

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

std::string fmt_g(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

/// The `rows` cell as written in a spec (all, taper:A, at:V).
std::string rows_text(const RowSelect& r) {
  switch (r.kind) {
    case RowSelect::Kind::Taper:
      return "taper:" + fmt_g(r.value);
    case RowSelect::Kind::At:
      return "at:" + fmt_g(r.value);
    case RowSelect::Kind::All:
      break;
  }
  return "all";
}

/// The `columns` cell as written in a spec (space-separated).
std::string columns_text(const CalibrationParameter& p) {
  std::string cols;
  for (const auto& c : p.columns) cols += (cols.empty() ? "" : " ") + c;
  return cols;
}

using text::trim;

TargetKind parse_kind(const std::string& s, const SourceLocation& where) {
  const std::string k = lower(trim(s));
  if (k == "self_propulsion") return TargetKind::SelfPropulsion;
  if (k == "overshoot1") return TargetKind::Overshoot1;
  if (k == "overshoot2") return TargetKind::Overshoot2;
  if (k == "nomoto_k") return TargetKind::NomotoK;
  if (k == "nomoto_t") return TargetKind::NomotoT;
  if (k == "nomoto_k_ratio") return TargetKind::NomotoKRatio;
  if (k == "nomoto_t_ratio") return TargetKind::NomotoTRatio;
  throw InputError(where, "unknown target kind '" + s +
                              "' (known: self_propulsion, overshoot1, overshoot2, nomoto_K, "
                              "nomoto_T, nomoto_K_ratio, nomoto_T_ratio)");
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

const std::set<std::string> kSpecFields = {"name",        "description",     "base_ship",
                                           "output_ship", "report",          "scale",
                                           "algorithm",   "max_evaluations", "rel_tolerance",
                                           "dt",          "zigzag_executes", "prior_weight"};

/// The `rows` cell of a parameter: all | taper:A | at:V.
RowSelect parse_rows(const std::string& text, const SourceLocation& where) {
  const std::string s = lower(trim(text));
  RowSelect r;
  if (s.empty() || s == "all") return r;
  const auto colon = s.find(':');
  const std::string kind = trim(s.substr(0, colon));
  if (colon == std::string::npos || (kind != "taper" && kind != "at"))
    throw InputError(where, "rows must be all, taper:<A> or at:<value> (got '" + text + "')");
  r.kind = kind == "taper" ? RowSelect::Kind::Taper : RowSelect::Kind::At;
  r.value = io::parse_real(trim(s.substr(colon + 1)), where);
  if (r.kind == RowSelect::Kind::Taper && !(r.value > 0))
    throw InputError(where, "taper:<A> needs A > 0 (got '" + text + "')");
  return r;
}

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
    case TargetKind::NomotoKRatio:
      return "nomoto_K_ratio";
    case TargetKind::NomotoTRatio:
      return "nomoto_T_ratio";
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
  spec.prior_weight = x.real_or("prior_weight", 0.0);
  if (!(spec.prior_weight >= 0))
    throw InputError(x.where(x.require("prior_weight")), "prior_weight must be >= 0");
  for (const auto& t : x.tables) throw InputError(t.where(), "tables belong inside a <stage>");
  for (const auto& s : x.sections) {
    if (lower(s.tag) == "speed_factor") {
      SpeedFactorTable sf;
      sf.where = s.where();
      for (const auto& [key, value] : s.attributes)
        if (key != "file" && key != "table" && key != "Fn_h")
          throw InputError(s.where(), "unknown attribute '" + key +
                                          "' of <speed_factor> (known: file, table, Fn_h)");
      const auto file = s.attribute("file");
      const auto table = s.attribute("table");
      const auto fn = s.attribute("Fn_h");
      if (!file || !table || !fn)
        throw InputError(s.where(), "<speed_factor> needs file, table and Fn_h attributes");
      sf.file = *file;
      sf.table = *table;
      for (const auto& w : split_ws(*fn)) sf.fn_h.push_back(io::parse_real(w, s.where()));
      if (sf.fn_h.size() < 2)
        throw InputError(s.where(), "<speed_factor> needs at least two Fn_h values");
      for (std::size_t i = 0; i < sf.fn_h.size(); ++i)
        if (!(sf.fn_h[i] >= 0) || (i > 0 && !(sf.fn_h[i] > sf.fn_h[i - 1])))
          throw InputError(s.where(), "<speed_factor> Fn_h values must be >= 0 and increasing");
      if (!paths::is_file(fs::path(spec.base_ship) / sf.file))
        throw InputError(s.where(),
                         "<speed_factor>: file '" + sf.file + "' is not in the base ship folder");
      spec.speed_factors.push_back(sf);
      continue;
    }
    if (lower(s.tag) != "stage")
      throw InputError(s.where(),
                       "unknown section <" + s.tag + "> (expected <stage> or <speed_factor>)");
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
      if (pt.find_col("rows")) p.rows = parse_rows(cell("rows"), p.where);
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
      if (t.kind == TargetKind::NomotoKRatio || t.kind == TargetKind::NomotoTRatio) {
        if (!tt.find_col("ref_speed"))
          throw InputError(tt.where(), "a " + target_kind_name(t.kind) +
                                           " target needs a column 'ref_speed' (kn)");
        t.ref_speed_kn = tt.number(r, "ref_speed", "m/s", "kn") / units::knot;
        if (!(t.ref_speed_kn > 0) || std::abs(t.ref_speed_kn - t.speed_kn) < 1e-9)
          throw InputError(t.where, "ref_speed must be positive and differ from speed");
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
      else if (t.ref_speed_kn > 0)
        std::snprintf(buf, sizeof buf, "%s%g/%g %g/%g kn", t.side > 0 ? "+" : "-", t.rudder_deg,
                      t.heading_deg, t.speed_kn, t.ref_speed_kn);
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
/// The multiplier of row r under a parameter's row selection (x = the row's first cell).
double row_factor(const RowSelect& sel, double x, double f) {
  switch (sel.kind) {
    case RowSelect::Kind::All:
      return f;
    case RowSelect::Kind::Taper:
      return 1.0 + (f - 1.0) * std::max(0.0, 1.0 - std::abs(x) / sel.value);
    case RowSelect::Kind::At:
      return std::abs(x - sel.value) <= 1e-9 * std::max(1.0, std::abs(sel.value)) ? f : 1.0;
  }
  return f;
}

int scale_tables(io::XmlSection& s, const CalibrationParameter& p, double f) {
  int n = 0;
  for (auto& t : s.tables) {
    if (t.name != p.table) continue;
    int touched = 0;
    for (const auto& col : p.columns) {
      const auto c = t.find_col(col);
      if (!c)
        throw InputError(p.where, "parameter '" + p.name + "': table " + p.table +
                                      " has no column '" + col + "'");
      for (std::size_t r = 0; r < t.rows(); ++r) {
        const double x =
            p.rows.kind == RowSelect::Kind::All ? 0.0 : io::parse_real(t.cells[r][0], t.where(r));
        const double m = row_factor(p.rows, x, f);
        if (p.rows.kind == RowSelect::Kind::At && m == 1.0 && f != 1.0) continue;
        ++touched;
        if (m == 1.0) continue;
        const double v = io::parse_real(t.cells[r][*c], t.where(r));
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.10g", v * m);
        t.cells[r][*c] = buf;
      }
    }
    if (p.rows.kind == RowSelect::Kind::At && touched == 0 && f != 1.0)
      throw InputError(p.where, "parameter '" + p.name + "': table " + p.table + " has no row at " +
                                    fmt_g(p.rows.value));
    ++n;
  }
  for (auto& sub : s.sections) n += scale_tables(sub, p, f);
  return n;
}

const io::XmlTable* find_table_deep(const io::XmlSection& s, const std::string& name) {
  for (const auto& t : s.tables)
    if (t.name == name) return &t;
  for (const auto& sub : s.sections)
    if (const auto* t = find_table_deep(sub, name)) return t;
  return nullptr;
}
}  // namespace

void add_speed_factor_tables(ShipFiles& files, const std::vector<SpeedFactorTable>& tables) {
  for (const auto& sf : tables) {
    const auto it = files.find(sf.file);
    if (it == files.end())
      throw InputError(sf.where,
                       "<speed_factor>: '" + sf.file + "' is not ship.xml or a file it references");
    const io::XmlTable* base = find_table_deep(it->second, sf.table);
    if (!base)
      throw InputError(sf.where, "<speed_factor>: no table '" + sf.table + "' in " + sf.file);
    const std::string name = sf.table + "_speed_factor";
    if (find_table_deep(it->second, name))
      throw InputError(sf.where, "<speed_factor>: " + sf.file + " already has a table " + name);
    io::XmlTable t;
    t.name = name;
    t.file = base->file;
    t.line = base->line;
    t.cols.push_back({"Fn_h", "-", "", "", base->line});
    for (std::size_t c = 1; c < base->cols.size(); ++c) t.cols.push_back(base->cols[c]);
    for (double fn : sf.fn_h) {
      std::vector<std::string> row{fmt_g(fn)};
      row.resize(t.cols.size(), "1");
      t.cells.push_back(row);
      t.row_lines.push_back(base->line);
    }
    it->second.tables.push_back(std::move(t));
  }
}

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
  output::create_folders(dir);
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
    return z;  // the run failed: every KPI undefined (NaN)
  } catch (const UnreachableSpeedError&) {
    return z;  // the speed cannot be reached at max_rps: every KPI undefined (NaN)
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
                                         const CalibrationStage& stage, int jobs) {
  // A non-owning shared_ptr: run_scenario wants one, the caller owns the model.
  std::shared_ptr<const ShipModel> ship(&ship_ref, [](const ShipModel*) {});
  const double sq = std::sqrt(spec.scale);
  std::map<std::string, ZigzagOutcome> runs;
  std::vector<TargetResult> out;
  UniformEnvironment env;
  env.rho = ship->particulars.rho;
  env.depth = ship->particulars.draft * (1.0 + stage.ukc_pct / 100.0);
  auto key_of = [](double speed_kn, const CalibrationTarget& t) {
    char key[96];
    std::snprintf(key, sizeof key, "%g|%g|%g|%d", speed_kn, t.rudder_deg, t.heading_deg, t.side);
    return std::string(key);
  };
  if (jobs > 1) {
    // The stage's distinct zigzags first, on `jobs` threads (each run is independent and
    // deterministic, so the results are those of the serial loop below).
    std::vector<std::pair<std::string, CalibrationTarget>> todo;
    std::set<std::string> seen;
    for (const auto& t : stage.targets) {
      if (t.kind == TargetKind::SelfPropulsion) continue;
      for (double v : {t.speed_kn, t.ref_speed_kn}) {
        if (!(v > 0)) continue;
        if (v == t.ref_speed_kn && t.kind != TargetKind::NomotoKRatio &&
            t.kind != TargetKind::NomotoTRatio)
          continue;
        CalibrationTarget at = t;
        at.speed_kn = v;
        if (seen.insert(key_of(v, t)).second) todo.emplace_back(key_of(v, t), at);
      }
    }
    std::vector<ZigzagOutcome> done(todo.size());
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
      for (std::size_t i = next++; i < todo.size(); i = next++)
        done[i] = run_zigzag(ship, spec, stage.ukc_pct, todo[i].second);
    };
    std::vector<std::thread> pool;
    for (int k = 0; k < jobs; ++k) pool.emplace_back(worker);
    for (auto& th : pool) th.join();
    for (std::size_t i = 0; i < todo.size(); ++i) runs.emplace(todo[i].first, done[i]);
  }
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
      } catch (const UnreachableSpeedError&) {
      }
    } else {
      auto zigzag = [&](double speed_kn) -> const ZigzagOutcome& {
        const std::string key = key_of(speed_kn, t);
        auto it = runs.find(key);
        if (it == runs.end()) {
          CalibrationTarget at = t;
          at.speed_kn = speed_kn;
          it = runs.emplace(key, run_zigzag(ship, spec, stage.ukc_pct, at)).first;
        }
        return it->second;
      };
      const ZigzagOutcome& z = zigzag(t.speed_kn);
      // K' = K L / U, T' = T U / L: the ratio at two speeds is K2 U1 / (K1 U2), T2 U2 / (T1 U1).
      const double u_ratio = t.ref_speed_kn > 0 ? t.speed_kn / t.ref_speed_kn : 1.0;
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
        case TargetKind::NomotoKRatio:
          r.simulated = z.K / zigzag(t.ref_speed_kn).K / u_ratio;
          break;
        case TargetKind::NomotoTRatio:
          r.simulated = z.T / zigzag(t.ref_speed_kn).T * u_ratio;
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

std::shared_ptr<const ShipModel> ship_from_files(const ShipFiles& files, const std::string& dir) {
  return load_ship(
      (fs::path(dir) / "ship.xml").string(), files.at("ship.xml"), [&](const std::string& name) {
        const auto it = files.find(name);
        if (it == files.end())
          throw InputError({(fs::path(dir) / name).string(), 0, ""}, "ship file not found");
        return it->second;
      });
}

namespace {

/// The base ship with a stage's factors, loaded from the edited sections in memory: nothing is
/// written or read during a fit. `dir` names the ship (its source_dir) as if it had been
/// written there, so the model is the one the written files would give.
std::shared_ptr<const ShipModel> ship_with(const ShipFiles& base, const CalibrationStage& st,
                                           const std::vector<double>& f, const std::string& dir) {
  ShipFiles files = base;
  apply_factors(files, st.parameters, f);
  return ship_from_files(files, dir);
}

double round_factor(double f) {
  const double k = std::pow(10.0, kFactorDecimals);
  return std::round(f * k) / k;
}

/// Normalised residuals sqrt(w) e / tol of the targets (NaN: a large residual).
std::vector<double> residuals(const std::vector<TargetResult>& rs, bool unit_weights) {
  std::vector<double> out;
  for (const auto& r : rs) {
    const double w = unit_weights ? 1.0 : r.target.weight;
    out.push_back(std::isfinite(r.simulated) ? std::sqrt(w) * r.error() / r.target.tolerance : 1e3);
  }
  return out;
}

/// Singular values (descending) and right singular vectors of J (rows: residuals).
void svd(const std::vector<std::vector<double>>& cols, std::vector<double>& sv,
         std::vector<std::vector<double>>* weakest) {
  const Eigen::Index n = static_cast<Eigen::Index>(cols.size());
  const Eigen::Index m = n ? static_cast<Eigen::Index>(cols[0].size()) : 0;
  Eigen::MatrixXd J(m, n);
  for (Eigen::Index k = 0; k < n; ++k)
    for (Eigen::Index i = 0; i < m; ++i)
      J(i, k) = cols[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
  Eigen::JacobiSVD<Eigen::MatrixXd> d(J, Eigen::ComputeThinV);
  sv.assign(d.singularValues().data(), d.singularValues().data() + d.singularValues().size());
  if (weakest) {
    weakest->clear();
    const Eigen::Index q = d.singularValues().size();
    for (Eigen::Index j = q - 1; j >= std::max<Eigen::Index>(0, q - 2); --j) {
      std::vector<double> v(static_cast<std::size_t>(n));
      Eigen::Index big = 0;
      for (Eigen::Index k = 0; k < n; ++k)
        if (std::abs(d.matrixV()(k, j)) > std::abs(d.matrixV()(big, j))) big = k;
      const double sign = d.matrixV()(big, j) < 0 ? -1.0 : 1.0;  // largest entry positive
      for (Eigen::Index k = 0; k < n; ++k)
        v[static_cast<std::size_t>(k)] = sign * d.matrixV()(k, j);
      weakest->push_back(v);
    }
  }
}

StageFit fit_stage(const CalibrationSpec& spec, const CalibrationStage& st, const ShipFiles& base,
                   const std::string& work_dir, const CalibrateOptions& opts, std::mutex& log_mutex,
                   int target_jobs) {
  std::ostream* log = opts.progress;
  StageFit fit;
  fit.stage = st.name;
  const std::size_t n = st.parameters.size();
  // The optimiser works in ln(factor): factors multiply, and the prior is symmetric in them.
  std::vector<double> x0(n), lo(n), hi(n);
  for (std::size_t i = 0; i < n; ++i) {
    x0[i] = std::log(st.parameters[i].initial);
    lo[i] = std::log(st.parameters[i].lower);
    hi[i] = std::log(st.parameters[i].upper);
  }
  auto factors_of = [&](const std::vector<double>& x) {
    std::vector<double> f(n);
    for (std::size_t i = 0; i < n; ++i) f[i] = std::exp(x[i]);
    return f;
  };
  {
    const auto ship = ship_with(base, st, std::vector<double>(n, 1.0), work_dir);
    fit.before = evaluate_stage(*ship, spec, st, target_jobs);
    fit.cost_before = calibration_cost(fit.before);
  }
  // Targets of weight 0 (or at the left-out speed) are reported but not fitted (and not
  // simulated while fitting).
  CalibrationStage fitted = st;
  fitted.targets.clear();
  for (const auto& t : st.targets) {
    const bool left_out =
        opts.exclude_speed_kn && std::abs(t.speed_kn - *opts.exclude_speed_kn) < 1e-9;
    if (t.weight > 0 && !left_out) fitted.targets.push_back(t);
  }
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_x = x0;
  int evals = 0;
  auto objective = [&](const std::vector<double>& x) {
    const auto ship = ship_with(base, st, factors_of(x), work_dir);
    double c = calibration_cost(evaluate_stage(*ship, spec, fitted, target_jobs));
    for (double v : x) c += spec.prior_weight * v * v;
    ++evals;
    if (c < best) {
      best = c;
      best_x = x;
    }
    if (log) {
      std::lock_guard<std::mutex> lk(log_mutex);
      *log << "  [" << st.name << "] eval " << evals << " cost " << c << "  f =";
      for (double v : x) *log << " " << std::exp(v);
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
    // Initial steps: 20 % in ln f, less where a bound is closer (half the distance to it).
    std::vector<double> step(n);
    for (std::size_t i = 0; i < n; ++i)
      step[i] = std::max(1e-3, std::min(0.2, 0.5 * std::min(hi[i] - x0[i], x0[i] - lo[i])));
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
  fit.factors = factors_of(best_x);
  for (double& f : fit.factors) f = round_factor(f);
  fit.evaluations = evals;

  if (opts.identifiability && n > 0) {
    // Central differences in ln f (step 0.02, i.e. +-2 %) about the rounded fit.
    const double h = 0.02;
    std::vector<std::vector<double>> jf(n), ja(n);
    for (std::size_t k = 0; k < n; ++k) {
      std::vector<double> up = fit.factors, dn = fit.factors;
      up[k] *= std::exp(h);
      dn[k] *= std::exp(-h);
      const auto ru = evaluate_stage(*ship_with(base, st, up, work_dir), spec, st, target_jobs);
      const auto rd = evaluate_stage(*ship_with(base, st, dn, work_dir), spec, st, target_jobs);
      std::vector<TargetResult> fu, fd;
      for (std::size_t i = 0; i < st.targets.size(); ++i)
        for (const auto& t : fitted.targets)
          if (t.label == st.targets[i].label && t.kind == st.targets[i].kind) {
            fu.push_back(ru[i]);
            fd.push_back(rd[i]);
          }
      for (const auto* set : {&jf, &ja}) {
        const bool all = set == &ja;
        const auto a = residuals(all ? ru : fu, all);
        const auto b = residuals(all ? rd : fd, all);
        std::vector<double> col(a.size());
        for (std::size_t i = 0; i < a.size(); ++i) col[i] = (a[i] - b[i]) / (2 * h);
        (all ? ja : jf)[k] = col;
      }
    }
    svd(jf, fit.identifiability.singular_fitted, &fit.identifiability.weakest_fitted);
    svd(ja, fit.identifiability.singular_all_cases, nullptr);
  }
  return fit;
}

}  // namespace

CalibrationResult calibrate(const CalibrationSpec& spec, int threads, std::ostream* log) {
  CalibrateOptions o;
  o.threads = threads;
  o.progress = log;
  return calibrate(spec, o);
}

CalibrationResult fit_calibration(const CalibrationSpec& spec, const CalibrateOptions& opts) {
  ShipFiles base = load_ship_files(spec.base_ship);
  add_speed_factor_tables(base, spec.speed_factors);
  CalibrationResult res;
  res.stages.resize(spec.stages.size());
  std::mutex log_mutex;
  // The stages' ships are built in memory; this folder only names them (never created).
  const fs::path work =
      fs::temp_directory_path() / ("ftsim_calibrate_" + std::to_string(::getpid()));
  std::atomic<std::size_t> next{0};
  std::vector<std::string> errors(spec.stages.size());
  // Threads beyond one per stage run a stage's zigzags in parallel (e.g. one stage on 2 threads).
  const int stage_threads =
      std::max(1, std::min(opts.threads, static_cast<int>(spec.stages.size())));
  const int target_jobs = std::max(1, opts.threads / stage_threads);
  auto worker = [&]() {
    for (std::size_t i = next++; i < spec.stages.size(); i = next++) {
      try {
        res.stages[i] =
            fit_stage(spec, spec.stages[i], base, (work / ("stage" + std::to_string(i))).string(),
                      opts, log_mutex, target_jobs);
      } catch (const std::exception& e) {
        errors[i] = e.what();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int k = 0; k < stage_threads; ++k) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  for (std::size_t i = 0; i < errors.size(); ++i)
    if (!errors[i].empty())
      throw SimulationError("calibration stage '" + spec.stages[i].name + "' failed: " + errors[i]);
  return res;
}

CalibrationResult calibrate(const CalibrationSpec& spec, const CalibrateOptions& opts) {
  const auto t0 = std::chrono::steady_clock::now();
  CalibrationResult res = fit_calibration(spec, opts);
  const std::string out_dir = opts.output_dir.empty() ? spec.output_ship : opts.output_dir;
  const std::string report_path =
      opts.output_dir.empty() ? spec.report
                              : (fs::path(opts.output_dir) / "calibration_report.md").string();
  write_calibrated_ship(spec, res, out_dir);

  // "After": the written ship, evaluated exactly as the regression does.
  const auto ship = load_ship(out_dir);
  for (std::size_t i = 0; i < spec.stages.size(); ++i) {
    res.stages[i].after = evaluate_stage(*ship, spec, spec.stages[i]);
    res.stages[i].cost_after = calibration_cost(res.stages[i].after);
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  io::write_file_atomic(report_path, report_markdown(spec, res, opts));
  std::vector<TargetResult> after, before;
  for (const auto& s : res.stages) {
    after.insert(after.end(), s.after.begin(), s.after.end());
    before.insert(before.end(), s.before.begin(), s.before.end());
  }
  io::write_file_atomic(fs::path(report_path).replace_extension(".csv").string(),
                        results_csv(after, &before));
  return res;
}

void write_calibrated_ship(const CalibrationSpec& spec, const CalibrationResult& res,
                           const std::string& out_dir) {
  ShipFiles base = load_ship_files(spec.base_ship);
  add_speed_factor_tables(base, spec.speed_factors);
  // The calibrated ship: every stage's (rounded) factors on the base ship. Nothing in the files
  // depends on the run (no time, no path of a temporary folder): a rerun writes the same bytes.
  ShipFiles files = base;
  std::ostringstream hdr;
  hdr << "Written by `ftsim calibrate` from the calibration spec "
      << fs::path(spec.file).filename().string()
      << " and its base_ship (do not edit by hand). Factors:";
  std::ostringstream csv;
  csv << "stage,ukc_pct,parameter,file,table,columns,rows,factor,lower,upper\n";
  for (std::size_t i = 0; i < spec.stages.size(); ++i) {
    apply_factors(files, spec.stages[i].parameters, res.stages[i].factors);
    for (std::size_t k = 0; k < spec.stages[i].parameters.size(); ++k) {
      const auto& p = spec.stages[i].parameters[k];
      char buf[160];
      std::snprintf(buf, sizeof buf, " %s=%.*f", p.name.c_str(), kFactorDecimals,
                    res.stages[i].factors[k]);
      hdr << buf;
      const std::string cols = columns_text(p);
      const std::string rows = rows_text(p.rows);
      std::snprintf(buf, sizeof buf, "%.*f", kFactorDecimals, res.stages[i].factors[k]);
      csv << "\"" << spec.stages[i].name << "\"," << spec.stages[i].ukc_pct << "," << p.name << ","
          << p.file << "," << p.table << "," << cols << "," << rows << "," << buf << ","
          << fmt_g(p.lower) << "," << fmt_g(p.upper) << "\n";
    }
  }
  hdr << ". See calibration_report.md and calibration_factors.csv.";
  write_ship_files(files, out_dir, hdr.str());
  io::write_file_atomic((fs::path(out_dir) / "calibration_factors.csv").string(), csv.str());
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
    case TargetKind::NomotoKRatio:
    case TargetKind::NomotoTRatio:
      return "-";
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
  return report_markdown(spec, res, CalibrateOptions{});
}

std::string report_markdown(const CalibrationSpec& spec, const CalibrationResult& res,
                            const CalibrateOptions& opts) {
  std::ostringstream o;
  o << "# Calibration report: " << spec.name << "\n\n";
  o << "Written by `ftsim calibrate " << fs::path(spec.file).filename().string() << "` ("
    << spec.algorithm << " in ln(factor), at most " << spec.max_evaluations
    << " evaluations per stage, prior weight " << spec.prior_weight << ", factors rounded to "
    << kFactorDecimals << " decimals).";
  if (opts.exclude_speed_kn)
    o << " **Leave-one-speed-out:** the " << *opts.exclude_speed_kn
      << " kn targets were not fitted; their 'after' values are predictions.";
  o << "\n\n";
  o << "Recorded values are MODEL scale (1/" << spec.scale
    << "); the full-scale simulation is Froude-scaled (rps x sqrt(lambda), K x sqrt(lambda), "
       "T / sqrt(lambda)); overshoots are angles. K and T come from `identify_nomoto` on the "
       "simulated zigzag (rudder order to the last reversal). 'before' = base ship (all factors "
       "1), 'after' = the written ship. Targets of weight 0 are evaluated, not fitted.\n\n";
  o << "## Factors\n\n| stage | parameter | table | columns | rows | factor | bounds "
       "|\n|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < spec.stages.size(); ++i)
    for (std::size_t k = 0; k < spec.stages[i].parameters.size(); ++k) {
      const auto& p = spec.stages[i].parameters[k];
      const std::string cols = columns_text(p);
      const std::string rows = rows_text(p.rows);
      o << "| " << spec.stages[i].name << " | " << p.name << " | " << p.file << ":" << p.table
        << " | " << cols << " | " << rows << " | " << fmt("%.4f", res.stages[i].factors[k])
        << " | [" << p.lower << ", " << p.upper << "] |\n";
    }
  if (!res.stages.empty() && !res.stages[0].identifiability.singular_fitted.empty()) {
    o << "\n## Identifiability\n\nSingular values of the Jacobian of the normalised residuals "
         "sqrt(w) error / tolerance with respect to ln(factor) at the fit (central differences, "
         "+-2 %). A singular value well below 1 means a factor combination the targets cannot "
         "pin down (a change of it along the vector by 1 in ln f moves the cost by less than one "
         "tolerance). 'all cases': every recorded case of the stage with weight 1.\n\n"
      << "| stage | singular values (fitted targets) | all cases | weakest combination "
         "(fitted) |\n|---|---|---|---|\n";
    for (std::size_t i = 0; i < res.stages.size(); ++i) {
      const auto& id = res.stages[i].identifiability;
      auto list = [](const std::vector<double>& v) {
        std::string t;
        for (double x : v) t += (t.empty() ? "" : " ") + fmt("%.3g", x);
        return t;
      };
      std::string weak;
      if (!id.weakest_fitted.empty()) {
        const auto& v = id.weakest_fitted[0];
        for (std::size_t k = 0; k < v.size(); ++k)
          if (std::abs(v[k]) >= 0.2)
            weak += (weak.empty() ? "" : " ") + fmt("%+.2f", v[k]) + " " +
                    spec.stages[i].parameters[k].name;
      }
      o << "| " << res.stages[i].stage << " | " << list(id.singular_fitted) << " | "
        << list(id.singular_all_cases) << " | " << weak << " |\n";
    }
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
