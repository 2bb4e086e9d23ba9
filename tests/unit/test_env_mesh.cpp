// Unstructured meshes: point location, linear interpolation, the readers on the shared real files
// (../shared/data/waterways/), CRS handling, tide gauges, and the environment built from them.
// Expected values marked "ncdump" were read from the files with ncdump (SF Bay depth averages:
// ncdump output averaged over the 20 sigma layers with their siglev thicknesses by a separate
// script); those marked "struct" by an independent Python struct reader of the SELAFIN records.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "ftsim/core/datetime.hpp"
#include "ftsim/environment/confined_environment.hpp"
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/environment/mesh_data.hpp"
#include "ftsim/environment/mesh_fields.hpp"
#include "ftsim/environment/tide_gauge.hpp"

using namespace ftsim;
namespace fs = std::filesystem;

namespace {

std::string data(const std::string& rel) {
  return std::string(FTSIM_SOURCE_DIR) + "/../shared/data/waterways/" + rel;
}

// A mixed mesh on a 3 x 3 node lattice (spacing 10 m): two quads (one given clockwise) and four
// triangles.
TriMesh mixed_mesh(std::vector<double>& xs, std::vector<double>& ys) {
  xs.clear();
  ys.clear();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      xs.push_back(10.0 * i + (i == 1 && j == 1 ? 1.5 : 0.0));  // a slightly irregular centre
      ys.push_back(10.0 * j);
    }
  // nodes: n(i, j) = 3 i + j
  const std::vector<std::int32_t> cells = {0, 1, 4, 3,  // quad
                                           1, 2, 5,     // triangles
                                           1, 5, 4,     //
                                           3, 4, 7, 6,  // quad, the other orientation
                                           4, 5, 8, 4, 8, 7};
  const std::vector<std::int32_t> offsets = {0, 4, 7, 10, 14, 17, 20};
  return TriMesh(xs, ys, cells, offsets, {"mixed", 0, ""});
}

}  // namespace

TEST(EnvMesh, LinearFieldsAreReproducedExactlyOnMixedCells) {
  std::vector<double> xs, ys;
  const TriMesh m = mixed_mesh(xs, ys);
  EXPECT_EQ(m.cells(), 6u);
  EXPECT_EQ(m.triangles(), 8u);  // quads split in two for the point location
  std::vector<double> f(xs.size());
  auto lin = [](double x, double y) { return 3.0 + 0.5 * x - 0.25 * y; };
  for (std::size_t i = 0; i < xs.size(); ++i) f[i] = lin(xs[i], ys[i]);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 20.0);
  for (int k = 0; k < 2000; ++k) {
    const double x = u(rng), y = u(rng);
    const MeshHit h = m.locate(x, y);
    ASSERT_TRUE(h.inside) << x << " " << y;
    EXPECT_NEAR(h.interpolate(f.data()), lin(x, y), 1e-12);
    double sum = 0;
    for (int i = 0; i < h.count; ++i) sum += h.weights[static_cast<std::size_t>(i)];
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
  EXPECT_FALSE(m.locate(-0.1, 5).inside);
  EXPECT_FALSE(m.locate(5, 20.01).inside);
  EXPECT_FALSE(m.locate(std::nan(""), 5).inside);
  EXPECT_TRUE(m.locate(0, 0).inside);  // a corner node
}

