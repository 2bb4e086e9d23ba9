#include "ftsim/environment/environment_loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "ftsim/core/datetime.hpp"
#include "ftsim/core/text.hpp"
#include "ftsim/environment/confined_environment.hpp"
#include "ftsim/environment/environment_checks.hpp"
#include "ftsim/environment/mesh_fields.hpp"
#include "ftsim/environment/tide_gauge.hpp"
#include "ftsim/io/csv.hpp"

namespace ftsim {

namespace {

using text::resolve;

std::string kind(const io::XmlSection& s) {
  if (auto t = s.attribute("type")) return *t;
  if (s.has("type")) return s.string("type");
  throw InputError(s.where(), "<" + s.tag + "> needs a type");
}

/// A file name given as file="..." attribute or as a coeff.
std::optional<std::string> file_field(const io::XmlSection& s, const std::string& name) {
  if (auto a = s.attribute(name)) return *a;
  if (s.has(name)) return s.string(name);
  return std::nullopt;
}

TimeSeries read_series(const io::XmlSection& s, const std::string& table,
                       const std::vector<std::pair<std::string, std::string>>& cols) {
  const io::XmlTable* tp = s.find_table(table);
  if (!tp && s.tables.size() == 1) tp = &s.tables.front();
  if (!tp) throw InputError(s.where(), "<" + s.tag + "> needs a table with columns time, ...");
  const io::XmlTable& t = *tp;
  t.used = true;
  const std::vector<double> time = t.column("time", "s");
  std::vector<std::vector<double>> values(time.size());
  for (const auto& [name, unit] : cols) {
    const std::vector<double> c = t.column(name, unit);
    for (std::size_t k = 0; k < c.size(); ++k) values[k].push_back(c[k]);
  }
  return TimeSeries(time, values, t.where());
}

/// A string given as an attribute or as a coeff (attribute first), or `fallback`.
std::string text_field(const io::XmlSection& s, const std::string& name,
                       const std::string& fallback = "") {
  if (auto a = s.attribute(name)) return *a;
  return s.string_or(name, fallback);
}

/// origin_lat + origin_lon (both or neither): the local frame's origin (degrees).
std::optional<GeoPoint> frame_origin_field(const io::XmlSection& s) {
  const bool has_lat = s.has("origin_lat"), has_lon = s.has("origin_lon");
  if (has_lat != has_lon)
    throw InputError(s.where(), "give both origin_lat and origin_lon (the local frame's origin)");
  if (!has_lat) return std::nullopt;
  return GeoPoint{s.real("origin_lat", "rad", "deg") * 180.0 / std::numbers::pi,
                  s.real("origin_lon", "rad", "deg") * 180.0 / std::numbers::pi};
}

/// values = "depth" (default) or "elevation": whether the file's values are elevations.
bool elevation_field(const io::XmlSection& s, const std::string& values) {
  if (values != "depth" && values != "elevation")
    throw InputError(s.where(), "values must be 'depth' or 'elevation', found '" + values + "'");
  return values == "elevation";
}

/// The mesh file of a type="mesh" section and its read options (every option read, so the strict
/// check names anything else).
MeshSourceSpec read_mesh_source(const io::XmlSection& s, const std::string& base_dir) {
  const std::string file = text_field(s, "file");
  if (file.empty()) throw InputError(s.where(), "<" + s.tag + " type=\"mesh\"> needs file=");
  MeshSourceSpec m;
  m.file = resolve(base_dir, file);
  MeshReadOptions& o = m.options;
  o.format = text_field(s, "format", "auto");
  o.crs = text_field(s, "crs");
  o.origin = frame_origin_field(s);
  o.bed_variable = text_field(s, "bed_variable");
  o.bed_positive = text_field(s, "bed_positive");
  o.level_variable = text_field(s, "level_variable");
  o.total_depth_variable = text_field(s, "total_depth_variable");
  o.u_variable = text_field(s, "u_variable");
  o.v_variable = text_field(s, "v_variable");
  o.speed_variable = text_field(s, "speed_variable");
  o.direction_variable = text_field(s, "direction_variable");
  o.direction_convention = text_field(s, "direction_convention");
  if (!o.direction_convention.empty() && o.direction_convention != "to" &&
      o.direction_convention != "from")
    throw InputError(s.where(),
                     "direction_convention='" + o.direction_convention + "' (known: to, from)");
  if (s.has("bedlevtype")) {
    const double b = s.real("bedlevtype");
    if (b != std::round(b))
      throw InputError(s.where(*s.find("bedlevtype")), "bedlevtype is an integer");
    o.bedlevtype = static_cast<int>(b);
  }
  if (const std::string rd = text_field(s, "reference_date"); !rd.empty())
    o.reference_time = parse_utc(rd, s.where());
  return m;
}

/// <water_level type="mesh|gauge">.
WaterLevelFieldSpec read_level_field(const io::XmlSection& s, const std::string& base_dir,
                                     const std::string& type) {
  WaterLevelFieldSpec w;
  w.type = type;
  w.where = s.where();
  if (type == "mesh") {
    w.mesh = read_mesh_source(s, base_dir);
    return w;
  }
  const std::string file = text_field(s, "file");
  if (file.empty()) throw InputError(s.where(), "<water_level type=\"gauge\"> needs file=");
  w.file = resolve(base_dir, file);
  w.celerity = s.real_or("celerity", 0.0, "m/s");
  w.max_gap = s.real_or("max_gap", 3600.0, "s", "s");
  if (!(w.celerity >= 0)) throw InputError(s.where(), "celerity must be >= 0 m/s (0 = no lag)");
  if (!(w.max_gap > 0)) throw InputError(s.where(), "max_gap must be positive");
  if (s.has("gauge_lat") != s.has("gauge_lon"))
    throw InputError(s.where(), "give both gauge_lat and gauge_lon");
  if (s.has("gauge_lat"))
    w.gauge_position = GeoPoint{s.real("gauge_lat", "rad", "deg") * 180.0 / std::numbers::pi,
                                s.real("gauge_lon", "rad", "deg") * 180.0 / std::numbers::pi};
  // The lag's distance: along a channel axis (a table channel_axis x, y or a CSV file with
  // columns "x [m]", "y [m]", e.g. the track), or the straight line when lag="straight".
  w.lag_rule = text_field(s, "lag", "channel");
  if (w.lag_rule != "channel" && w.lag_rule != "straight")
    throw InputError(s.where(), "lag='" + w.lag_rule + "' (known: channel, straight)");
  const io::XmlTable* axis = s.find_table("channel_axis");
  const std::string axis_file = text_field(s, "channel_axis");
  if (axis && !axis_file.empty())
    throw InputError(s.where(), "give the channel axis as a table or as a file, not both");
  if (axis) {
    axis->used = true;
    w.axis_x = axis->column("x", "m");
    w.axis_y = axis->column("y", "m");
    w.axis_source = "table channel_axis (" + s.where().file + ")";
  } else if (!axis_file.empty()) {
    const io::CsvTable t = io::read_csv(resolve(base_dir, axis_file));
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      w.axis_x.push_back(t.number(r, "x [m]"));
      w.axis_y.push_back(t.number(r, "y [m]"));
    }
    w.axis_source = axis_file;
  }
  if (w.celerity > 0 && w.lag_rule == "channel" && w.axis_x.empty())
    throw InputError(s.where(),
                     "a tidal lag (celerity > 0) is measured along the channel: give "
                     "channel_axis (a CSV file with columns x [m], y [m], e.g. the track, or a "
                     "table), or lag=\"straight\" for the straight line to the gauge");
  if (w.lag_rule == "straight" && !w.axis_x.empty())
    throw InputError(s.where(), "lag=\"straight\" and a channel_axis: give one of them");
  return w;
}

void read_canal(const io::XmlSection& s, CanalSectionSpec& c) {
  const io::XmlTable& cl = s.require_table("centreline");
  c.x = cl.column("x", "m");
  c.y = cl.column("y", "m");
  if (const io::XmlTable* pr = s.find_table("profile")) {
    c.profile_e = pr->column("offset", "m");
    c.profile_bed = pr->column("depth", "m");
  } else {
    c.bottom_width = s.real("bottom_width", "m");
    c.depth = s.real("depth", "m");
    const double slope = s.real_or("slope", -1.0);
    c.slope_port = s.has("slope_port") ? s.real("slope_port") : slope;
    c.slope_starboard = s.has("slope_starboard") ? s.real("slope_starboard") : slope;
    if (!s.has("slope") && !(s.has("slope_port") && s.has("slope_starboard")))
      throw InputError(s.where(),
                       "canal section needs 'slope' (or 'slope_port' and 'slope_starboard')");
  }
}

BathymetrySpec read_bathymetry(const io::XmlSection& sec, const std::string& base_dir) {
  BathymetrySpec b;
  b.type = kind(sec);
  b.where = sec.where();
  if (b.type == "mesh") {
    b.mesh = read_mesh_source(sec, base_dir);
  } else if (b.type == "grid") {
    const auto file = file_field(sec, "file");
    if (!file) throw InputError(sec.where(), "grid bathymetry needs file=");
    b.file = resolve(base_dir, *file);
    b.grid.origin_north = sec.real_or("origin_north", 0.0, "m");
    b.grid.origin_east = sec.real_or("origin_east", 0.0, "m");
    b.grid.elevation = elevation_field(sec, sec.string_or("values", "depth"));
  } else if (b.type == "raster") {
    const auto file = file_field(sec, "file");
    if (!file) throw InputError(sec.where(), "raster bathymetry needs file=");
    b.file = resolve(base_dir, *file);
    RasterReadOptions& o = b.raster;
    o.crs = text_field(sec, "crs");
    if (sec.has("band")) {
      const double band = sec.real("band");
      if (band != std::round(band) || band < 1 || band > 1e6)
        throw InputError(sec.where(*sec.find("band")), "band is a positive integer (1 = first)");
      o.band = static_cast<int>(band);
    }
    o.origin = frame_origin_field(sec);
    if (o.crs == "local") {
      o.origin_north = sec.real_or("origin_north", 0.0, "m");
      o.origin_east = sec.real_or("origin_east", 0.0, "m");
      if (o.origin)
        throw InputError(sec.where(),
                         "crs=\"local\" takes origin_north / origin_east, not "
                         "origin_lat / origin_lon");
    }
    o.elevation = elevation_field(sec, text_field(sec, "values", "depth"));
  } else if (b.type == "points") {
    const auto file = file_field(sec, "file");
    if (!file) throw InputError(sec.where(), "points bathymetry needs file=");
    b.file = resolve(base_dir, *file);
    b.cellsize = sec.real("cellsize", "m");
    b.radius = sec.real_or("radius", 3.0 * b.cellsize, "m");
  } else if (b.type == "canal") {
    if (const auto f = sec.attribute("file")) {
      // The canal section lives in its own file (bathymetry/*.xml): read and check it whole.
      if (!sec.coeffs.empty() || !sec.tables.empty() || !sec.sections.empty())
        throw InputError(sec.where(), "<bathymetry file=...> has content of its own");
      const std::string path = resolve(base_dir, *f);
      const io::XmlSection file = io::load_xml(path);
      io::expect_root(file, {"canal_section", "bathymetry"});
      if (const std::string t = file.attribute("type").value_or(file.string_or("type", "canal"));
          t != "canal")
        throw InputError(file.where(), "bathymetry file of type '" + t + "', expected canal");
      file.attribute("name");
      read_canal(file, b.canal);
      io::check_consumed(file);
      b.where = file.where();
    } else {
      read_canal(sec, b.canal);
    }
  } else {
    throw InputError(sec.where(), "unknown bathymetry type '" + b.type +
                                      "' (known: grid, raster, points, canal, mesh)");
  }
  return b;
}

CurrentSpec read_current(const io::XmlSection& s, const std::string& base_dir) {
  CurrentSpec c;
  c.type = kind(s);
  c.where = s.where();
  if (c.type == "mesh") {
    c.mesh = read_mesh_source(s, base_dir);
    // The current's vertical rule (issue 23): over the ship's draft unless the file says.
    c.mesh.options.current_depth = text_field(s, "current_depth", "draft");
    check_current_depth(c.mesh.options.current_depth, s.where());
  } else if (c.type == "uniform") {
    c.speed = s.real("speed", "m/s");
    c.direction_to = s.real("direction_to", "rad", "deg");
  } else if (c.type == "series") {
    // time, speed, direction_to (flowing towards) -> north/east components.
    const io::XmlTable& t = s.require_table("current");
    const auto time = t.column("time", "s");
    const auto speed = t.column("speed", "m/s");
    const auto dir = t.column("direction_to", "rad", "deg");
    std::vector<std::vector<double>> v;
    for (std::size_t k = 0; k < time.size(); ++k)
      v.push_back({speed[k] * std::cos(dir[k]), speed[k] * std::sin(dir[k])});
    c.series = TimeSeries(time, v, t.where());
  } else if (c.type == "grid") {
    c.grid.origin_north = s.real_or("origin_north", 0.0, "m");
    c.grid.origin_east = s.real_or("origin_east", 0.0, "m");
    c.north_file = resolve(base_dir, s.string("north_file"));
    c.east_file = resolve(base_dir, s.string("east_file"));
    if (s.find_table("factor")) c.factor = read_series(s, "factor", {{"factor", "-"}});
  } else {
    throw InputError(s.where(),
                     "unknown current type '" + c.type + "' (known: uniform, series, grid, mesh)");
  }
  if (c.type == "uniform" && !(c.speed >= 0))
    throw InputError(s.where(), "current speed must be >= 0");
  return c;
}

std::shared_ptr<const DepthField> make_depth_field(const BathymetrySpec& b, EnvironmentData& data) {
  if (b.type == "mesh")
    return std::make_shared<MeshBathymetry>(data.mesh(b.mesh.file, b.mesh.options));
  if (b.type == "grid") return data.esri_grid(b.file, b.grid);
  if (b.type == "raster") return data.raster(b.file, b.raster, b.where);
  if (b.type == "points") return data.xyz_points(b.file, b.cellsize, b.radius);
  return std::make_shared<CanalSection>(b.canal, b.where);
}

std::unique_ptr<CurrentField> make_current(const CurrentSpec& c, std::optional<double> start,
                                           double draft, EnvironmentData& data) {
  if (c.type == "mesh") {
    if (!start)
      throw InputError(c.where, "a mesh current needs the run's start time (start_time, UTC)");
    MeshReadOptions o = c.mesh.options;
    if (o.current_depth == "draft") o.draft = draft;  // the ship's static draft T
    return std::make_unique<MeshCurrent>(data.mesh(c.mesh.file, o), *start);
  }
  if (c.type == "uniform") return std::make_unique<UniformCurrent>(c.speed, c.direction_to);
  if (c.type == "series") return std::make_unique<SeriesCurrent>(c.series);
  GridReadOptions o = c.grid;
  return std::make_unique<GridCurrent>(data.esri_grid(c.north_file, o),
                                       data.esri_grid(c.east_file, o),
                                       c.factor.value_or(TimeSeries{}));
}

}  // namespace

