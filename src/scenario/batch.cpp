#include "ftsim/scenario/batch.hpp"

#include <atomic>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "ftsim/core/error.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/model/ship_loader.hpp"
#include "ftsim/record/csv_sink.hpp"
#include "ftsim/record/output_folder.hpp"

namespace ftsim {

std::vector<BatchCase> make_batch(const std::vector<std::string>& files,
                                  const std::vector<double>& speeds,
                                  const std::vector<double>& ukcs) {
  std::vector<BatchCase> out;
  const std::vector<std::optional<double>> sp =
      speeds.empty() ? std::vector<std::optional<double>>{std::nullopt}
                     : std::vector<std::optional<double>>(speeds.begin(), speeds.end());
  const std::vector<std::optional<double>> uk =
      ukcs.empty() ? std::vector<std::optional<double>>{std::nullopt}
                   : std::vector<std::optional<double>>(ukcs.begin(), ukcs.end());
  for (const auto& s : sp)
    if (s && (!(*s > 0) || !std::isfinite(*s))) throw InputError("batch: speeds must be positive");
  for (const auto& u : uk)
    if (u && (!(*u > 0) || !std::isfinite(*u))) throw InputError("batch: ukc must be positive");
  for (const auto& f : files) {
    Scenario base;
    std::string load_error;
    try {
      base = load_scenario(f);
    } catch (const std::exception& e) {
      load_error = e.what();
      base.name = std::filesystem::path(f).stem().string();
    }
    for (const auto& s : sp)
      for (const auto& u : uk) {
        BatchCase c;
        c.scenario = base;
        c.load_error = load_error;
        std::ostringstream id;
        id << base.name;
        if (s) {
          c.scenario.speed = *s;
          id << "_" << std::round(units::to_kn(*s) * 100) / 100 << "kn";
        }
        if (u) {
          id << "_ukc" << *u;
          if (c.load_error.empty()) try {
              c.scenario.environment.set_uniform_depth(std::nullopt, *u, "batch --ukc");
            } catch (const std::exception& e) {
              c.load_error = e.what();
            }
        }
        c.id = id.str();
        out.push_back(std::move(c));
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

ShipCache load_batch_ships(const std::vector<BatchCase>& cases) {
  ShipCache ships;
  std::set<std::string> failed;
  for (const auto& c : cases) {
    if (ships.count(c.scenario.ship) || failed.count(c.scenario.ship)) continue;
    try {
      ships[c.scenario.ship] = load_ship(c.scenario.ship);
    } catch (const std::exception&) {
      failed.insert(c.scenario.ship);  // run_batch reports the error on each case
    }
  }
  return ships;
}

std::vector<BatchResult> run_batch(const std::vector<BatchCase>& cases, int jobs,
                                   const std::string& out_dir) {
  return run_batch(cases, jobs, out_dir, load_batch_ships(cases));
}

std::vector<BatchResult> run_batch(const std::vector<BatchCase>& cases, int jobs,
                                   const std::string& out_dir, const ShipCache& cache) {
  // Each ship is shared read-only by every thread; ships missing from the cache are loaded here
  // (and a ship that does not load fails the cases that need it).
  ShipCache ships = cache;
  std::map<std::string, std::string> ship_errors;
  for (const auto& c : cases) {
    if (!c.load_error.empty()) continue;
    if (ships.count(c.scenario.ship) || ship_errors.count(c.scenario.ship)) continue;
    try {
      ships[c.scenario.ship] = load_ship(c.scenario.ship);
    } catch (const std::exception& e) {
      ship_errors[c.scenario.ship] = e.what();
    }
  }
  std::vector<BatchResult> results(cases.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < cases.size(); i = next++) {
      const BatchCase& c = cases[i];
      BatchResult& r = results[i];
      r.id = c.id;
      const std::filesystem::path case_dir = std::filesystem::path(out_dir) / c.id;
      try {
        // A folder left by an earlier batch must not stand beside this batch's table.
        if (!out_dir.empty()) std::filesystem::remove_all(case_dir);
        if (!c.load_error.empty()) throw InputError(c.load_error);
        auto it = ships.find(c.scenario.ship);
        if (it == ships.end()) throw InputError(ship_errors.at(c.scenario.ship));
        // Rows stream to the case's trajectory.csv inside a fresh folder renamed into place when
        // the case is complete (record/output_folder.hpp); nothing is kept in memory.
        RunOutput out;
        if (out_dir.empty()) {
          out = run_scenario(c.scenario, it->second, RunRecording{nullptr, false});
        } else {
          OutputFolder folder(case_dir.string());
          {
            CsvSink csv(folder.file("trajectory.csv"));
            out = run_scenario(c.scenario, it->second, RunRecording{&csv, false});
          }
          write_run_files(out, folder.path());
          folder.commit();
        }
        if (!out.result.failure.empty()) throw SimulationError(out.result.failure);
        r.ok = true;
        r.end_reason = out.result.end_reason;
        r.sailed_time = out.result.sailed_time;
        r.kpis = out.kpis;
        r.events = out.result.events.size();
      } catch (const std::exception& e) {
        r.ok = false;
        r.error = e.what();
      }
    }
  };
  const int n = std::max(1, std::min<int>(jobs, static_cast<int>(cases.size())));
  std::vector<std::thread> pool;
  for (int k = 0; k < n; ++k) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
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
  o << ",error\n";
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
    o << "," << quote(r.error) << "\n";
  }
  return o.str();
}

void parallel_for(std::size_t n, int jobs, const std::function<void(std::size_t)>& body) {
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) body(i);
  };
  const int k = std::max(1, std::min<int>(jobs, static_cast<int>(n)));
  std::vector<std::thread> pool;
  for (int t = 0; t < k; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
}

SharedShips::SharedShips(const std::vector<std::string>& folders) {
  for (const auto& f : folders) {
    if (ships_.count(f) || errors_.count(f)) continue;
    try {
      ships_[f] = load_ship(f);
    } catch (const std::exception& e) {
      errors_[f] = e.what();
    }
  }
}

std::shared_ptr<const ShipModel> SharedShips::get(const std::string& folder) const {
  if (auto it = ships_.find(folder); it != ships_.end()) return it->second;
  if (auto it = errors_.find(folder); it != errors_.end()) throw InputError(it->second);
  throw InputError("ship '" + folder + "' was not loaded");
}

}  // namespace ftsim
