// ftsim evaluate RUN_DIR... | --metrics FILE [--weights w1,..,w5] [--json]: the five
// performance indexes of thesis 5.10.2 (5.61-5.65) per run and the grey relational ranking of
// 5.10.3 (rho = 0.5) over the alternatives.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "ftsim/analysis/grey_relational.hpp"
#include "ftsim/autopilot/metrics.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/core/path_checks.hpp"
#include "ftsim/core/text.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/io/xml_dialect.hpp"

namespace {

using namespace ftsim;
using namespace ftsim::analysis;

struct EvaluateArgs {
  std::vector<std::string> runs, names;
  std::string metrics, rudder = "rudder1";
  std::vector<double> weights;
  double from = -1e300, to = 1e300;
  bool json = false;
};

/// The indexes of one run folder (trajectory.csv; summary.json tells course from track control).
Alternative run_indexes(const std::string& dir, const EvaluateArgs& a, std::string& end_reason) {
  namespace fs = std::filesystem;
  const fs::path traj = fs::path(dir) / "trajectory.csv";
  if (!paths::exists(traj)) throw InputError(dir + ": no trajectory.csv (give ftsim run folders)");
  bool course = false;
  const fs::path sp = fs::path(dir) / "summary.json";
  if (paths::exists(sp)) {
    std::ifstream in(sp);
    const auto s = nlohmann::json::parse(in);
    course = text::upper(s.value("manoeuvre", "")) == "COURSECONTROL";
    end_reason = s.value("end_reason", "");
  }
  const auto m = autopilot::performance_metrics(io::read_trajectory_csv(traj.string()), a.rudder,
                                                a.from, a.to);
  Alternative alt;
  alt.name = fs::path(dir).lexically_normal().filename().string();
  if (alt.name.empty() || alt.name == ".")
    alt.name = fs::path(dir).lexically_normal().parent_path().filename().string();
  const std::optional<double> none;
  alt.values = {course ? none : m.mTEI_m, course ? none : m.MTE_m, m.mRI_deg, m.mRTV_deg,
                m.mHEI_deg};
  return alt;
}

std::vector<Alternative> read_metrics_csv(const std::string& path) {
  const io::CsvTable t = io::read_csv(path);
  const std::vector<std::string> want{"name", "mTEI", "MTE", "mRI", "mRTV", "mHEI"};
  if (t.header.size() != want.size())
    throw InputError({path, 1, "header"}, "expected the header name,mTEI,MTE,mRI,mRTV,mHEI");
  for (std::size_t i = 0; i < want.size(); ++i) {
    std::string h = t.header[i];
    const auto lb = h.find(" [");
    if (lb != std::string::npos) h = h.substr(0, lb);
    if (text::lower(h) != text::lower(want[i]))
      throw InputError({path, 1, "header"}, "column " + std::to_string(i + 1) + " is '" +
                                                t.header[i] + "', expected '" + want[i] + "'");
  }
  std::vector<Alternative> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    Alternative a;
    a.name = t.rows[r][0];
    for (std::size_t j = 1; j < want.size(); ++j) {
      const std::string& c = t.rows[r][j];
      if (c.empty() || text::lower(c) == "null" || text::lower(c) == "nan")
        a.values.push_back(std::nullopt);
      else
        a.values.push_back(io::parse_real(c, {path, static_cast<int>(r + 2), want[j]}));
    }
    out.push_back(a);
  }
  if (out.empty()) throw InputError(path + ": no alternatives");
  return out;
}

const ftsim::cli::Registrar reg("evaluate", [](CLI::App& app) {
  auto a = std::make_shared<EvaluateArgs>();
  auto* s =
      app.add_subcommand("evaluate",
                         "Performance indexes (mTEI, MTE, mRI, mRTV, mHEI) of runs and their grey "
                         "relational ranking");
  s->add_option("runs", a->runs, "ftsim run folders (one per alternative)");
  s->add_option("--names", a->names, "names of the alternatives (default: folder names)")
      ->delimiter(',');
  s->add_option("--metrics", a->metrics, "CSV name,mTEI,MTE,mRI,mRTV,mHEI instead of run folders");
  s->add_option("--weights", a->weights, "weights of mTEI,MTE,mRI,mRTV,mHEI (default 1 each)")
      ->delimiter(',');
  s->add_option("--rudder", a->rudder, "rudder column (default rudder1)");
  s->add_option("--from", a->from, "start of the window (s)");
  s->add_option("--to", a->to, "end of the window (s)");
  s->add_flag("--json", a->json, "print one JSON object on stdout");
  s->callback([a] {
    if (a->metrics.empty() == a->runs.empty())
      throw InputError("evaluate needs run folders or --metrics FILE (one of the two)");
    std::vector<Alternative> alts;
    std::vector<std::string> reasons;
    if (!a->metrics.empty()) {
      alts = read_metrics_csv(a->metrics);
      reasons.assign(alts.size(), "");
    } else {
      for (const auto& d : a->runs) {
        std::string why;
        alts.push_back(run_indexes(d, *a, why));
        reasons.push_back(why);
      }
    }
    if (!a->names.empty()) {
      if (a->names.size() != alts.size())
        throw InputError("--names: " + std::to_string(a->names.size()) + " names for " +
                         std::to_string(alts.size()) + " alternatives");
      for (std::size_t i = 0; i < alts.size(); ++i) alts[i].name = a->names[i];
    }
    const GreyRanking g = grey_relational_ranking(alts, a->weights);
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t i = 0; i < alts.size(); ++i) {
      nlohmann::json e;
      e["name"] = alts[i].name;
      for (std::size_t j = 0; j < index_names().size(); ++j)
        e[index_names()[j]] =
            alts[i].values[j] ? nlohmann::json(*alts[i].values[j]) : nlohmann::json(nullptr);
      e["grey_relational_degree"] = g.degree[i];
      e["rank"] = g.rank[i];
      if (!reasons[i].empty()) e["end_reason"] = reasons[i];
      list.push_back(e);
    }
    if (a->json) {
      std::cout << nlohmann::json{{"alternatives", list}}.dump(2) << "\n";
      return;
    }
    std::printf("%-28s %10s %10s %10s %10s %10s %8s %5s\n", "alternative", "mTEI m", "MTE m",
                "mRI deg", "mRTV deg", "mHEI deg", "degree", "rank");
    for (const auto& e : list) {
      std::printf("%-28s", e["name"].get<std::string>().c_str());
      for (const auto& k : index_names()) {
        if (e[k].is_null())
          std::printf(" %10s", "-");
        else
          std::printf(" %10.4f", e[k].get<double>());
      }
      std::printf(" %8.4f %5d\n", e["grey_relational_degree"].get<double>(), e["rank"].get<int>());
    }
  });
});

}  // namespace