void EnvironmentSpec::set_uniform_depth(std::optional<double> depth_m,
                                        std::optional<double> ukc_pct, const std::string& what) {
  if (!depth_m && !ukc_pct) return;
  if (depth_m && ukc_pct) throw InputError(what + ": give either a water depth or a UKC, not both");
  if (depth_m && !(std::isfinite(*depth_m) && *depth_m > 0))
    throw InputError(what + ": water depth must be a positive finite number");
  if (ukc_pct && !(std::isfinite(*ukc_pct) && *ukc_pct > 0))
    throw InputError(what + ": UKC must be a positive finite number (percent of the draft)");
  if (bathymetry)
    throw InputError(bathymetry->where,
                     what + " cannot apply: the environment has a <bathymetry type=\"" +
                         bathymetry->type +
                         "\"> whose depth varies along the route; a uniform depth would drop "
                         "it. Change its water_level instead (docs/environment.md)");
  depth = depth_m;
  ukc = ukc_pct ? std::optional<double>(*ukc_pct / 100.0) : std::nullopt;
}

namespace {
EnvironmentSpec read_environment_fields(const io::XmlSection& sec, const std::string& base_dir);
}  // namespace

EnvironmentSpec read_environment(const io::XmlSection& sec, const std::string& base_dir) {
  return io::reading(sec, [&] { return read_environment_fields(sec, base_dir); });
}

