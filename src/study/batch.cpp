#include "ftsim/study/batch.hpp"

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "ftsim/core/error.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/record/safe_output.hpp"
#include "ftsim/study/study.hpp"

namespace ftsim {

namespace {
/// A numeric sweep axis of `kind` (SI values) with its labels.
study::Axis numeric_axis(const std::string& kind, const std::vector<double>& si,
                         const std::vector<double>& shown) {
  study::Axis a;
  a.kind = kind;
  a.numbers = si;
  for (double v : shown) {
    std::ostringstream o;
    o << v;
    a.labels.push_back(o.str());
  }
  return a;
}
}  // namespace

std::vector<BatchCase> make_batch(const std::vector<std::string>& files,
                                  const std::vector<double>& speeds,
                                  const std::vector<double>& ukcs) {
  for (double s : speeds)
    if (!(s > 0) || !std::isfinite(s)) throw InputError("batch: speeds must be positive");
  for (double u : ukcs)
    if (!(u > 0) || !std::isfinite(u)) throw InputError("batch: ukc must be positive");
  // The sweep axes, as a study manifest would hold them (speed in m/s, UKC as a fraction).
  std::vector<double> speed_labels, ukc_si;
  for (double s : speeds) speed_labels.push_back(std::round(units::to_kn(s) * 100) / 100);
  for (double u : ukcs) ukc_si.push_back(u / 100.0);
  std::vector<BatchCase> out;
  for (const auto& f : files) {
    study::Manifest m;
    m.file = f;
    std::string load_error;
    try {
      m.base = load_scenario(f);
    } catch (const std::exception& e) {
      load_error = e.what();
      m.base.name = std::filesystem::path(f).stem().string();
    }
    m.name = m.base.name;
    if (!speeds.empty()) m.axes.push_back(numeric_axis("speed", speeds, speed_labels));
    if (!ukcs.empty()) {
      m.axes.push_back(numeric_axis("ukc", ukc_si, ukcs));
      m.axes.back().field = "batch --ukc";  // names the sweep in its errors
    }
    // A scenario that did not load keeps its default scenario: nothing of the sweep applies.
    for (auto& c : study::expand(m, study::SweepErrors::record)) {
      BatchCase b;
      b.scenario = std::move(c.scenario);
      b.scenario.name = m.base.name;
      b.load_error = load_error.empty() ? c.error : load_error;
      std::string id = m.base.name;
      for (const auto& [axis, label] : c.params)
        id += axis == "speed" ? "_" + label + "kn" : "_ukc" + label;
      b.name = id;                   // as the user named it: kept in batch.csv
      b.id = output::safe_name(id);  // a folder name, never a path ("../x", "/tmp/x", "")
      out.push_back(std::move(b));
    }
  }
  std::set<std::string> ids;
  for (auto& c : out) {  // distinct folder names (two scenarios may share a name)
    std::string id = c.id;
    for (int k = 2; ids.count(id); ++k) id = c.id + "_" + std::to_string(k);
    c.id = id;
    ids.insert(id);
  }
  return out;
}

std::vector<BatchResult> run_batch(const std::vector<BatchCase>& cases, int jobs,
                                   const std::string& out_dir) {
  Resources resources;  // the batch's own: meshes read for the cases' times only
  std::vector<const Scenario*> scenarios;
  for (const auto& c : cases) scenarios.push_back(&c.scenario);
  if (const auto w = runs_time_window(scenarios)) resources.set_time_window(w->first, w->second);
  return run_batch(cases, jobs, out_dir, resources);
}

std::vector<BatchResult> run_batch(const std::vector<BatchCase>& cases, int jobs,
                                   const std::string& out_dir, Resources& resources) {
  std::vector<study::PoolCase> pool;
  std::vector<BatchResult> results(cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    pool.push_back({cases[i].id, &cases[i].scenario, cases[i].load_error});
    results[i].id = cases[i].id;
    results[i].name = cases[i].name.empty() ? cases[i].id : cases[i].name;
  }
  study::PoolHooks h;
  h.on_run = [&](std::size_t i, const RunOutput& out, const std::string&) {
    BatchResult& r = results[i];
    // A run that diverged keeps its folder (the rows up to the failure) but is a failed case.
    r.ok = out.result.failure.empty();
    r.error = out.result.failure;
    if (!r.ok) return;
    r.end_reason = out.result.end_reason;
    r.sailed_time = out.result.sailed_time;
    r.kpis = out.kpis;
    r.events = out.result.events.size();
  };
  h.on_failure = [&](std::size_t i, const std::string& error) {
    results[i].ok = false;
    results[i].error = error;
    // A folder left by an earlier batch must not stand beside this batch's table.
    if (!out_dir.empty()) std::filesystem::remove_all(output::inside(out_dir, cases[i].id));
  };
  study::run_pool(pool, jobs, out_dir, resources, h);
  return results;
}

std::string batch_csv(const std::vector<BatchResult>& results) {
  std::vector<std::string> keys;  // union of numeric KPI keys, in first-seen order
  std::set<std::string> seen;
  for (const auto& r : results)
    if (r.kpis.is_object())
      for (auto it = r.kpis.begin(); it != r.kpis.end(); ++it)
        if ((it->is_number() || it->is_null()) && seen.insert(it.key()).second)
          keys.push_back(it.key());
  std::ostringstream o;
  o.precision(8);
  o << "id,status,end_reason,sailed_time [s],events";
  for (const auto& k : keys) o << "," << k;
  // The names as given, where a case id had to differ (a name that is not a plain folder name).
  bool renamed = false;
  for (const auto& r : results) renamed = renamed || (!r.name.empty() && r.name != r.id);
  o << ",error" << (renamed ? ",name" : "") << "\n";
  auto quote = [](std::string s) {
    for (auto& ch : s)
      if (ch == '"' || ch == '\n') ch = '\'';
    return "\"" + s + "\"";
  };
  for (const auto& r : results) {
    o << r.id << "," << (r.ok ? "ok" : "failed") << "," << quote(r.end_reason) << ",";
    if (r.ok) o << r.sailed_time;
    o << "," << r.events;
    for (const auto& k : keys) {
      o << ",";
      if (r.kpis.is_object() && r.kpis.contains(k) && r.kpis[k].is_number())
        o << r.kpis[k].get<double>();
    }
    o << "," << quote(r.error);
    if (renamed) o << "," << quote(r.name.empty() ? r.id : r.name);
    o << "\n";
  }
  return o.str();
}

}  // namespace ftsim