TEST(EnvMesh, BadConnectivityIsANamedError) {
  const std::vector<double> x = {0, 0, 10, 10}, y = {0, 10, 10, 0};
  auto expect_error = [&](std::vector<std::int32_t> c, std::vector<std::int32_t> o,
                          const std::string& what) {
    try {
      TriMesh(x, y, c, o, {"bad.nc", 0, ""});
      ADD_FAILURE() << "no error for " << what;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expect_error({0, 1, 7}, {0, 3}, "refers to node 7");
  expect_error({0, 1, 1}, {0, 3}, "twice");
  expect_error({0, 1}, {0, 2}, "has 2 nodes");
  expect_error({0, 2, 2, 0}, {0, 4}, "twice");
  const std::vector<double> xl = {0, 5, 10}, yl = {0, 5, 10};  // collinear
  try {
    TriMesh(xl, yl, {0, 1, 2}, {0, 3}, {"bad.nc", 0, ""});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("zero area"), std::string::npos);
  }
  // A bow-tie quad cannot be split.
  try {
    TriMesh(x, y, {0, 2, 1, 3}, {0, 4}, {"bad.nc", 0, ""});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cell 0"), std::string::npos) << e.what();
  }
}

TEST(EnvMesh, WesternScheldtNetworkFile) {
  MeshReadOptions o;
  const RawMesh raw = read_raw_mesh(data("western_scheldt/westerscheldt_net.nc"), o);
  EXPECT_EQ(raw.format, "dflowfm_net");
  EXPECT_EQ(raw.crs, "EPSG:28992");
  ASSERT_EQ(raw.x.size(), 8916u);                 // ncdump: nNetNode
  ASSERT_EQ(raw.cell_offsets.size(), 8355u + 1);  // ncdump: nNetElem
  int quads = 0, tris = 0;
  for (std::size_t c = 0; c + 1 < raw.cell_offsets.size(); ++c)
    (raw.cell_offsets[c + 1] - raw.cell_offsets[c] == 4 ? quads : tris) += 1;
  EXPECT_EQ(quads, 8228);
  EXPECT_EQ(tris, 127);
  // ncdump: NetNode_x/y/z[0] = 76992.2688262485, 369302.023916829, -0.877280474916618 (z up)
  EXPECT_NEAR(raw.x[0], 76992.2688262485, 1e-8);  // (ncdump prints 15 digits)
  EXPECT_NEAR(raw.y[0], 369302.023916829, 1e-8);
  EXPECT_NEAR(raw.bed[0], 0.877280474916618, 1e-13);
  EXPECT_NEAR(raw.bed[1], 17.3113660257956, 1e-12);
  // ncdump: NetElemNode[0] = 233, 712, 601, _ (1-based, fill)
  EXPECT_EQ(raw.cell_offsets[1], 3);
  EXPECT_EQ(raw.cell_nodes[0], 232);
  EXPECT_EQ(raw.cell_nodes[2], 600);

  const auto d = load_mesh(data("western_scheldt/westerscheldt_net.nc"), o);
  EXPECT_EQ(d->mesh->triangles(), 8228u * 2 + 127u);
  const MeshBathymetry bathy(d);
  // At a node the interpolant is the node value.
  const BedQuery q = bathy.bed(d->mesh->x()[1], d->mesh->y()[1]);
  EXPECT_TRUE(q.inside);
  EXPECT_NEAR(q.depth, 17.3113660257956, 1e-9);
  // Bed levels -59.0 .. +6.4 m NAP (README): depths 59 .. -6.4.
  double lo = 1e9, hi = -1e9;
  for (double b : d->bed) {
    lo = std::min(lo, b);
    hi = std::max(hi, b);
  }
  EXPECT_NEAR(hi, 59.0, 0.1);
  EXPECT_NEAR(lo, -6.4, 0.1);
  // Far outside: not inside, a finite depth.
  const BedQuery out = bathy.bed(1e7, 1e7);
  EXPECT_FALSE(out.inside);
  EXPECT_TRUE(std::isfinite(out.depth));
}

TEST(EnvMesh, PointLocationMatchesBruteForceOnTheRealMesh) {
  const auto d = load_mesh(data("western_scheldt/westerscheldt_net.nc"), MeshReadOptions{});
  const TriMesh& m = *d->mesh;
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> ux(m.min_x() - 100, m.max_x() + 100),
      uy(m.min_y() - 100, m.max_y() + 100);
  int inside = 0;
  for (int k = 0; k < 3000; ++k) {
    const double x = ux(rng), y = uy(rng);
    const MeshHit a = m.locate(x, y), b = m.locate_brute_force(x, y);
    ASSERT_EQ(a.inside, b.inside) << x << " " << y;
    if (!a.inside) continue;
    ++inside;
    EXPECT_NEAR(a.interpolate(d->bed.data()), b.interpolate(d->bed.data()), 1e-9);
  }
  EXPECT_GT(inside, 100);  // the estuary fills a fair part of its bounding box
}

TEST(EnvMesh, FrameAxisOrderAndProjection) {
  // Near the RD New origin (Amersfoort, x = 155000 E, y = 463000 N): RD x is east, y north.
  const LocalFrame f(52.15517440, 5.38720621);
  std::vector<double> n, e;
  f.to_local("EPSG:28992", {155000.0, 156000.0, 155000.0}, {463000.0, 463000.0, 464000.0}, n, e,
             {});
  EXPECT_LT(std::hypot(n[0], e[0]), 150.0);  // the Bessel/WGS84 datum shift, ~0.1 km
  EXPECT_NEAR(e[1] - e[0], 1000.0, 1.0);     // RD x is east -> ftsim y
  EXPECT_NEAR(n[1] - n[0], 0.0, 20.0);       // (RD grid convergence is small here)
  EXPECT_NEAR(n[2] - n[0], 1000.0, 1.0);     // RD y is north -> ftsim x
  // lon/lat in (GIS order lon first).
  f.to_local("EPSG:4326", {5.38720621}, {52.15517440 + 0.01}, n, e, {});
  EXPECT_NEAR(n[0], 1113.0, 2.0);  // 0.01 deg of latitude
  EXPECT_NEAR(e[0], 0.0, 0.01);
  // UTM 31N (central meridian 3 E, no datum shift): a point on 3 E lies north of a frame origin
  // on 3 E, and the round trip returns it.
  const LocalFrame g(51.4439, 3.0);
  g.to_local("EPSG:32631", {500000.0}, {5700000.0}, n, e, {});
  EXPECT_NEAR(e[0], 0.0, 1e-6);
  const auto back = g.from_local("EPSG:32631", n[0], e[0]);
  EXPECT_NEAR(back.first, 500000.0, 1e-6);
  EXPECT_NEAR(back.second, 5700000.0, 1e-6);
  try {
    f.to_local("EPSG:999999", {0.0}, {0.0}, n, e, {});
    ADD_FAILURE();
  } catch (const InputError& err) {  // the code in the message
    EXPECT_NE(std::string(err.what()).find("EPSG:999999"), std::string::npos) << err.what();
  }
  // The operation used is named: RD New's datum shift to WGS 84, not a ballpark.
  const std::string op = f.to_local("EPSG:28992", {155000.0}, {463000.0}, n, e, {});
  EXPECT_NE(op.find("Amersfoort to WGS 84"), std::string::npos) << op;
  EXPECT_EQ(op.find("allpark"), std::string::npos) << op;
  // A CRS without a datum PROJ can relate to WGS 84 (a sphere of its own) gets only a ballpark
  // transformation: refused, not placed ~100 m off silently.
  try {
    f.to_local("+proj=longlat +a=6370000 +b=6370000 +type=crs", {5.0}, {52.0}, n, e, {});
    ADD_FAILURE();
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("ballpark"), std::string::npos) << err.what();
  }
}

