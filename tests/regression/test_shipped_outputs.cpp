// Every shipped scenario's outputs, byte for byte: each scenario in config/scenarios runs its
// first 300 s (whole for the shorter ones) and the FNV-1a digests of its trajectory.csv,
// events.csv and summary.json must equal those recorded in tests/data/shipped_outputs.digest.
// A change meant to keep results (a refactoring, exact speed work) leaves the file as it is; a
// change that alters results on purpose rewrites it and says why in its commit:
//   FTSIM_UPDATE_DIGESTS=1 build/ftsim_tests --gtest_filter='ShippedOutputs.*'
// (the whole runs: tools/shipped_outputs.sh BIN DIR, then --compare two such folders).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "ftsim/scenario/run_plan.hpp"

namespace fs = std::filesystem;
using namespace ftsim;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string fnv1a(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

const char* kDigests = "tests/data/shipped_outputs.digest";

TEST(ShippedOutputs, EveryScenarioGivesItsRecordedBytes) {
  std::map<std::string, std::string> got;
  const fs::path tmp =
      fs::temp_directory_path() / ("ftsim_shipped_outputs_" + std::to_string(::getpid()));
  for (const auto& e : fs::directory_iterator("config/scenarios")) {
    if (e.path().extension() != ".xml") continue;
    const std::string name = e.path().stem().string();
    Scenario s = load_scenario("config/scenarios/" + e.path().filename().string());
    if (!s.duration || *s.duration > 300.0) s.duration = 300.0;
    const fs::path dir = tmp / name;
    write_run(run_scenario(s), dir.string());
    for (const char* f : {"trajectory.csv", "events.csv", "summary.json"})
      got[name + " " + f] = fnv1a(slurp(dir / f));
  }
  fs::remove_all(tmp);
  ASSERT_GE(got.size(), 3u * 40);
  if (std::getenv("FTSIM_UPDATE_DIGESTS")) {
    std::ofstream out(kDigests, std::ios::binary);
    for (const auto& [k, v] : got) out << k << " " << v << "\n";
    GTEST_SKIP() << "wrote " << kDigests;
  }
  std::map<std::string, std::string> want;
  std::ifstream in(kDigests);
  ASSERT_TRUE(in) << kDigests << " is missing (FTSIM_UPDATE_DIGESTS=1 writes it)";
  for (std::string name, file, digest; in >> name >> file >> digest;)
    want[name + " " + file] = digest;
  EXPECT_EQ(want.size(), got.size()) << "scenarios added or removed: update " << kDigests;
  for (const auto& [k, v] : got) {
    const auto it = want.find(k);
    if (it == want.end()) {
      ADD_FAILURE() << k << ": no recorded digest";
      continue;
    }
    EXPECT_EQ(v, it->second) << k << " changed: if on purpose, FTSIM_UPDATE_DIGESTS=1 and say why";
  }
}

}  // namespace
