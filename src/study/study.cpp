#include "ftsim/study/study.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <set>
#include <sstream>

#include "ftsim/core/datetime.hpp"
#include "ftsim/core/path_checks.hpp"
#include "ftsim/core/registry.hpp"
#include "ftsim/core/text.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/record/folder_sinks.hpp"
#include "ftsim/record/output_folder.hpp"
#include "ftsim/record/safe_output.hpp"
#include "ftsim/scenario/scenario_reader.hpp"
#include "study_stats.hpp"

namespace ftsim::study {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string fmt(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

/// What a sweep axis of one kind holds and does: its values (numbers in SI from a unit of the
/// files, UTC times or files) and how a case applies one of them to the base scenario. The kinds
/// are chosen by name through the registry (core/registry.hpp), not an if-chain.
struct AxisKind {
  enum class Values { number, time, file } values = Values::number;
  std::string si = "-", unit;  // number axes: SI and files' unit
  std::function<double(double)> label = [](double v) { return v; };  // SI -> the label's unit
  std::function<void(const Axis&, std::size_t, Scenario&)> apply;
};
using AxisKindRegistry = Registry<AxisKind>;

/// A coeff axis edits a typed copy of the scenario's pilot spec (PilotSpec::with_field): the
/// value in the unit the file dialect assumes for that field, at the 10 significant digits of
/// the axis labels.
void apply_coeff(const Axis& a, std::size_t k, Scenario& s) {
  if (!s.pilot)
    throw InputError({s.file, 0, ""},
                     "the scenario has no autopilot for the coeff axis '" + a.field + "'");
  s.pilot = s.pilot->with_field(a.field, std::strtod(fmt(a.numbers[k]).c_str(), nullptr));
}

const bool kAxisKindsRegistered = [] {
  using V = AxisKind::Values;
  auto& r = AxisKindRegistry::instance();
  r.add("departure", {V::time, "s", "", {}, [](const Axis& a, std::size_t k, Scenario& s) {
                        s.start_time = a.numbers[k];
                      }});
  r.add("speed", {V::number, "m/s", "kn", [](double v) { return units::to_kn(v); },
                  [](const Axis& a, std::size_t k, Scenario& s) { s.speed = a.numbers[k]; }});
  r.add("water_level_offset",
        {V::number, "m", "m", [](double v) { return v; },
         [](const Axis& a, std::size_t k, Scenario& s) { s.water_level_offset = a.numbers[k]; }});
  // A fraction of the draft inside, % in files; a uniform depth T (1 + ukc): refused on a
  // bathymetry or canal.
  r.add("ukc", {V::number, "-", "%", [](double v) { return 100.0 * v; },
                [](const Axis& a, std::size_t k, Scenario& s) {
                  s.environment.set_uniform_depth(std::nullopt, 100.0 * a.numbers[k],
                                                  a.field.empty() ? "ukc axis" : a.field);
                }});
  r.add("ship", {V::file, "", "", {}, [](const Axis& a, std::size_t k, Scenario& s) {
                   s.ship = a.texts[k];
                 }});
  r.add("autopilot", {V::file, "", "", {}, [](const Axis& a, std::size_t k, Scenario& s) {
                        s.autopilot_file = a.texts[k];
                        s.pilot = load_autopilot(a.texts[k]);
                      }});
  // Lateral, > 0 to starboard of the initial heading.
  r.add("initial_offset", {V::number, "m", "m", [](double v) { return v; },
                           [](const Axis& a, std::size_t k, Scenario& s) {
                             s.x0 -= a.numbers[k] * std::sin(s.heading);
                             s.y0 += a.numbers[k] * std::cos(s.heading);
                           }});
  r.add("coeff", {V::number, "-", "", [](double v) { return v; }, apply_coeff});
  return true;
}();

const AxisKind& axis_kind(const std::string& kind, const SourceLocation& where = {}) {
  (void)kAxisKindsRegistered;
  return AxisKindRegistry::instance().get(kind, "axis kind", where);
}

/// A from/to/step range: finite, step > 0, to >= from, and at most kMaxAxisValues values (a
/// study of millions of runs is a typo, e.g. a step in s where min was meant).
constexpr double kMaxAxisValues = 100000;
void check_range(const io::XmlSection& s, double from, double to, double step) {
  if (!std::isfinite(from) || !std::isfinite(to) || !std::isfinite(step) || !(step > 0) ||
      !(to >= from))
    throw InputError(s.where(), "need finite from, to and step, step > 0 and to >= from");
  if ((to - from) / step + 1 > kMaxAxisValues)
    throw InputError(s.where(), "the axis would have " + std::to_string((to - from) / step + 1) +
                                    " values (at most 100000): check the step and its unit");
}

Axis read_axis(const io::XmlSection& s, const std::string& base_dir) {
  Axis a;
  a.kind = text::lower(s.attribute("kind").value_or(""));
  const AxisKind& kind = axis_kind(a.kind, s.where());
  using V = AxisKind::Values;
  if (a.kind == "coeff") {
    a.field = s.attribute("field").value_or("");
    if (a.field.empty()) throw InputError(s.where(), "a coeff axis needs field=\"<coefficient>\"");
  }
  for (const auto& [k, v] : s.attributes)
    if (text::lower(k) != "kind" && text::lower(k) != "field")
      throw InputError(s.where(), "unknown attribute '" + k + "' of <axis> (known: kind, field)");
  for (const auto& c : s.coeffs)
    if (text::lower(c.name) != "from" && text::lower(c.name) != "to" &&
        text::lower(c.name) != "step")
      throw InputError(s.where(c), "unknown axis field '" + c.name + "' (known: from, to, step)");
  if (s.tables.size() > 1) throw InputError(s.where(), "an axis takes one table of values");
  if (!s.sections.empty())
    throw InputError(s.sections.front().where(), "unexpected section in <axis>");
  const bool range = s.has("from") || s.has("to") || s.has("step");
  const io::XmlTable* t = s.tables.empty() ? nullptr : &s.tables.front();
  if (range == (t != nullptr))
    throw InputError(s.where(),
                     "give the axis values either as from/to/step or as a table "
                     "with a column 'value', not both or neither");
  if (range) {
    if (kind.values == V::file)
      throw InputError(s.where(), "a " + a.kind + " axis needs a table of files");
    if (kind.values == V::time) {
      const double from = parse_utc(s.string("from"), s.where(s.require("from")));
      const double to = parse_utc(s.string("to"), s.where(s.require("to")));
      const double step = s.real("step", "s", "min");
      check_range(s, from, to, step);
      for (long k = 0; from + static_cast<double>(k) * step <= to + 1e-6; ++k) {
        const double t0 = from + static_cast<double>(k) * step;
        a.numbers.push_back(t0);
        a.labels.push_back(format_utc(t0));
      }
    } else {
      const double from = s.real("from", kind.si, kind.unit), to = s.real("to", kind.si, kind.unit),
                   step = s.real("step", kind.si, kind.unit);
      check_range(s, from, to, step);
      for (long k = 0; from + static_cast<double>(k) * step <= to + 1e-9 * std::abs(step); ++k)
        a.numbers.push_back(from + static_cast<double>(k) * step);
      for (double v : a.numbers) a.labels.push_back(fmt(kind.label(v)));
    }
  } else {
    if (!t->find_col("value"))
      throw InputError(t->where(), "the axis table needs a column 'value'");
    const std::size_t c = *t->find_col("value");
    for (std::size_t r = 0; r < t->rows(); ++r) {
      const std::string& cell = t->cells[r][c];
      a.labels.push_back(cell);
      if (kind.values == V::file) {
        const std::string p = text::resolve(base_dir, cell);
        if (!paths::exists(p))
          throw InputError(t->where(r), a.kind + " '" + p + "' does not exist");
        a.texts.push_back(p);
      } else if (kind.values == V::time) {
        a.numbers.push_back(parse_utc(cell, t->where(r)));
      } else {
        a.numbers.push_back(t->number(r, "value", kind.si, kind.unit));
      }
    }
  }
  if (a.labels.empty()) throw InputError(s.where(), "the axis has no values");
  return a;
}

void apply(const Axis& a, std::size_t k, Scenario& s) { axis_kind(a.kind).apply(a, k, s); }

std::string axis_name(const Axis& a) { return a.kind == "coeff" ? a.field : a.kind; }

}  // namespace

Manifest load_manifest(const std::string& path) {
  if (!paths::is_file(path)) throw InputError({path, 0, ""}, "study manifest not found");
  const io::XmlSection x = io::load_xml(path);
  if (text::lower(x.tag) != "study")
    throw InputError(x.where(), "root element must be <study>, found <" + x.tag + ">");
  static const std::set<std::string> fields = {"name",    "description", "scenario",  "combine",
                                               "ukc_min", "bin",         "case_files"};
  for (const auto& c : x.coeffs)
    if (!fields.count(text::lower(c.name)))
      throw InputError(x.where(c), "unknown study field '" + c.name +
                                       "' (known: name, description, scenario, combine, "
                                       "ukc_min, bin, case_files)");
  for (const auto& s : x.sections)
    if (text::lower(s.tag) != "axis")
      throw InputError(s.where(), "unknown section <" + s.tag + "> in a study (expected <axis>)");
  if (!x.tables.empty()) throw InputError(x.tables.front().where(), "unexpected table in a study");
  Manifest m;
  m.file = path;
  std::string base = fs::path(path).parent_path().string();
  if (base.empty()) base = ".";
  m.name = x.string_or("name", fs::path(path).stem().string());
  m.base = load_scenario(text::resolve(base, x.string("scenario")));
  const std::string combine = text::lower(x.string_or("combine", "product"));
  if (combine != "product" && combine != "zip")
    throw InputError(x.where(x.require("combine")), "combine must be 'product' or 'zip'");
  m.zip = combine == "zip";
  if (x.has("ukc_min")) m.ukc_min_pct = 100.0 * x.real("ukc_min", "-", "%");
  m.bin = x.real_or("bin", 500.0, "m", "m");
  if (!(m.bin > 0)) throw InputError(x.where(x.require("bin")), "bin must be positive");
  if (x.has("case_files")) {
    std::istringstream words(x.string("case_files"));
    m.case_files.clear();
    for (std::string w; words >> w;) m.case_files.push_back(text::lower(w));
    check_folder_sinks(m.case_files, x.where(x.require("case_files")));
  }
  std::set<std::string> names;
  for (const auto& s : x.sections) {
    m.axes.push_back(read_axis(s, base));
    if (!names.insert(axis_name(m.axes.back())).second)
      throw InputError(s.where(), "axis '" + axis_name(m.axes.back()) + "' given twice");
  }
  if (m.zip)
    for (const auto& a : m.axes)
      if (a.labels.size() != m.axes.front().labels.size())
        throw InputError(x.where(), "zipped axes must have the same number of values");
  (void)expand(m);  // a sweep the base scenario cannot take (e.g. an unknown gain) fails here
  return m;
}

std::vector<Case> expand(const Manifest& m, SweepErrors errors) {
  std::vector<Case> out;
  std::size_t n = 1;
  if (m.zip)
    n = m.axes.empty() ? 1 : m.axes.front().labels.size();
  else
    for (const auto& a : m.axes) n *= a.labels.size();
  for (std::size_t i = 0; i < n; ++i) {
    Case c;
    c.index = i;
    char id[32];
    std::snprintf(id, sizeof id, "c%04zu", i);
    c.id = id;
    c.scenario = m.base;
    c.scenario.name = m.base.name + "_" + c.id;
    std::size_t rest = i;
    // Product: the LAST axis varies fastest.
    std::vector<std::size_t> idx(m.axes.size());
    for (std::size_t a = m.axes.size(); a-- > 0;) {
      if (m.zip) {
        idx[a] = i;
      } else {
        idx[a] = rest % m.axes[a].labels.size();
        rest /= m.axes[a].labels.size();
      }
    }
    try {
      // Files first (an autopilot axis replaces the section a coeff axis then edits).
      for (std::size_t a = 0; a < m.axes.size(); ++a)
        if (axis_kind(m.axes[a].kind).values == AxisKind::Values::file)
          apply(m.axes[a], idx[a], c.scenario);
      for (std::size_t a = 0; a < m.axes.size(); ++a)
        if (axis_kind(m.axes[a].kind).values != AxisKind::Values::file)
          apply(m.axes[a], idx[a], c.scenario);
    } catch (const std::exception& e) {
      if (errors == SweepErrors::fail) throw;
      c.error = e.what();
    }
    for (std::size_t a = 0; a < m.axes.size(); ++a)
      c.params.emplace_back(axis_name(m.axes[a]), m.axes[a].labels[idx[a]]);
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<Case> shard(const std::vector<Case>& cases, int i, int n) {
  if (n < 1 || i < 0 || i >= n)
    throw InputError("shard " + std::to_string(i + 1) + "/" + std::to_string(n) +
                     " is not one of 1.." + std::to_string(n));
  std::vector<Case> out;
  for (const auto& c : cases)
    if (c.index % static_cast<std::size_t>(n) == static_cast<std::size_t>(i)) out.push_back(c);
  return out;
}

namespace {

json plan_json(const Manifest& m, const std::vector<Case>& all) {
  json p;
  p["study"] = m.name;
  p["manifest"] = fs::path(m.file).filename().string();
  p["ukc_min_pct"] = m.ukc_min_pct ? json(*m.ukc_min_pct) : json(nullptr);
  p["bin_m"] = m.bin;
  p["draft_m"] = nullptr;
  json cs = json::array();
  for (const auto& c : all) {
    json j;
    j["id"] = c.id;
    json params = json::array();
    for (const auto& [k, v] : c.params) params.push_back({k, v});
    j["params"] = params;
    j["departure"] =
        c.scenario.start_time ? json(format_utc(*c.scenario.start_time)) : json(nullptr);
    cs.push_back(j);
  }
  p["cases"] = cs;
  return p;
}

std::string eta_text(double s) {
  char b[32];
  if (s >= 3600)
    std::snprintf(b, sizeof b, "%dh%02dm", static_cast<int>(s / 3600),
                  static_cast<int>(std::fmod(s, 3600) / 60));
  else
    std::snprintf(b, sizeof b, "%dm%02ds", static_cast<int>(s / 60),
                  static_cast<int>(std::fmod(s, 60)));
  return b;
}

}  // namespace

RunSummary run_cases(const Manifest& m, const std::vector<Case>& all_cases,
                     const std::vector<Case>& cases, const std::string& dir, const RunOptions& o) {
  // Checked, locked, marked; what a killed run left is removed (record/safe_output.hpp).
  const output::OutputDir out_dir(dir);
  const std::string plan = plan_json(m, all_cases).dump(1) + "\n";
  const fs::path plan_path = fs::path(dir) / "plan.json";
  if (paths::exists(plan_path)) {
    std::ifstream in(plan_path);
    std::stringstream ss;
    ss << in.rdbuf();
    if (ss.str() != plan)
      throw InputError({plan_path.string(), 0, ""},
                       "the folder holds another study (its plan differs): use a new --out");
  } else {
    io::write_file_atomic(plan_path.string(), plan);
  }
  RunSummary sum;
  std::vector<const Case*> todo;
  for (const auto& c : cases) {
    if (o.resume && paths::exists(fs::path(dir) / c.id / "case.json")) {
      ++sum.skipped;
      continue;
    }
    todo.push_back(&c);
  }
  // Temporary folders a killed run left for the cases about to run (OutputFolder names them
  // ".<id>.part-<pid>-<n>" / ".<id>.old-..."): removed, the cases are rerun.
  {
    std::set<std::string> ids;
    for (const auto* c : todo) ids.insert(c->id);
    std::vector<fs::path> stale;
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string n = e.path().filename().string();
      for (const char* tag : {".part-", ".old-"})
        if (const auto k = n.find(tag);
            n.size() > 1 && n[0] == '.' && k != std::string::npos && ids.count(n.substr(1, k - 1)))
          stale.push_back(e.path());
    }
    for (const auto& p : stale) fs::remove_all(p);
  }
  if (o.log && sum.skipped)
    o.log("resume: " + std::to_string(sum.skipped) + " case(s) already complete, skipped");
  // The study runner (runner.hpp): each case's folder is written to a temporary name with its
  // case.json and renamed into place when complete; a failed case gets a folder holding only
  // failed.json; the rest go on.
  std::vector<PoolCase> pool;
  for (const auto* c : todo) pool.push_back({c->id, &c->scenario, c->error});
  std::vector<std::string> status(todo.size());
  PoolHooks h;
  h.keep_trajectory = true;  // the statistics along the route need the rows
  h.case_files = m.case_files;
  h.on_run = [&](std::size_t i, const RunOutput& out, const std::string& folder) {
    const json rec = case_record(out, *todo[i], m.bin);
    io::write_file_atomic((fs::path(folder) / "case.json").string(), rec.dump(1) + "\n");
    status[i] = "ok      min UKC " +
                (rec["min_ukc_pct"].is_number() ? fmt(rec["min_ukc_pct"].get<double>()) : "-") +
                " %  " + out.result.end_reason;
  };
  h.on_failure = [&](std::size_t i, const std::string& error) {
    const Case& c = *todo[i];
    status[i] = "FAILED  " + error;
    json f = {{"id", c.id}, {"status", "failed"}, {"error", error}};
    json params = json::array();
    for (const auto& [k, v] : c.params) params.push_back({k, v});
    f["params"] = params;
    OutputFolder folder(output::inside(dir, c.id));
    io::write_file_atomic(folder.file("failed.json"), f.dump(1) + "\n");
    folder.commit();
  };
  std::size_t done = 0;
  const auto t0 = std::chrono::steady_clock::now();
  h.on_done = [&](std::size_t i, bool ok) {  // under the pool's lock
    const Case& c = *todo[i];
    ++done;
    ++sum.run;
    if (!ok) ++sum.failed;
    if (!o.log) return;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double eta = el / static_cast<double>(done) * static_cast<double>(todo.size() - done);
    std::string line = "[" + std::to_string(done) + "/" + std::to_string(todo.size()) + "] " +
                       c.id + "  " + status[i];
    if (o.progress) {
      const int w = 30;
      const int filled =
          static_cast<int>(w * static_cast<double>(done) / static_cast<double>(todo.size()));
      line = "\r[" + std::string(static_cast<std::size_t>(filled), '#') +
             std::string(static_cast<std::size_t>(w - filled), '.') + "] " + std::to_string(done) +
             "/" + std::to_string(todo.size()) + "  ETA " + eta_text(eta) + "  " + c.id + "   ";
    } else {
      line += "  (ETA " + eta_text(eta) + ")";
    }
    o.log(line);
  };
  Resources own;  // the study's own (unless given one): meshes read for the cases' times only
  if (!o.resources) {
    std::vector<const Scenario*> scenarios;
    for (const auto& c : pool) scenarios.push_back(c.scenario);
    if (const auto w = runs_time_window(scenarios)) own.set_time_window(w->first, w->second);
  }
  run_pool(pool, o.jobs, dir, o.resources ? *o.resources : own, h);
  return sum;
}

nlohmann::json finalize_study(const std::string& dir, std::optional<double> ukc_min_pct) {
  const fs::path plan_path = fs::path(dir) / "plan.json";
  std::ifstream in(plan_path);
  if (!in) throw InputError({plan_path.string(), 0, ""}, "not a study folder (no plan.json)");
  json plan;
  try {
    plan = json::parse(in);
  } catch (const std::exception& e) {
    throw InputError({plan_path.string(), 0, ""}, std::string("unreadable plan: ") + e.what());
  }
  std::vector<json> records;
  std::vector<std::string> missing;
  for (const auto& c : plan["cases"]) {
    const std::string id = c["id"];
    const fs::path ok = fs::path(dir) / id / "case.json", bad = fs::path(dir) / id / "failed.json";
    if (paths::exists(ok)) {
      std::ifstream f(ok);
      records.push_back(json::parse(f));
    } else if (paths::exists(bad)) {
      std::ifstream f(bad);
      records.push_back(json::parse(f));
    } else {
      missing.push_back(id);
    }
  }
  if (!missing.empty())
    throw InputError({dir, 0, ""}, std::to_string(missing.size()) +
                                       " case(s) not run yet (first: " + missing.front() +
                                       "): run the remaining shards or --resume, then finalize");
  std::optional<double> rule = ukc_min_pct;
  if (!rule && plan["ukc_min_pct"].is_number()) rule = plan["ukc_min_pct"].get<double>();
  return write_statistics(dir, plan, records, rule);
}

nlohmann::json merge_studies(const std::vector<std::string>& dirs, const std::string& out,
                             std::optional<double> ukc_min_pct) {
  if (dirs.empty()) throw InputError("study-merge: no folders to merge");
  std::string plan;
  for (const auto& d : dirs) {
    std::ifstream in(fs::path(d) / "plan.json");
    if (!in) throw InputError({d, 0, ""}, "not a study folder (no plan.json)");
    std::stringstream ss;
    ss << in.rdbuf();
    if (plan.empty()) plan = ss.str();
    if (ss.str() != plan)
      throw InputError({d, 0, ""}, "this folder's plan differs from " + dirs.front() +
                                       "'s (another study or manifest)");
  }
  const output::OutputDir out_dir(out);
  io::write_file_atomic((fs::path(out) / "plan.json").string(), plan);
  const json p = json::parse(plan);
  for (const auto& c : p["cases"]) {
    const std::string id = c["id"];
    for (const auto& d : dirs) {
      const fs::path src = fs::path(d) / id;
      if (paths::exists(src / "case.json") || paths::exists(src / "failed.json")) {
        if (fs::weakly_canonical(src) != fs::weakly_canonical(fs::path(out) / id)) {
          fs::remove_all(fs::path(out) / id);
          fs::copy(src, fs::path(out) / id, fs::copy_options::recursive);
        }
        break;
      }
    }
  }
  return finalize_study(out, ukc_min_pct);
}

}  // namespace ftsim::study