TEST(EnvMesh, FvcomSanFranciscoBay) {
  const auto d = load_mesh(data("sf_central_bay/sfbofs_fvcom_20240523.nc"), MeshReadOptions{});
  EXPECT_EQ(d->format, "fvcom");
  EXPECT_EQ(d->mesh->nodes(), 551u);  // ncdump: node
  EXPECT_EQ(d->mesh->cells(), 903u);  // ncdump: nele
  ASSERT_EQ(d->times.size(), 10u);
  EXPECT_EQ(format_utc(d->times.front()), "2024-05-23T00:00:00Z");  // ncdump: Times
  EXPECT_EQ(format_utc(d->times.back()), "2024-05-23T09:00:00Z");
  const double x0 = d->mesh->x()[0], y0 = d->mesh->y()[0];
  EXPECT_NEAR(MeshBathymetry(d).bed(x0, y0).depth, 5.11, 1e-5);                   // ncdump: h[0]
  EXPECT_NEAR(MeshWaterLevel(d).at(d->times[0], x0, y0).level, 0.0651072, 1e-6);  // zeta[0][0]
  // Node 1 (1-based) belongs to element 1 only: its depth average (ncdump + siglev weights).
  const MeshCurrent c(d, d->times[0]);
  const CurrentQuery q = c.at(0.0, x0, y0);
  EXPECT_NEAR(q.velocity[0], 0.2572441815, 1e-6);  // north = v
  EXPECT_NEAR(q.velocity[1], 0.03298398, 1e-6);    // east = u
  const CurrentQuery q5 = c.at(5 * 3600.0, x0, y0);
  EXPECT_NEAR(q5.velocity[0], 0.06335441330, 1e-6);
  EXPECT_NEAR(q5.velocity[1], 0.00812333562, 1e-6);
  // Halfway between frames 0 and 1: the mean of the two (linear in time).
  const CurrentQuery qh = c.at(1800.0, x0, y0);
  const CurrentQuery q1 = c.at(3600.0, x0, y0);
  EXPECT_NEAR(qh.velocity[0], 0.5 * (q.velocity[0] + q1.velocity[0]), 1e-12);
  EXPECT_NEAR(qh.dvdt[0], (q1.velocity[0] - q.velocity[0]) / 3600.0, 1e-12);
  // Depth-averaged speeds up to ~0.9 m/s (README) and never NaN anywhere.
  double vmax = 0;
  for (std::size_t k = 0; k < d->times.size(); ++k)
    for (std::size_t n = 0; n < d->mesh->nodes(); ++n) {
      ASSERT_TRUE(std::isfinite(d->u_north[k][n]));
      vmax = std::max(vmax, std::hypot(d->u_north[k][n], d->v_east[k][n]));
    }
  EXPECT_GT(vmax, 0.5);
  EXPECT_LT(vmax, 0.95);
  // Outside the record: a named error, not a held value.
  EXPECT_THROW(c.at(9.5 * 3600.0, x0, y0), SimulationError);
}

// issue 23: the current's vertical rule from the environment file (default: over the draft), a
// misspelt value named, and the rule the run used stated (summary.json's environment notes).
// The values themselves against numpy: python/tests/test_waterways.py.
TEST(EnvMesh, FvcomCurrentOverTheDraft) {
  Particulars p;
  p.lpp = 309.1;
  p.beam = 50;
  p.draft = 12;
  const std::string dir = data("sf_central_bay");
  auto env_with = [&](const std::string& attr) {
    EnvironmentSpec spec = read_environment(
        io::parse_xml(R"(<environment><current type="mesh" file="sfbofs_fvcom_20240523.nc")" +
                      attr + "/></environment>"),
        dir);
    spec.start_time = parse_utc("2024-05-23T03:00:00Z");
    return make_environment(spec, p);
  };
  auto note = [](const Environment& e, const std::string& key) {
    const auto* ce = dynamic_cast<const ConfinedEnvironment*>(&e);
    for (const auto& [k, v] : ce->notes)
      if (k == key) return v;
    return std::string();
  };
  const auto draft = env_with(""), depth_mean = env_with(R"( current_depth="depth_mean")");
  EXPECT_NE(note(*draft, "current_depth").find("draft (mean over 0..12"), std::string::npos);
  EXPECT_NE(note(*draft, "current_method").find("current_depth=draft"), std::string::npos);
  EXPECT_EQ(note(*depth_mean, "current_depth"), "depth_mean");
  // Node 20 (1-based; h 36.7 m) at 03:00: the top 12 m flow at 0.146 m/s, the column at 0.573.
  MeshReadOptions o;
  o.origin = GeoPoint{37.82, -122.42};  // any frame: the node is sampled in its own
  o.current_depth = "draft";
  o.draft = 12;
  const auto d = load_mesh(data("sf_central_bay/sfbofs_fvcom_20240523.nc"), o);
  o.current_depth = "depth_mean";
  const auto m = load_mesh(data("sf_central_bay/sfbofs_fvcom_20240523.nc"), o);
  const double x = d->mesh->x()[19], y = d->mesh->y()[19], t = d->times[3];
  const Vec3 vd = MeshCurrent(d, t).at(0, x, y).velocity,
             vm = MeshCurrent(m, t).at(0, x, y).velocity;
  EXPECT_NEAR(std::hypot(vd[0], vd[1]), 0.146, 5e-4);
  EXPECT_NEAR(std::hypot(vm[0], vm[1]), 0.573, 5e-4);
  // A misspelt rule: a named error with the suggestion; a field the bathymetry does not read is
  // an unknown field there.
  try {
    env_with(R"( current_depth="depth-mean")");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'depth_mean'"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read_environment(io::parse_xml(R"(<environment>
      <bathymetry type="mesh" file="sfbofs_fvcom_20240523.nc" current_depth="draft"/>
      </environment>)"),
                                dir),
               InputError);
}