namespace {
EnvironmentSpec read_environment_fields(const io::XmlSection& sec, const std::string& base_dir) {
  EnvironmentSpec e;
  e.where = sec.where();
  sec.used = true;
  const io::XmlSection* bathy = sec.find_section("bathymetry");
  if (sec.has("depth") && sec.has("ukc"))
    throw InputError(sec.where(), "give either depth or ukc, not both");
  if (bathy && (sec.has("depth") || sec.has("ukc")))
    throw InputError(bathy->where(),
                     "give either a <bathymetry> or a constant depth/ukc, not both");
  if (sec.has("depth")) {
    e.depth = sec.real("depth", "m");
    if (!(*e.depth > 0)) throw InputError(sec.where(*sec.find("depth")), "depth must be positive");
  }
  if (sec.has("ukc")) {
    e.ukc = sec.real("ukc", "-", "%");
    if (!(*e.ukc > 0)) throw InputError(sec.where(*sec.find("ukc")), "ukc must be positive");
  }
  e.water_level = sec.real_or("water_level", 0.0, "m");
  if (const io::XmlSection* wl = sec.find_section("water_level")) {
    if (sec.has("water_level"))
      throw InputError(wl->where(), "water level given both as a constant and as a series");
    const std::string wtype = wl->attribute("type").value_or("series");
    if (wtype == "mesh" || wtype == "gauge")
      e.water_level_field = read_level_field(*wl, base_dir, wtype);
    else if (wtype == "series")
      e.water_level_series = read_series(*wl, "water_level", {{"level", "m"}});
    else
      throw InputError(wl->where(),
                       "unknown water_level type '" + wtype + "' (known: series, mesh, gauge)");
  }
  if (bathy) e.bathymetry = read_bathymetry(*bathy, base_dir);
  if (sec.has("rho")) {
    e.rho = sec.real("rho", "kg/m3");
    if (!(*e.rho > 0)) throw InputError(sec.where(*sec.find("rho")), "rho must be positive");
  }
  const io::XmlSection* cur = sec.find_section("current");
  if (cur && (sec.has("current_speed") || sec.has("current_direction_to")))
    throw InputError(cur->where(), "give either a <current> section or current_speed, not both");
  if (cur) {
    e.current = read_current(*cur, base_dir);
  } else if (sec.has("current_speed")) {
    // Direction the current flows TOWARDS, clockwise from north.
    CurrentSpec c;
    c.type = "uniform";
    c.speed = sec.real("current_speed", "m/s");
    c.direction_to = sec.real_or("current_direction_to", 0.0, "rad", "deg");
    c.where = sec.where(*sec.find("current_speed"));
    if (!(c.speed >= 0)) throw InputError(c.where, "current_speed must be >= 0");
    e.current = c;
  } else if (sec.has("current_direction_to")) {
    throw InputError(sec.where(*sec.find("current_direction_to")),
                     "current_direction_to without current_speed");
  }
  e.wind_speed = sec.real_or("wind_speed", 0.0, "m/s");
  e.wind_from = sec.real_or("wind_from", 0.0, "rad", "deg");  // COMING FROM
  if (!(e.wind_speed >= 0)) throw InputError(sec.where(), "wind_speed must be >= 0");
  io::check_consumed(sec);
  return e;
}
}  // namespace

