// Resources (scenario/resources.hpp): each ship, mesh, grid and gauge is read once per Resources
// object, whatever the spelling of its path and however many threads ask; a failed load is not
// kept. The 78-case Western Scheldt study (config/studies/western_scheldt_tidal.xml) loads its
// mesh, its tide gauge and its ship once each.
#include <gtest/gtest.h>

#include <filesystem>
#include <thread>
#include <vector>

#include "ftsim/core/error.hpp"
#include "ftsim/scenario/resources.hpp"
#include "ftsim/study/batch.hpp"
#include "ftsim/study/study.hpp"

using namespace ftsim;
namespace fs = std::filesystem;

namespace {

const std::string kSrc = FTSIM_SOURCE_DIR;

TEST(Resources, OneLoadPerFileWhateverThePathSpelling) {
  Resources r;
  const auto a = r.ship(kSrc + "/config/ships/kvlcc2");
  const auto b = r.ship(kSrc + "/config/ships/../ships/./kvlcc2/");
  EXPECT_EQ(a.get(), b.get());
  EXPECT_EQ(r.loads().ships, 1);
  const auto c = r.ship(kSrc + "/config/ships/kvlcc2_mmg");
  EXPECT_NE(a.get(), c.get());
  EXPECT_EQ(r.loads().ships, 2);
}

TEST(Resources, ConcurrentRequestsShareOneLoad) {
  Resources r;
  std::vector<const void*> got(8);
  std::vector<std::thread> t;
  for (std::size_t i = 0; i < got.size(); ++i)
    t.emplace_back([&, i] { got[i] = r.ship(kSrc + "/config/ships/qflex_lng").get(); });
  for (auto& th : t) th.join();
  for (const void* p : got) EXPECT_EQ(p, got[0]);
  EXPECT_EQ(r.loads().ships, 1);
}

TEST(Resources, AFailedLoadIsNotKept) {
  Resources r;
  EXPECT_THROW(r.ship(kSrc + "/config/ships/no_such_ship"), InputError);
  EXPECT_THROW(r.ship(kSrc + "/config/ships/no_such_ship"), InputError);
  EXPECT_EQ(r.loads().ships, 0);
  EXPECT_THROW(r.gauge(kSrc + "/no_such_gauge.noos"), InputError);
}

TEST(Resources, AShipPutInMemoryIsServedWithoutLoading) {
  Resources r, other;
  const auto m = other.ship(kSrc + "/config/ships/kvlcc2");
  r.put_ship("in-memory-ship", m);
  EXPECT_EQ(r.ship("in-memory-ship").get(), m.get());
  EXPECT_EQ(r.loads().ships, 0);
}

TEST(Resources, ABatchLoadsItsShipOnce) {
  const auto cases = make_batch({kSrc + "/config/scenarios/default.xml"}, {4.0, 5.0, 6.0}, {});
  ASSERT_EQ(cases.size(), 3u);
  std::vector<BatchCase> shortened = cases;
  for (auto& c : shortened) c.scenario.duration = 20.0;
  Resources r;
  const auto res = run_batch(shortened, 2, "", r);
  for (const auto& x : res) EXPECT_TRUE(x.ok) << x.id << ": " << x.error;
  EXPECT_EQ(r.loads().ships, 1);
}

// The whole tidal study's 78 cases, each cut to 10 s of sailing (the loads happen when a case is
// prepared, before it sails): one mesh, one gauge, one ship.
TEST(Resources, TheWesternScheldtStudyLoadsMeshGaugeAndShipOnce) {
  const auto m = study::load_manifest(kSrc + "/config/studies/western_scheldt_tidal.xml");
  auto cases = study::expand(m);
  ASSERT_EQ(cases.size(), 78u);
  for (auto& c : cases) c.scenario.duration = 10.0;
  const fs::path out = fs::temp_directory_path() / "ftsim_resources_study";
  fs::remove_all(out);
  Resources r;
  study::RunOptions o;
  o.jobs = 2;
  o.resources = &r;
  const auto sum = study::run_cases(m, cases, cases, out.string(), o);
  EXPECT_EQ(sum.run, 78u);
  EXPECT_EQ(sum.failed, 0u);
  const auto n = r.loads();
  EXPECT_EQ(n.meshes, 1);
  EXPECT_EQ(n.gauges, 1);
  EXPECT_EQ(n.ships, 1);
  EXPECT_EQ(n.grids, 0);
  fs::remove_all(out);
}

}  // namespace