TEST(EnvMesh, UgridSanDiegoBay) {
  MeshReadOptions o;
  o.bed_variable = "elevation";
  o.bed_positive = "up";
  o.total_depth_variable = "depth";
  // The file states no CRS: a named error until one is given.
  EXPECT_THROW(load_mesh(data("san_diego_bay/adh_san_diego_ugrid.nc"), o), InputError);
  o.crs = "EPSG:32611";  // UTM 11N (x ~ 476 km E, y ~ 3621 km N)
  const auto d = load_mesh(data("san_diego_bay/adh_san_diego_ugrid.nc"), o);
  EXPECT_EQ(d->format, "ugrid");
  EXPECT_EQ(d->mesh->nodes(), 9140u);   // ncdump: node
  EXPECT_EQ(d->mesh->cells(), 16869u);  // ncdump: face
  ASSERT_EQ(d->times.size(), 49u);
  EXPECT_EQ(format_utc(d->times.front()), "2000-01-01T00:00:00Z");  // seconds since 2000-01-01
  const double x0 = d->mesh->x()[0], y0 = d->mesh->y()[0];
  EXPECT_NEAR(MeshBathymetry(d).bed(x0, y0).depth, 0.746346756, 1e-9);  // ncdump: -elevation[0]
  const MeshWaterLevel wl(d);
  // ncdump: elevation[0] + depth[0][0], and at frame 10 (time 18225 s)
  EXPECT_NEAR(wl.at(d->times[0], x0, y0).level, -0.746346756 + 1.7663466930389, 1e-9);
  EXPECT_NEAR(wl.at(d->times[10], x0, y0).level, -0.746346756 + 0.795978578098875, 1e-9);
  EXPECT_NEAR(d->times[10] - d->times[0], 18225.0, 1e-9);
}

TEST(EnvMesh, SelafinBothPrecisionsAndEndiannesses) {
  MeshReadOptions o;
  o.crs = "EPSG:27700";  // British National Grid (the Mersey example)
  const auto g = load_mesh(data("selafin/geo_mersey.slf"), o);  // big-endian float
  EXPECT_EQ(g->mesh->nodes(), 2429u);
  EXPECT_EQ(g->mesh->cells(), 4490u);
  EXPECT_TRUE(g->times.empty());  // geometry only
  EXPECT_NEAR(MeshBathymetry(g).bed(g->mesh->x()[0], g->mesh->y()[0]).depth, 10.954493522644043,
              1e-9);  // struct: -BOTTOM[0]
  // The results file has no date record: its bed can be used, its frames only with a date.
  const auto undated = load_mesh(data("selafin/f2d_mersey.slf"), o);
  EXPECT_TRUE(undated->undated);
  EXPECT_THROW(MeshWaterLevel{undated}, InputError);
  EXPECT_THROW(MeshCurrent(undated, 0.0), InputError);
  EXPECT_NO_THROW(MeshBathymetry{undated});
  // Its 2 frames are 44,700 s (12.4 h) apart: a warning.
  ASSERT_EQ(undated->warnings.size(), 1u);
  EXPECT_NE(undated->warnings[0].find("12.42 h"), std::string::npos) << undated->warnings[0];
  o.reference_time = parse_utc("2020-01-01T00:00:00Z");
  const auto r = load_mesh(data("selafin/f2d_mersey.slf"), o);
  EXPECT_FALSE(r->undated);
  ASSERT_EQ(r->times.size(), 2u);
  EXPECT_EQ(format_utc(r->times[0]), "2020-01-01T00:00:00Z");
  EXPECT_DOUBLE_EQ(r->times[1] - r->times[0], 44700.0);
  const double x100 = r->mesh->x()[100], y100 = r->mesh->y()[100];
  EXPECT_NEAR(MeshWaterLevel(r).at(r->times[1], x100, y100).level, 9.332526206970215, 1e-9);
  const CurrentQuery q = MeshCurrent(r, r->times[0]).at(44700.0, x100, y100);
  EXPECT_NEAR(q.velocity[1], 0.35245418548583984, 1e-9);   // VELOCITY U (east)
  EXPECT_NEAR(q.velocity[0], -0.27299126982688904, 1e-9);  // VELOCITY V (north)
  MeshReadOptions loc;
  loc.crs = "local";  // UTM-like coordinates taken as they are
  const auto s = load_mesh(data("selafin/serafind_double_le.slf"), loc);  // little-endian double
  EXPECT_EQ(s->mesh->nodes(), 17830u);
  EXPECT_EQ(s->mesh->cells(), 35093u);
  EXPECT_DOUBLE_EQ(s->mesh->y()[0], 440745.0614738668);  // struct: X[0] = east
  EXPECT_DOUBLE_EQ(s->mesh->x()[0], 5420249.897850932);  // struct: Y[0] = north
  EXPECT_NEAR(MeshBathymetry(s).bed(s->mesh->x()[0], s->mesh->y()[0]).depth, -101.1, 1e-9);
}