namespace {
/// Plausibility of the current and the wind (docs/bad_inputs.md, "Plausibility at load"): the
/// strongest tidal races run at ~8 m/s (Saltstraumen, Seymour Narrows), hurricane-force wind
/// starts at 33 m/s and the strongest gusts measured reach ~110 m/s; the hull tables hold the
/// forces of water passing a ship at manoeuvring speeds, the windage tables those of a ship in
/// wind, not in a tornado. Froude-scaled for a model-scale ship file.
constexpr double kMaxCurrentFullScale = 8.0;  // m/s
constexpr double kMaxWindFullScale = 70.0;    // m/s
void check_current_and_wind(const EnvironmentSpec& spec, const Particulars& ship) {
  const double f = 1.0 / std::sqrt(ship.scale > 0 ? ship.scale : 1.0);
  auto limit_text = [&](double full) {
    char b[96];
    std::snprintf(b, sizeof b, "%.3g m/s (%.3g m/s at full scale, scale 1/%.4g)", full * f, full,
                  ship.scale);
    return std::string(b);
  };
  if (spec.current) {
    double top = 0;
    const CurrentSpec& c = *spec.current;
    if (c.type == "uniform") top = c.speed;
    if (c.type == "series")
      for (const double t : c.series.times())
        top = std::max(top, std::hypot(c.series.value(t, 0), c.series.value(t, 1)));
    if (!(top <= kMaxCurrentFullScale * f))
      throw InputError(c.where, "current speed " + std::to_string(top) +
                                    " m/s is beyond any waterway's (at most " +
                                    limit_text(kMaxCurrentFullScale) +
                                    "): check the value and its unit (m/s, kn)");
  }
  if (!(spec.wind_speed <= kMaxWindFullScale * f))
    throw InputError(spec.where, "wind_speed " + std::to_string(spec.wind_speed) +
                                     " m/s is beyond any manoeuvring condition (at most " +
                                     limit_text(kMaxWindFullScale) +
                                     "): check the value and its unit (m/s, kn)");
}
}  // namespace

