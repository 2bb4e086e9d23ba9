// ftsim regression --records DIR --ship DIR [--junit FILE] [--json]: every record of a folder
// against a ship, one test case per record and quantity (docs/replay.md, "Regression").
//
// The folder holds either or both of
//   - calibration specs (*.xml with a <calibration> root, e.g. config/calibration): their
//     summary targets (K, T, overshoots, self-propulsion rates of config/calibration/recorded),
//     each with the spec's tolerance;
//   - records.lst: time-series records replayed with the folder's replay_mapping.txt (or the
//     file of a `mapping FILE` line; `dt SECONDS` sets the tick), one line per file or glob
//     (relative to the folder) followed by the tolerances of the quantities to check, e.g.
//     ../data/turning/*.csv rmse_r_deg_s=1.0 max_position_error_m=12
// A case fails when its value exceeds the tolerance (or the run failed); exit 4 if any fails.
#include "regression_records.hpp"

#include <glob.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>
#include <set>
#include <sstream>

#include "command.hpp"
#include "ftsim/analysis/calibration.hpp"
#include "ftsim/analysis/replay.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/core/output_error.hpp"
#include "ftsim/core/path_checks.hpp"
#include "ftsim/core/text.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "replay_common.hpp"

namespace ftsim::cli {
namespace {

namespace fs = std::filesystem;

struct Case {
  std::string suite;  // record (file stem) or spec stage
  std::string name;   // quantity
  std::string classname;
  double value = 0, tolerance = 0;
  std::string kind;     // "absolute" | "relative" (error as a fraction) | "upper bound"
  std::string failure;  // run failure, empty if the run went through
  double seconds = 0;
  bool passed() const { return failure.empty() && std::isfinite(value) && value <= tolerance; }
};

const std::vector<std::string> kQuantities = {"rmse_u_m_s",           "rmse_v_m_s",
                                              "rmse_r_deg_s",         "rmse_heading_deg",
                                              "max_position_error_m", "end_position_error_m"};

double quantity(const analysis::ReplayErrors& e, const std::string& q) {
  if (q == "rmse_u_m_s") return e.rmse_u_m_s;
  if (q == "rmse_v_m_s") return e.rmse_v_m_s;
  if (q == "rmse_r_deg_s") return e.rmse_r_deg_s;
  if (q == "rmse_heading_deg") return e.rmse_heading_deg;
  if (q == "max_position_error_m") return e.max_position_error_m;
  return e.end_position_error_m;
}

std::vector<std::string> expand(const fs::path& dir, const std::string& pattern, int line,
                                const std::string& list) {
  const std::string full = (dir / pattern).lexically_normal().string();
  glob_t g{};
  std::vector<std::string> out;
  if (::glob(full.c_str(), 0, nullptr, &g) == 0)
    for (std::size_t i = 0; i < g.gl_pathc; ++i) out.emplace_back(g.gl_pathv[i]);
  ::globfree(&g);
  if (out.empty()) throw InputError({list, line, pattern}, "no record matches '" + full + "'");
  std::sort(out.begin(), out.end());
  return out;
}

void replay_cases(const fs::path& dir, const std::string& ship_dir, std::vector<Case>& cases) {
  const fs::path list = dir / "records.lst";
  // The mapping: replay_mapping.txt beside the list, or the file of a `mapping FILE` line.
  // `dt SECONDS`: the replays' integration tick (default: as ftsim replay).
  std::string mapping_file = (dir / "replay_mapping.txt").string();
  analysis::ReplayOptions opt;
  {
    std::ifstream in(list);
    std::string line, word, file;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      std::stringstream ss(line);
      if (!(ss >> word)) continue;
      if (word == "mapping") {
        if (!(ss >> file))
          throw InputError({list.string(), n, "mapping"}, "expected 'mapping FILE'");
        mapping_file = (dir / file).lexically_normal().string();
      } else if (word == "dt") {
        double dt = 0;
        if (!(ss >> dt) || !(dt > 0) || !std::isfinite(dt))
          throw InputError({list.string(), n, "dt"}, "expected 'dt SECONDS' (positive)");
        opt.dt = dt;
      }
    }
  }
  if (!paths::is_file(mapping_file))
    throw InputError({list.string(), 0, ""},
                     "no mapping file '" + mapping_file +
                         "' (a replay_mapping.txt beside records.lst or a 'mapping FILE' line)");
  const analysis::RecordMapping mapping =
      analysis::make_mapping(analysis::read_mapping_file(mapping_file));
  const auto ship = load_ship(ship_dir);
  const auto env = replay_environment("", *ship);
  std::ifstream in(list);
  std::string line;
  int n = 0;
  const std::set<std::string> known(kQuantities.begin(), kQuantities.end());
  while (std::getline(in, line)) {
    ++n;
    std::stringstream ss(line);
    std::string pattern;
    if (!(ss >> pattern) || pattern[0] == '#' || pattern == "mapping" || pattern == "dt") continue;
    std::vector<std::pair<std::string, double>> tols;
    std::string tok;
    while (ss >> tok) {
      if (tok[0] == '#') break;
      const auto eq = tok.find('=');
      const std::string key = tok.substr(0, eq);
      if (eq == std::string::npos || !known.count(key)) {
        const std::string hint = io::nearest_name(key, known);
        throw InputError({list.string(), n, key},
                         "expected QUANTITY=TOLERANCE with a quantity of " +
                             std::string("rmse_u_m_s, rmse_v_m_s, rmse_r_deg_s, rmse_heading_deg, "
                                         "max_position_error_m, end_position_error_m") +
                             (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
      }
      char* end = nullptr;
      const std::string v = tok.substr(eq + 1);
      const double tol = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !(tol > 0) || !std::isfinite(tol))
        throw InputError({list.string(), n, key}, "tolerance '" + v + "' is not a positive number");
      tols.emplace_back(key, tol);
    }
    if (tols.empty())
      throw InputError({list.string(), n, pattern}, "no tolerance given for '" + pattern + "'");
    for (const auto& file : expand(dir, pattern, n, list.string())) {
      const std::string stem = fs::path(file).stem().string();
      const std::string group = fs::path(file).parent_path().filename().string();
      const auto t0 = std::chrono::steady_clock::now();
      std::string failure;
      analysis::ReplayErrors e;
      try {
        const analysis::ReplayResult r =
            analysis::replay(*ship, *env, analysis::read_record(file, mapping), opt);
        e = r.errors;
        failure = r.failure;
      } catch (const SimulationError& err) {
        failure = err.what();
      }
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      for (const auto& [q, tol] : tols)
        cases.push_back({stem, q, dir.filename().string() + "." + group + "." + stem,
                         failure.empty() ? quantity(e, q) : NAN, tol, "upper bound", failure,
                         secs / static_cast<double>(tols.size())});
    }
  }
}

void spec_cases(const std::string& spec_file, const std::string& ship_dir,
                std::vector<Case>& cases) {
  const analysis::CalibrationSpec spec = analysis::read_calibration_spec(spec_file);
  const auto t0 = std::chrono::steady_clock::now();
  const auto rows = analysis::regression(spec, ship_dir);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string stem = fs::path(spec_file).stem().string();
  for (const auto& r : rows) {
    Case c;
    c.suite = stem + "." + r.stage;
    c.classname = stem + "." + r.stage;
    c.name = analysis::target_kind_name(r.target.kind) + " " + r.target.label;
    c.value = std::isfinite(r.simulated) ? std::abs(r.error()) : NAN;
    c.tolerance = r.target.tolerance;
    c.kind = r.target.relative ? "relative" : "absolute";
    if (!std::isfinite(r.simulated)) c.failure = "the run did not define the value";
    c.seconds = secs / static_cast<double>(rows.size());
    cases.push_back(c);
  }
}

std::string message(const Case& c) {
  std::ostringstream s;
  s << std::setprecision(6);
  if (!c.failure.empty()) return c.name + ": run failed: " + c.failure;
  if (c.kind == "upper bound")
    s << c.name << " = " << c.value << ", tolerance " << c.tolerance;
  else if (c.kind == "relative")
    s << c.name << ": |error| = " << 100 * c.value << " %, tolerance " << 100 * c.tolerance << " %";
  else
    s << c.name << ": |error| = " << c.value << ", tolerance " << c.tolerance;
  return s.str();
}

void write_junit(const std::string& path, const std::vector<Case>& cases,
                 const std::string& title) {
  pugi::xml_document doc;
  auto decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  auto root = doc.append_child("testsuites");
  root.append_attribute("name") = title.c_str();
  int total_fail = 0;
  double total_time = 0;
  std::vector<std::string> suites;
  for (const auto& c : cases)
    if (std::find(suites.begin(), suites.end(), c.suite) == suites.end()) suites.push_back(c.suite);
  for (const auto& s : suites) {
    auto ts = root.append_child("testsuite");
    ts.append_attribute("name") = s.c_str();
    int n = 0, f = 0;
    double t = 0;
    for (const auto& c : cases) {
      if (c.suite != s) continue;
      ++n;
      t += c.seconds;
      auto tc = ts.append_child("testcase");
      tc.append_attribute("classname") = c.classname.c_str();
      tc.append_attribute("name") = c.name.c_str();
      tc.append_attribute("time") = c.seconds;
      const std::string msg = message(c);
      if (!c.passed()) {
        ++f;
        auto fl = tc.append_child("failure");
        fl.append_attribute("message") = msg.c_str();
        fl.append_attribute("type") = c.failure.empty() ? "tolerance" : "run";
        fl.text() = msg.c_str();
      } else {
        tc.append_child("system-out").text() = msg.c_str();
      }
    }
    ts.append_attribute("tests") = n;
    ts.append_attribute("failures") = f;
    ts.append_attribute("errors") = 0;
    ts.append_attribute("time") = t;
    total_fail += f;
    total_time += t;
  }
  root.append_attribute("tests") = static_cast<int>(cases.size());
  root.append_attribute("failures") = total_fail;
  root.append_attribute("errors") = 0;
  root.append_attribute("time") = total_time;
  std::ostringstream out;
  doc.save(out, "  ", pugi::format_default, pugi::encoding_utf8);
  io::write_file_atomic(path, out.str());
}

}  // namespace

int records_regression(const std::string& dir, const std::string& ship_dir,
                       const std::string& junit, bool json) {
  if (!fs::is_directory(dir)) throw InputError({dir, 0, "--records"}, "folder not found");
  if (ship_dir.empty()) throw InputError({"command line", 0, "--ship"}, "--records needs --ship");
  std::vector<Case> cases;
  std::vector<std::string> specs;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".xml") {
      const io::XmlSection root = io::load_xml(e.path().string());
      if (text::lower(root.tag) == "calibration") specs.push_back(e.path().string());
    }
  std::sort(specs.begin(), specs.end());
  for (const auto& s : specs) spec_cases(s, ship_dir, cases);
  if (paths::is_file((fs::path(dir) / "records.lst").string()))
    replay_cases(fs::path(dir), ship_dir, cases);
  if (cases.empty())
    throw InputError({dir, 0, "--records"},
                     "no calibration spec (*.xml) and no records.lst in the folder");
  int failed = 0;
  for (const auto& c : cases) failed += c.passed() ? 0 : 1;
  if (!junit.empty()) write_junit(junit, cases, "ftsim regression " + dir + " " + ship_dir);
  if (json) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& c : cases)
      j.push_back({{"suite", c.suite},
                   {"case", c.name},
                   {"value", std::isfinite(c.value) ? nlohmann::json(c.value) : nullptr},
                   {"tolerance", c.tolerance},
                   {"type", c.kind},
                   {"passed", c.passed()},
                   {"failure", c.failure}});
    std::cout << nlohmann::json{{"records", dir},
                                {"ship", ship_dir},
                                {"cases", j},
                                {"failed", failed}}
                     .dump(2)
              << "\n";
  } else {
    for (const auto& c : cases)
      std::cout << std::left << std::setw(44) << c.suite << std::setw(30) << c.name << std::right
                << std::setw(12) << std::setprecision(4) << c.value << std::setw(10) << c.tolerance
                << "  " << (c.passed() ? "ok" : "FAIL") << "\n";
    std::cout << cases.size() - static_cast<std::size_t>(failed) << "/" << cases.size()
              << " cases within tolerance\n";
  }
  return failed ? 4 : 0;
}

}  // namespace ftsim::cli