TEST(EnvMesh, BadFilesGiveNamedErrors) {
  const fs::path dir = fs::temp_directory_path() / "ftsim_mesh_bad";
  fs::create_directories(dir);
  auto expect = [](const std::string& path, MeshReadOptions o, const std::string& what) {
    try {
      load_mesh(path, o);
      ADD_FAILURE() << "no error for " << path;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  { std::ofstream(dir / "text.nc") << "not a netcdf file\n"; }
  expect((dir / "text.nc").string(), {}, "cannot open as NetCDF");
  expect((dir / "missing.nc").string(), {}, "not found");
  // A truncated SELAFIN file (cut inside the coordinates).
  {
    std::ifstream in(data("selafin/f2d_mersey.slf"), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(dir / "cut.slf", std::ios::binary) << bytes.substr(0, 60000);
  }
  MeshReadOptions bng;
  bng.crs = "EPSG:27700";
  expect((dir / "cut.slf").string(), bng, "truncated");
  MeshReadOptions wrong;
  wrong.format = "telemac3d";
  expect(data("western_scheldt/westerscheldt_net.nc"), wrong, "unknown mesh format");
  MeshReadOptions var;
  var.format = "ugrid";
  var.crs = "EPSG:32611";
  var.bed_variable = "elevatoin";
  expect(data("san_diego_bay/adh_san_diego_ugrid.nc"), var, "elevatoin");
  fs::remove_all(dir);
}

TEST(EnvMesh, NoosTideGaugeAndLag) {
  const GaugeRecord r = read_noos(data("western_scheldt/vlissingen_waterlevel_2018q1.noos"));
  EXPECT_EQ(r.times.size(), 12752u);
  EXPECT_EQ(r.location, "vlissingen");
  ASSERT_TRUE(r.position);
  EXPECT_NEAR(r.position->lon, 3.597577, 1e-9);
  EXPECT_EQ(format_utc(r.times.front()), "2018-01-01T00:00:00Z");
  EXPECT_DOUBLE_EQ(r.values.front(), 2.5);
  const GaugeWaterLevel at_gauge(r, 0, 0, 0.0, 3600);
  EXPECT_DOUBLE_EQ(at_gauge.at(parse_utc("2018-01-03T12:00Z"), 5e4, 0).level, 2.08);
  EXPECT_DOUBLE_EQ(at_gauge.at(parse_utc("2018-01-01T00:05Z"), 0, 0).level, 0.5 * (2.5 + 2.46));
  // 15 m/s celerity: 9 km away the level is the gauge's of 10 min earlier.
  const GaugeWaterLevel lagged(r, 0, 0, 15.0, 3600);
  EXPECT_DOUBLE_EQ(lagged.at(parse_utc("2018-01-01T00:20Z"), 9000, 0).level, 2.46);
  EXPECT_THROW(at_gauge.at(parse_utc("2018-05-01T00:00Z"), 0, 0), SimulationError);
  // Along a channel axis: an L from the gauge 6 km north, then 8 km east. A point 1 km beside
  // the far end is 14 km along (not the 10.05 km straight line): 14000 / 15 s of lag.
  const ChannelAxis l({0, 6000, 6000}, {0, 0, 8000}, {});
  EXPECT_DOUBLE_EQ(l.length(), 14000.0);
  EXPECT_NEAR(l.chainage(7000, 8000), 14000.0, 1e-9);  // beyond the end: clamped to it
  EXPECT_NEAR(l.chainage(5000, 3000), 6000.0 + 3000.0, 1e-9);
  EXPECT_NEAR(l.chainage(3000, -500), 3000.0, 1e-9);
  const GaugeWaterLevel along(r, 0, 0, 15.0, 3600, l);
  const GaugeWaterLevel straight(r, 0, 0, 15.0, 3600);
  EXPECT_NEAR(along.lag(6500, 8000), 14000.0 / 15.0, 1e-9);
  EXPECT_NEAR(straight.lag(6500, 8000), std::hypot(6500.0, 8000.0) / 15.0, 1e-9);
  EXPECT_THROW(ChannelAxis({0, 0}, {5, 5}, {}), InputError);  // a zero-length segment

  const fs::path dir = fs::temp_directory_path() / "ftsim_noos_bad";
  fs::create_directories(dir);
  auto expect = [&](const std::string& body, const std::string& what, const char* name) {
    const auto p = (dir / name).string();
    std::ofstream(p) << body;
    try {
      read_gauge(p);
      ADD_FAILURE() << "no error for " << body;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expect("# Timezone : MET\n201801010000 1.0\n201801010010 1.1\n", "time zone", "a.noos");
  expect("201801010000 1.0\n201801010000 1.1\n", "not after", "b.noos");
  expect("201801010000 1.0\n2018010100 1.1\n", "YYYYMMDDhhmm", "c.noos");
  expect("201801010000 1.0\n201801010010 one\n", ":2", "d.noos");  // names the line
  expect("time,level [m]\n2018-01-01T00:00Z,1\n2018-01-01T00:10Z\n", "two columns", "e.csv");
  expect("t,h\n", "header", "f.csv");
  expect("x", "unknown tide-gauge format", "g.txt");
  {
    std::ofstream(dir / "ok.csv") << "time,level [m]\n2018-01-01T00:00:00Z,1.0\n"
                                     "2018-01-01T01:00:00Z,2.0\n";
  }
  const GaugeRecord c = read_gauge((dir / "ok.csv").string());
  ASSERT_EQ(c.times.size(), 2u);
  EXPECT_DOUBLE_EQ(c.times[1] - c.times[0], 3600.0);
  fs::remove_all(dir);
}

TEST(EnvMesh, EnvironmentFromMeshAndGauge) {
  Particulars p;
  p.lpp = 300;
  p.beam = 50;
  p.draft = 12;
  const std::string dir = data("western_scheldt");
  const auto sec = io::parse_xml(R"(<environment>
      <bathymetry type="mesh" file="westerscheldt_net.nc">
        <coeff name="origin_lat" unit="deg" value="51.4439"/>
        <coeff name="origin_lon" unit="deg" value="3.5976"/>
      </bathymetry>
      <water_level type="gauge" file="vlissingen_waterlevel_2018q1.noos"/>
    </environment>)");
  // Without a start time: a named error.
  EXPECT_THROW(make_environment(sec, dir, p), InputError);
  EnvironmentSpec spec = read_environment(sec, dir);
  spec.start_time = parse_utc("2018-01-03T12:00:00Z");
  spec.water_level_offset = -0.5;
  const auto env = make_environment(spec, p);
  const auto* ce = dynamic_cast<const ConfinedEnvironment*>(env.get());
  ASSERT_NE(ce, nullptr);
  const auto* mb = dynamic_cast<const MeshBathymetry*>(ce->depth.get());
  ASSERT_NE(mb, nullptr);
  const double x = mb->data().mesh->x()[1], y = mb->data().mesh->y()[1];
  Vec6 eta = Vec6::Zero(), nu = Vec6::Zero();
  eta[0] = x;
  eta[1] = y;
  eta[5] = 0.3;
  const EnvironmentSample s = env->sample(0.0, eta, nu, p);
  EXPECT_NEAR(s.depth, 17.3113660257956 + 2.08 - 0.5, 1e-9);  // bed + gauge level + offset
  EXPECT_NEAR(s.water_level, 2.08 - 0.5, 1e-12);
  eta[0] = 1e7;
  EXPECT_TRUE(env->sample(0.0, eta, nu, p).outside_domain);
  // A misspelt option is an error with a suggestion, not a silent default.
  try {
    read_environment(io::parse_xml(R"(<environment>
      <bathymetry type="mesh" file="westerscheldt_net.nc">
        <coeff name="orgin_lat" unit="deg" value="51.4439"/>
      </bathymetry></environment>)"),
                     dir);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("origin_lat"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_environment(io::parse_xml(R"(<environment>
      <bathymetry type="mesh" file="westerscheldt_net.nc"/>
      <water_level type="gauge" file="vlissingen_waterlevel_2018q1.noos" celerty="15"/>
      </environment>)"),
                                dir),
               InputError);
  // A lag needs its distance rule: a channel axis, or lag="straight" said explicitly.
  try {
    read_environment(io::parse_xml(R"(<environment>
      <water_level type="gauge" file="vlissingen_waterlevel_2018q1.noos">
        <coeff name="celerity" unit="m/s" value="15"/></water_level></environment>)"),
                     dir);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("channel_axis"), std::string::npos) << e.what();
  }
  const EnvironmentSpec st = read_environment(io::parse_xml(R"(<environment>
      <water_level type="gauge" file="vlissingen_waterlevel_2018q1.noos" lag="straight">
        <coeff name="celerity" unit="m/s" value="15"/></water_level></environment>)"),
                                              dir);
  EXPECT_EQ(st.water_level_field->lag_rule, "straight");
  const EnvironmentSpec ax = read_environment(io::parse_xml(R"(<environment>
      <water_level type="gauge" file="vlissingen_waterlevel_2018q1.noos">
        <coeff name="celerity" unit="m/s" value="15"/>
        <table name="channel_axis"><col name="x" unit="m"/><col name="y" unit="m"/>
          <row>0; 0</row><row>6000; 0</row><row>6000; 8000</row></table>
      </water_level></environment>)"),
                                              dir);
  EXPECT_EQ(ax.water_level_field->axis_x.size(), 3u);
}

TEST(EnvMesh, DflowfmMapFileWithMixedCellsAndFaceData) {
  // A small D-Flow FM map file (UGRID-1.0 names mesh2d_*, start_index 1, a quad and a triangle
  // with _FillValue padding, water level and velocities at the faces) made with ncgen.
  const fs::path dir = fs::temp_directory_path() / "ftsim_dflow_map";
  fs::create_directories(dir);
  std::ofstream(dir / "map.cdl") << R"(netcdf map {
dimensions:
  nmesh2d_node = 5 ; nmesh2d_face = 2 ; max_nmesh2d_face_nodes = 4 ; time = 2 ;
variables:
  int mesh2d ;
    mesh2d:cf_role = "mesh_topology" ; mesh2d:topology_dimension = 2 ;
    mesh2d:node_coordinates = "mesh2d_node_x mesh2d_node_y" ;
    mesh2d:face_node_connectivity = "mesh2d_face_nodes" ;
  int projected_coordinate_system ; projected_coordinate_system:epsg = 28992 ;
  double mesh2d_node_x(nmesh2d_node) ; mesh2d_node_x:grid_mapping = "projected_coordinate_system" ;
  double mesh2d_node_y(nmesh2d_node) ;
  int mesh2d_face_nodes(nmesh2d_face, max_nmesh2d_face_nodes) ;
    mesh2d_face_nodes:_FillValue = -999 ; mesh2d_face_nodes:start_index = 1 ;
  double mesh2d_node_z(nmesh2d_node) ; mesh2d_node_z:positive = "up" ; mesh2d_node_z:location = "node" ;
  double time(time) ; time:units = "seconds since 2018-01-03 00:00:00" ;
  double mesh2d_s1(time, nmesh2d_face) ; mesh2d_s1:location = "face" ;
  double mesh2d_ucx(time, nmesh2d_face) ; mesh2d_ucx:location = "face" ;
  double mesh2d_ucy(time, nmesh2d_face) ; mesh2d_ucy:location = "face" ;
data:
  mesh2d_node_x = 155000, 155100, 155100, 155000, 155200 ;
  mesh2d_node_y = 463000, 463000, 463100, 463100, 463050 ;
  mesh2d_face_nodes = 1, 2, 3, 4,  2, 5, 3, _ ;
  mesh2d_node_z = -10, -12, -12, -10, -14 ;
  time = 0, 3600 ;
  mesh2d_s1 = 1, 1,  2, 3 ;
  mesh2d_ucx = 0.5, 0.5,  1, 1 ;
  mesh2d_ucy = 0, 0,  -1, -1 ;
}
)";
  const std::string nc = (dir / "map.nc").string();
  ASSERT_EQ(std::system(("ncgen -o " + nc + " " + (dir / "map.cdl").string()).c_str()), 0);
  const auto d = load_mesh(nc, MeshReadOptions{});
  EXPECT_EQ(d->format, "ugrid");
  EXPECT_EQ(d->crs, "EPSG:28992");
  EXPECT_EQ(d->mesh->cells(), 2u);
  EXPECT_EQ(d->mesh->triangles(), 3u);  // quad -> 2, triangle -> 1
  const double t0 = parse_utc("2018-01-03T00:00:00Z");
  ASSERT_EQ(d->times.size(), 2u);
  EXPECT_DOUBLE_EQ(d->times[0], t0);
  const auto& x = d->mesh->x();
  const auto& y = d->mesh->y();
  const MeshWaterLevel wl(d);
  // Face levels (location = "face") are the cells' values, constant over each cell (not moved
  // to the nodes): the quad 2, the triangle 3 at the second frame; linear in time between.
  EXPECT_TRUE(d->level_on_faces);
  EXPECT_TRUE(d->current_on_faces);
  EXPECT_FALSE(d->bed_on_faces);
  const double xq = 0.25 * (x[0] + x[1] + x[2] + x[3]), yq = 0.25 * (y[0] + y[1] + y[2] + y[3]);
  const double xt = (x[1] + x[4] + x[2]) / 3, yt = (y[1] + y[4] + y[2]) / 3;
  EXPECT_NEAR(wl.at(t0 + 3600, x[0], y[0]).level, 2.0, 1e-9);
  EXPECT_NEAR(wl.at(t0 + 3600, xq, yq).level, 2.0, 1e-9);
  EXPECT_NEAR(wl.at(t0 + 3600, xt, yt).level, 3.0, 1e-9);
  EXPECT_NEAR(wl.at(t0 + 3600, x[4], y[4]).level, 3.0, 1e-9);
  EXPECT_NEAR(wl.at(t0 + 1800, x[4], y[4]).level, 2.0, 1e-9);
  const MeshBathymetry b(d);
  EXPECT_NEAR(b.bed(x[4], y[4]).depth, 14.0, 1e-9);  // mesh2d_node_z positive up
  // A linear bed on the quad (-10 at x = 155000 to -12 at 155100, RD x east): halfway 11 m.
  const double xm = 0.5 * (x[0] + x[2]), ym = 0.5 * (y[0] + y[2]);
  EXPECT_NEAR(b.bed(xm, ym).depth, 11.0, 1e-3);
  const CurrentQuery q = MeshCurrent(d, t0).at(3600, x[0], y[0]);
  EXPECT_NEAR(q.velocity[1], 1.0, 1e-12);   // ucx = east
  EXPECT_NEAR(q.velocity[0], -1.0, 1e-12);  // ucy = north
  fs::remove_all(dir);
}

namespace {
// The forward bilinear (isoparametric) map of a quad p0..p3 at (xi, eta): the closed form the
// inverse map in TriMesh must undo.
std::array<double, 4> shape4(double xi, double eta) {
  return {(1 - xi) * (1 - eta), xi * (1 - eta), xi * eta, (1 - xi) * eta};
}
}  // namespace

TEST(EnvMesh, QuadsAreBilinearThroughTheInverseIsoparametricMap) {
  // A general convex quad (no two sides parallel).
  const std::vector<double> x = {0, 3, 40, 30}, y = {0, 50, 47, 5};  // north, east
  const TriMesh m(x, y, {0, 1, 2, 3}, {0, 4}, {"quad", 0, ""});
  // Node values and the bilinear field they define.
  const std::vector<double> f = {1.0, -4.0, 7.5, 2.0};
  const std::vector<std::int32_t> cn = m.cell_nodes(0);  // oriented anticlockwise
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 500; ++k) {
    const double xi = u(rng), eta = u(rng);
    const auto nw = shape4(xi, eta);
    double px = 0, py = 0, fv = 0;
    for (std::size_t i = 0; i < 4; ++i) {
      const auto n = static_cast<std::size_t>(cn[i]);
      px += nw[i] * x[n];
      py += nw[i] * y[n];
      fv += nw[i] * f[n];
    }
    const MeshHit h = m.locate(px, py);
    ASSERT_TRUE(h.inside);
    EXPECT_EQ(h.rule, CellRule::bilinear);
    ASSERT_EQ(h.count, 4);
    EXPECT_NEAR(h.interpolate(f.data()), fv, 1e-10);
    // The gradient against central differences of the interpolant.
    double gx, gy;
    h.gradient(f.data(), gx, gy);
    const double d = 1e-5;
    if (xi > 0.01 && xi < 0.99 && eta > 0.01 && eta < 0.99) {
      const double fx = (m.locate(px + d, py).interpolate(f.data()) -
                         m.locate(px - d, py).interpolate(f.data())) /
                        (2 * d);
      const double fy = (m.locate(px, py + d).interpolate(f.data()) -
                         m.locate(px, py - d).interpolate(f.data())) /
                        (2 * d);
      EXPECT_NEAR(gx, fx, 1e-6);
      EXPECT_NEAR(gy, fy, 1e-6);
    }
  }
  // No arbitrary diagonal: the same quad listed from another node interpolates identically
  // (a split into two triangles would change the value by the diagonal taken).
  const TriMesh m2(x, y, {2, 3, 0, 1}, {0, 4}, {"quad", 0, ""});
  for (int k = 0; k < 200; ++k) {
    const auto nw = shape4(u(rng), u(rng));
    double px = 0, py = 0;
    for (std::size_t i = 0; i < 4; ++i) {
      px += nw[i] * x[static_cast<std::size_t>(cn[i])];
      py += nw[i] * y[static_cast<std::size_t>(cn[i])];
    }
    EXPECT_NEAR(m.locate(px, py).interpolate(f.data()), m2.locate(px, py).interpolate(f.data()),
                1e-10);
  }
  // At the quad's parametric centre: the mean of the four node values (a split by a diagonal
  // gives the mean of that diagonal's two nodes instead).
  double cx = 0, cy = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    cx += 0.25 * x[static_cast<std::size_t>(cn[i])];
    cy += 0.25 * y[static_cast<std::size_t>(cn[i])];
  }
  EXPECT_NEAR(m.locate(cx, cy).interpolate(f.data()), 0.25 * (1.0 - 4.0 + 7.5 + 2.0), 1e-10);
}

TEST(EnvMesh, PolygonsUseTheFanFromTheVertexMeanAndNonConvexQuadsTheirReflexSplit) {
  // A convex hexagon: linear fields exact, the vertex mean gets the mean of the node values, an
  // edge point only its edge's two nodes.
  std::vector<double> x, y;
  for (int i = 0; i < 6; ++i) {
    const double a = 2 * M_PI * i / 6 + 0.1 * (i % 2);
    x.push_back(10 * std::cos(a));
    y.push_back(8 * std::sin(a));
  }
  const TriMesh m(x, y, {0, 1, 2, 3, 4, 5}, {0, 6}, {"hex", 0, ""});
  std::vector<double> lin(6), g(6);
  for (std::size_t i = 0; i < 6; ++i) {
    lin[i] = 2 + 0.3 * x[i] - 0.7 * y[i];
    g[i] = static_cast<double>(i * i);
  }
  double mx = 0, my = 0, mg = 0;
  for (std::size_t i = 0; i < 6; ++i) {
    mx += x[i] / 6;
    my += y[i] / 6;
    mg += g[i] / 6;
  }
  const MeshHit hc = m.locate(mx, my);
  EXPECT_EQ(hc.rule, CellRule::centre_fan);
  EXPECT_NEAR(hc.interpolate(g.data()), mg, 1e-12);
  EXPECT_NEAR(hc.interpolate(lin.data()), 2 + 0.3 * mx - 0.7 * my, 1e-12);
  const double ex = 0.3 * x[1] + 0.7 * x[2], ey = 0.3 * y[1] + 0.7 * y[2];
  EXPECT_NEAR(m.locate(ex, ey).interpolate(g.data()), 0.3 * g[1] + 0.7 * g[2], 1e-9);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-9, 9);
  for (int k = 0; k < 300; ++k) {
    const double px = u(rng), py = u(rng);
    const MeshHit h = m.locate(px, py);
    if (!h.inside) continue;
    EXPECT_NEAR(h.interpolate(lin.data()), 2 + 0.3 * px - 0.7 * py, 1e-10);
  }
  // A non-convex quad (a dart, reflex node 3): the split at node 3 is the only one inside it.
  const std::vector<double> qx = {0, 10, 0, 3}, qy = {0, 5, 10, 5};
  const TriMesh q(qx, qy, {0, 1, 2, 3}, {0, 4}, {"dart", 0, ""});
  const std::vector<double> qf = {0, 10, 0, 3};  // = x: linear, reproduced
  const MeshHit hq = q.locate(5, 4);
  ASSERT_TRUE(hq.inside);
  EXPECT_EQ(hq.rule, CellRule::split_quad);
  EXPECT_NEAR(hq.interpolate(qf.data()), 5.0, 1e-12);
  EXPECT_FALSE(q.locate(1, 5).inside);  // the notch is outside
}

