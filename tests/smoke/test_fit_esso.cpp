// The committed Esso Osaka fit (config/fits/esso_osaka.xml -> config/ships/esso_osaka_fitted):
// the fitted ship is the base ship with the committed factors, a cheap part of the fit (its cost
// at the committed factors and at the base ship) reproduces the committed report, and every
// shipped record (turning, random, berthing; never the zigzag tests) replays with the fitted
// ship within the guards derived from the leave-one-out numbers (`ftsim regression --records`).
// Data: ../shared/data/esso_osaka (FRT-DS-ESSO; Wakita et al. 2022, Miyauchi et al. 2022;
// CC BY-NC-SA 4.0).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../support/cli_runner.hpp"
#include "ftsim/analysis/fit.hpp"
#include "ftsim/io/xml_dialect.hpp"

namespace fs = std::filesystem;
using namespace ftsim;
using namespace ftsim::analysis;

namespace {

const std::string kSpec = "config/fits/esso_osaka.xml";
const std::string kFitted = "config/ships/esso_osaka_fitted";

nlohmann::json committed_report() {
  std::ifstream in(kFitted + "/fit_report.json");
  return nlohmann::json::parse(in);
}

double coeff_of(const io::XmlSection& ship, const std::string& type, const std::string& name) {
  for (const auto* c : ship.sections_named("component"))
    if (c->attribute("type") == type)
      if (const auto* k = c->find(name)) return std::stod(k->value);
  return std::nan("");
}

void fitted_group(const std::string& group, int records) {
  const fs::path junit =
      fs::temp_directory_path() / ("ftsim_fitesso_" + std::to_string(getpid()) + group + ".xml");
  const auto r = test::run_ftsim("regression --records config/records/esso_osaka_fitted/" + group +
                                 " --ship " + kFitted + " --junit " + junit.string() + " --json");
  ASSERT_EQ(r.rc, 0) << r.err << r.out.substr(0, 3000);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("cases").size(), static_cast<std::size_t>(6 * records));
  EXPECT_EQ(j.at("failed").get<int>(), 0);
  fs::remove(junit);
}

}  // namespace

TEST(FitEsso, CommittedShipIsTheBaseShipWithTheCommittedFactors) {
  const FitSpec spec = read_fit_spec(kSpec);
  const auto rep = committed_report();
  ASSERT_EQ(rep.at("parameters").size(), spec.parameters.size());
  const io::XmlSection base = io::load_xml(spec.base_ship + "/ship.xml");
  const io::XmlSection fitted = io::load_xml(kFitted + "/ship.xml");
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    const auto& p = spec.parameters[k];
    const double f = rep.at("parameters")[k].at("factor").get<double>();
    EXPECT_EQ(rep.at("parameters")[k].at("target").get<std::string>(), p.target());
    EXPECT_GE(f, p.lower * (1 - 1e-12));
    EXPECT_LE(f, p.upper * (1 + 1e-12));
    const double b = coeff_of(base, p.component, p.coeff),
                 v = coeff_of(fitted, p.component, p.coeff);
    EXPECT_NEAR(v, b * f, 1e-8 * std::abs(b * f)) << p.name;
  }
}

TEST(FitEsso, CostAtCommittedFactorsReproducesTheReport) {
  // One evaluation of the multiple-shooting cost at the committed factors and one at the base
  // ship (the whole fit takes minutes: `ftsim fit config/fits/esso_osaka.xml` reruns it).
  const FitSpec spec = read_fit_spec(kSpec);
  const auto rep = committed_report();
  std::vector<double> f, f0;
  for (const auto& p : rep.at("parameters")) {
    f.push_back(p.at("factor").get<double>());
    f0.push_back(p.at("initial_factor").get<double>());
  }
  const double after = rep.at("cost_after").get<double>(),
               before = rep.at("cost_before").get<double>();
  EXPECT_NEAR(fit_cost(spec, f), after, 1e-6 * after);
  EXPECT_NEAR(fit_cost(spec, f0), before, 1e-6 * before);
  EXPECT_LT(after, before);
}

TEST(FitEsso, FittedShipReplaysTurningRecords) { fitted_group("turning", 15); }
TEST(FitEsso, FittedShipReplaysRandomRecords) { fitted_group("random", 9); }
TEST(FitEsso, FittedShipReplaysBerthingRecords) { fitted_group("berthing", 8); }