void check_environment_for_ship(const EnvironmentSpec& spec, const ShipModel& ship) {
  check_current_and_wind(spec, ship.particulars);  // (a wind beyond any is named as such first)
  if (spec.wind_speed > 0 && !ship.find_component("wind"))
    throw InputError(spec.where,
                     "wind_speed " + std::to_string(spec.wind_speed) + " m/s, but the ship '" +
                         ship.particulars.name +
                         "' has no wind component: the wind would have no effect; add a "
                         "<component type=\"wind\"> (windage tables, docs/environment.md) to "
                         "the ship or drop wind_speed");
}

std::unique_ptr<Environment> make_environment(const EnvironmentSpec& spec,
                                              const Particulars& ship) {
  FileEnvironmentData files;
  return make_environment(spec, ship, files);
}

std::unique_ptr<Environment> make_environment(const EnvironmentSpec& spec, const Particulars& ship,
                                              EnvironmentData& data) {
  check_current_and_wind(spec, ship);
  auto env = std::make_unique<ConfinedEnvironment>();
  env->water_level = spec.water_level;
  if (spec.water_level_series) env->water_level_series = *spec.water_level_series;
  if (spec.bathymetry) {
    env->depth = make_depth_field(*spec.bathymetry, data);
  } else {
    double depth = std::numeric_limits<double>::infinity();
    if (spec.depth) depth = *spec.depth;
    if (spec.ukc) depth = ship.draft * (1.0 + *spec.ukc);
    if (!(depth + env->water_level > ship.draft))
      throw InputError(spec.where, "water depth " + std::to_string(depth) +
                                       " m is not more than the draft " +
                                       std::to_string(ship.draft) + " m");
    env->depth = std::make_shared<ConstantDepth>(depth);
  }
  env->rho = spec.rho.value_or(ship.rho);
  if (spec.current) env->current = make_current(*spec.current, spec.start_time, ship.draft, data);
  env->level_offset = spec.water_level_offset;
  if (!std::isfinite(spec.water_level_offset))
    throw InputError(spec.where, "water level offset must be finite");
  if (const auto& wf = spec.water_level_field) {
    if (!spec.start_time)
      throw InputError(
          wf->where, "a " + wf->type + " water level needs the run's start time (start_time, UTC)");
    env->epoch = *spec.start_time;
    if (wf->type == "mesh") {
      env->level_field =
          std::make_shared<MeshWaterLevel>(data.mesh(wf->mesh.file, wf->mesh.options));
    } else {
      GaugeRecord rec = *data.gauge(wf->file);
      double gn = 0, ge = 0;
      if (wf->celerity > 0) {
        // The gauge's position in the local frame of the bathymetry mesh.
        const std::optional<GeoPoint> pos = wf->gauge_position ? wf->gauge_position : rec.position;
        if (!pos) throw InputError(wf->where, "a lag (celerity > 0) needs the gauge position");
        const auto* mb = dynamic_cast<const MeshBathymetry*>(env->depth.get());
        if (!mb)
          throw InputError(wf->where,
                           "a lag along the route needs a <bathymetry type=\"mesh\"> "
                           "(its local frame places the gauge)");
        std::vector<double> n, e;
        mb->data().frame.to_local("EPSG:4326", {pos->lon}, {pos->lat}, n, e, wf->where);
        gn = n[0];
        ge = e[0];
      }
      ChannelAxis axis;
      if (!wf->axis_x.empty()) axis = ChannelAxis(wf->axis_x, wf->axis_y, wf->where);
      env->notes.emplace_back(
          "tidal_lag",
          wf->celerity > 0
              ? (axis.empty() ? "straight-line distance to the gauge / celerity (lag=\"straight\")"
                              : "distance along the channel axis " + wf->axis_source + " (" +
                                    std::to_string(axis.length()) + " m) / celerity")
              : "none (celerity 0)");
      env->level_field = std::make_shared<GaugeWaterLevel>(std::move(rec), gn, ge, wf->celerity,
                                                           wf->max_gap, std::move(axis));
    }
  }
  // What the summary reports about the mesh data the run uses.
  auto note_mesh = [&](const MeshData& d, const std::string& role) {
    env->notes.emplace_back(role + "_file", d.file);
    env->notes.emplace_back(role + "_crs_operation", d.crs_operation);
    if (role == "bathymetry") env->notes.emplace_back("bed_rule", d.bed_rule);
    if (role == "current") env->notes.emplace_back("current_method", d.current_method);
    for (const auto& w : d.warnings)
      if (std::find(env->warnings.begin(), env->warnings.end(), w) == env->warnings.end())
        env->warnings.push_back(w);
  };
  if (const auto* mb = dynamic_cast<const MeshBathymetry*>(env->depth.get())) {
    note_mesh(mb->data(), "bathymetry");
    if (!mb->data().crs.empty() && mb->data().crs != "local") {
      env->crs = mb->data().crs;
      env->frame_origin = mb->data().frame.origin();
    }
  }
  if (const auto* rg = dynamic_cast<const RasterGrid*>(env->depth.get())) {
    env->notes.emplace_back("bathymetry_file", rg->file());
    env->notes.emplace_back("bathymetry_raster_driver", rg->driver());
    env->notes.emplace_back("bathymetry_crs_operation", rg->crs_operation());
    env->notes.emplace_back("bathymetry_resampled_cell_m", std::to_string(rg->cell()));
    if (rg->geographic()) {
      env->crs = rg->crs();
      env->frame_origin = rg->frame().origin();
    }
  }
  if (const auto* ml = dynamic_cast<const MeshWaterLevel*>(env->level_field.get()))
    note_mesh(ml->data(), "water_level");
  if (const auto* mc = dynamic_cast<const MeshCurrent*>(env->current.get())) {
    note_mesh(mc->data(), "current");
    // Which current the trajectory's current_north / current_east columns hold (issue 23).
    const std::string& rule = spec.current->mesh.options.current_depth;
    env->notes.emplace_back("current_depth",
                            rule == "draft" ? "draft (mean over 0.." + std::to_string(ship.draft) +
                                                  " m below the free surface, the ship's draft)"
                                            : rule);
  }
  // A raster and the meshes of the same run must share the local frame (each defaults to its own
  // centre): positions would otherwise disagree by the distance between the two origins.
  if (const auto* rg = dynamic_cast<const RasterGrid*>(env->depth.get()); rg && rg->geographic()) {
    auto same_frame = [&](const MeshData& d, const std::string& role) {
      if (d.crs.empty() || d.crs == "local") return;
      const GeoPoint a = rg->frame().origin(), b = d.frame.origin();
      if (std::abs(a.lat - b.lat) > 1e-9 || std::abs(a.lon - b.lon) > 1e-9)
        throw InputError(spec.bathymetry->where,
                         "the raster's local frame (origin " + std::to_string(a.lat) + ", " +
                             std::to_string(a.lon) + ") differs from the " + role + " mesh's (" +
                             std::to_string(b.lat) + ", " + std::to_string(b.lon) +
                             "): give both the same origin_lat / origin_lon");
    };
    if (const auto* ml = dynamic_cast<const MeshWaterLevel*>(env->level_field.get()))
      same_frame(ml->data(), "water level");
    if (const auto* mc = dynamic_cast<const MeshCurrent*>(env->current.get()))
      same_frame(mc->data(), "current");
  }
  env->wind_speed = spec.wind_speed;
  env->wind_from = spec.wind_from;
  return env;
}