TEST(EnvMesh, BedLevelTypesOfDflowfm) {
  // A 2-cell D-Flow FM network (a quad and a triangle), bed levels at the nodes; BedlevType 3,
  // 4, 5 make tiles of the mean / lowest / highest node level, 6 interpolates, 1 needs faces.
  const fs::path dir = fs::temp_directory_path() / "ftsim_bedlevtype";
  fs::create_directories(dir);
  std::ofstream(dir / "net.cdl") << R"(netcdf net {
dimensions: nNetNode = 5 ; nNetElem = 2 ; nNetElemMaxNode = 4 ;
variables:
  int projected_coordinate_system ; projected_coordinate_system:epsg = 28992 ;
  double NetNode_x(nNetNode) ; double NetNode_y(nNetNode) ;
  double NetNode_z(nNetNode) ; NetNode_z:positive = "up" ;
  int NetElemNode(nNetElem, nNetElemMaxNode) ; NetElemNode:_FillValue = -2147483647 ;
data:
  NetNode_x = 155000, 155100, 155100, 155000, 155200 ;
  NetNode_y = 463000, 463000, 463100, 463100, 463050 ;
  NetNode_z = -10, -12, -16, -10, -14 ;
  NetElemNode = 1, 2, 3, 4,  2, 5, 3, _ ;
}
)";
  const std::string nc = (dir / "net.nc").string();
  ASSERT_EQ(std::system(("ncgen -o " + nc + " " + (dir / "net.cdl").string()).c_str()), 0);
  auto bed_at_quad = [&](int type, double xi, double eta) {
    MeshReadOptions o;
    o.bedlevtype = type;
    const auto d = load_mesh(nc, o);
    const auto cn = d->mesh->cell_nodes(0);
    const auto nw = shape4(xi, eta);
    double px = 0, py = 0;
    for (std::size_t i = 0; i < 4; ++i) {
      px += nw[i] * d->mesh->x()[static_cast<std::size_t>(cn[i])];
      py += nw[i] * d->mesh->y()[static_cast<std::size_t>(cn[i])];
    }
    return MeshBathymetry(d).bed(px, py).depth;
  };
  EXPECT_NEAR(bed_at_quad(3, 0.2, 0.7), (10 + 12 + 16 + 10) / 4.0, 1e-9);
  EXPECT_NEAR(bed_at_quad(3, 0.9, 0.1), (10 + 12 + 16 + 10) / 4.0, 1e-9);
  EXPECT_NEAR(bed_at_quad(4, 0.2, 0.7), 16.0, 1e-9);  // the lowest level = the deepest
  EXPECT_NEAR(bed_at_quad(5, 0.2, 0.7), 10.0, 1e-9);
  // 6 and the default: bilinear in the quad; at its centre the mean of the four nodes.
  EXPECT_NEAR(bed_at_quad(6, 0.5, 0.5), 12.0, 1e-6);
  EXPECT_NEAR(bed_at_quad(0, 0.5, 0.5), 12.0, 1e-6);
  MeshReadOptions one;
  one.bedlevtype = 1;
  try {
    load_mesh(nc, one);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cell centres"), std::string::npos) << e.what();
  }
  one.bedlevtype = 2;
  EXPECT_THROW(load_mesh(nc, one), InputError);
  fs::remove_all(dir);
}
