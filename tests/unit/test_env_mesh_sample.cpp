// sample_mesh_point (environment/mesh_sample.hpp), the point query of `ftsim mesh --at` and
// ftsim.Environment.sample, on a small local mesh whose fields are linear in space and time: the
// values are known exactly. The real files are checked against the CLI and independent readers
// in python/tests/test_environment.py and test_waterways.py.
#include <gtest/gtest.h>

#include <cmath>

#include "ftsim/environment/mesh_sample.hpp"

using namespace ftsim;

namespace {

double bed_at(double east, double north) { return 5.0 + 0.1 * east - 0.05 * north; }

/// Two 10 m triangles (x east 0..10, y north 0..10), crs local, two frames 3600 s apart: the
/// level rises from 0 to -6 m (frame 1 dries the shallow corner), u = 1, v = 0.5 m/s.
std::shared_ptr<const MeshData> small_mesh() {
  RawMesh r;
  r.format = "ugrid";
  r.x = {0, 10, 10, 0};
  r.y = {0, 0, 10, 10};
  r.cell_nodes = {0, 1, 2, 0, 2, 3};
  r.cell_offsets = {0, 3, 6};
  for (std::size_t i = 0; i < 4; ++i) r.bed.push_back(bed_at(r.x[i], r.y[i]));
  r.times = {1.7e9, 1.7e9 + 3600};
  r.level = {std::vector<double>(4, 0.0), std::vector<double>(4, -6.0)};
  r.u_east = {std::vector<double>(4, 1.0), std::vector<double>(4, 1.0)};
  r.v_north = {std::vector<double>(4, 0.5), std::vector<double>(4, 0.5)};
  r.current_method = "test current";
  r.where = {"small", 0, ""};
  MeshReadOptions o;
  o.crs = "local";
  return build_mesh_data(r, o, "small");
}

}  // namespace

TEST(EnvMeshSample, LinearFieldsInSpaceAndTime) {
  const auto d = small_mesh();
  const MeshPointSample s = sample_mesh_point(d, {2.0, 7.0, 1.7e9 + 1800, "local"}, {});
  ASSERT_TRUE(s.inside);
  EXPECT_DOUBLE_EQ(s.north, 7.0);  // local: x east, y north (GIS order)
  EXPECT_DOUBLE_EQ(s.east, 2.0);
  EXPECT_EQ(s.cell, 1);
  EXPECT_NEAR(*s.bed_depth, bed_at(2.0, 7.0), 1e-12);
  EXPECT_NEAR(*s.water_level, -3.0, 1e-12);  // half-way between the frames
  EXPECT_NEAR(*s.water_depth, bed_at(2.0, 7.0) - 3.0, 1e-12);
  EXPECT_FALSE(*s.dry);
  EXPECT_NEAR(*s.current_north, 0.5, 1e-12);
  EXPECT_NEAR(*s.current_east, 1.0, 1e-12);
  EXPECT_NE(s.current_method.find("test current; barycentric"), std::string::npos);
  const nlohmann::json j = to_json(s);
  EXPECT_EQ(j["time"], "2023-11-14T22:43:20Z");
  EXPECT_DOUBLE_EQ(j["current_speed_ms"].get<double>(), std::hypot(0.5, 1.0));
  EXPECT_DOUBLE_EQ(j["water_depth_m"].get<double>(), *s.water_depth);
  // Frame 1 at the shallow corner (bed 4.6 m, level -6 m): dry; no time = the first frame.
  EXPECT_TRUE(*sample_mesh_point(d, {0.5, 9.0, 1.7e9 + 3600, "local"}, {}).dry);
  EXPECT_NEAR(*sample_mesh_point(d, {2.0, 7.0, std::nullopt, "local"}, {}).water_level, 0.0, 1e-12);
}

TEST(EnvMeshSample, OutsideIsNotAnErrorAndBadArgumentsAre) {
  const auto d = small_mesh();
  const MeshPointSample out = sample_mesh_point(d, {20.0, 5.0, std::nullopt, ""}, {});
  EXPECT_FALSE(out.inside);
  EXPECT_FALSE(out.bed_depth || out.water_level || out.dry || out.current_north);
  EXPECT_EQ(to_json(out).size(), 5u);  // crs, crs_operation, x_north_m, y_east_m, inside
  EXPECT_THROW(sample_mesh_point(d, {5, 5, 1.7e9 + 7200, "local"}, {"at", 0, ""}, {"t", 0, ""}),
               InputError);
  try {
    sample_mesh_point(d, {5, 5, 1.7e9 - 1, "local"}, {"at", 0, ""}, {"t", 0, ""});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("t: time ", 0), 0u) << e.what();
  }
  EXPECT_THROW(sample_mesh_point(d, {5, 5, std::nullopt, "EPSG:4326"}, {"at", 0, ""}), InputError);
  EXPECT_THROW(parse_mesh_time(*d, "5", {"t", 0, ""}), InputError);  // a dated file takes UTC text
  EXPECT_EQ(point_current_depth("", 12.0, {}), "draft");
  EXPECT_EQ(point_current_depth("", std::nan(""), {}), "depth_mean");
  EXPECT_THROW(point_current_depth("draught", 12.0, {}), InputError);
}