std::unique_ptr<Environment> make_environment(const io::XmlSection& sec,
                                              const std::string& base_dir,
                                              const Particulars& ship) {
  return make_environment(read_environment(sec, base_dir), ship);
}

std::vector<std::vector<std::pair<double, double>>> waterway_outline(const EnvironmentSpec& spec) {
  std::vector<std::vector<std::pair<double, double>>> out;
  if (!spec.bathymetry || spec.bathymetry->type != "canal") return out;
  const CanalSectionSpec& c = spec.bathymetry->canal;
  // Lateral offsets (> 0 starboard) of the bed edges and of the waterline edges.
  std::vector<double> offsets;
  if (c.profile_e.empty()) {
    const double hw = 0.5 * c.bottom_width;
    offsets = {-hw, hw, -hw - c.depth * c.slope_port, hw + c.depth * c.slope_starboard};
  } else {
    offsets = {c.profile_e.front(), c.profile_e.back()};
  }
  const std::size_t n = c.x.size();
  for (double e : offsets) {
    std::vector<std::pair<double, double>> line;
    for (std::size_t i = 0; i < n; ++i) {
      // Normal to starboard = direction rotated +90 deg (x north, y east): (-dy, dx).
      const std::size_t a = i == 0 ? 0 : i - 1, z = i + 1 < n ? i + 1 : n - 1;
      const double dx = c.x[z] - c.x[a], dy = c.y[z] - c.y[a];
      const double len = std::hypot(dx, dy);
      if (len <= 0) continue;
      line.emplace_back(c.x[i] - e * dy / len, c.y[i] + e * dx / len);
    }
    out.push_back(std::move(line));
  }
  return out;
}

}  // namespace ftsim
