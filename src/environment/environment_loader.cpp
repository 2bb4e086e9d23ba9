#include "ftsim/environment/environment_loader.hpp"

#include <cmath>
#include <filesystem>
#include <algorithm>
#include <numbers>

#include "ftsim/core/text.hpp"
#include "ftsim/environment/confined_environment.hpp"
#include "ftsim/environment/mesh_fields.hpp"
#include "ftsim/environment/tide_gauge.hpp"

namespace ftsim {

namespace {

using text::resolve;
/// The section itself, or the root of the file its file="..." attribute names.
io::XmlSection section_or_file(const io::XmlSection& s, const std::string& base_dir) {
  if (auto f = s.attribute("file")) return io::load_xml(resolve(base_dir, *f));
  return s;
}

std::string kind(const io::XmlSection& s, const std::string& fallback = "") {
  if (auto t = s.attribute("type")) return *t;
  if (s.has("type")) return s.string("type");
  if (fallback.empty()) throw InputError(s.where(), "<" + s.tag + "> needs a type");
  return fallback;
}

TimeSeries read_series(const io::XmlSection& s, const std::string& table,
                       const std::vector<std::pair<std::string, std::string>>& cols) {
  const io::XmlTable* tp = s.find_table(table);
  if (!tp && s.tables.size() == 1) tp = &s.tables.front();
  if (!tp) throw InputError(s.where(), "<" + s.tag + "> needs a table with columns time, ...");
  const io::XmlTable& t = *tp;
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

/// Edit distance, for "did you mean".
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> d(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t prev = d[0];
    d[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cur = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
      prev = cur;
    }
  }
  return d[b.size()];
}

/// Every attribute and coeff of a mesh / gauge section must be one ftsim reads (until the strict
/// readers do this for every section): a misspelt option is an error, not a silent default.
void reject_unknown(const io::XmlSection& s, const std::vector<std::string>& known) {
  auto check = [&](const std::string& name, const SourceLocation& where) {
    const std::string n = text::lower(name);
    std::string best;
    std::size_t bd = 99;
    for (const auto& k : known) {
      if (k == n) return;
      const std::size_t d = edit_distance(n, k);
      if (d < bd) {
        bd = d;
        best = k;
      }
    }
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    throw InputError(where, "unknown field '" + name + "' in <" + s.tag + ">" +
                                (bd <= 3 ? " (did you mean '" + best + "'?)" : "") +
                                " (known: " + list + ")");
  };
  for (const auto& [k, v] : s.attributes) check(k, s.where());
  for (const auto& c : s.coeffs) check(c.name, s.where(c));
  for (const auto& t : s.tables) throw InputError(t.where(), "unexpected table in <" + s.tag + ">");
  for (const auto& c : s.sections)
    throw InputError(c.where(), "unexpected section <" + c.tag + "> in <" + s.tag + ">");
}

const std::vector<std::string> kMeshFields = {
    "type",         "file",           "format",         "crs",
    "origin_lat",   "origin_lon",     "bed_variable",   "bed_positive",
    "level_variable", "total_depth_variable", "u_variable", "v_variable"};

/// The mesh a <bathymetry|current|water_level type="mesh"> section names (shared per process).
std::shared_ptr<const MeshData> read_mesh_section(const io::XmlSection& s,
                                                  const std::string& base_dir) {
  reject_unknown(s, kMeshFields);
  const std::string file = text_field(s, "file");
  if (file.empty()) throw InputError(s.where(), "<" + s.tag + " type=\"mesh\"> needs file=");
  MeshReadOptions o;
  o.format = text_field(s, "format", "auto");
  o.crs = text_field(s, "crs");
  const bool has_lat = s.has("origin_lat"), has_lon = s.has("origin_lon");
  if (has_lat != has_lon)
    throw InputError(s.where(), "give both origin_lat and origin_lon (the local frame's origin)");
  if (has_lat)
    o.origin = GeoPoint{s.real("origin_lat", "rad", "deg") * 180.0 / std::numbers::pi,
                        s.real("origin_lon", "rad", "deg") * 180.0 / std::numbers::pi};
  o.bed_variable = text_field(s, "bed_variable");
  o.bed_positive = text_field(s, "bed_positive");
  o.level_variable = text_field(s, "level_variable");
  o.total_depth_variable = text_field(s, "total_depth_variable");
  o.u_variable = text_field(s, "u_variable");
  o.v_variable = text_field(s, "v_variable");
  return load_mesh(resolve(base_dir, file), o);
}

std::unique_ptr<DepthField> read_bathymetry(const io::XmlSection& sec0,
                                            const std::string& base_dir) {
  const std::string type = kind(sec0);
  if (type == "mesh") return std::make_unique<MeshBathymetry>(read_mesh_section(sec0, base_dir));
  if (type == "grid") {
    const auto file = sec0.attribute("file");
    if (!file && !sec0.has("file")) throw InputError(sec0.where(), "grid bathymetry needs file=");
    GridReadOptions o;
    o.origin_north = sec0.real_or("origin_north", 0.0, "m");
    o.origin_east = sec0.real_or("origin_east", 0.0, "m");
    const std::string values = sec0.string_or("values", "depth");
    if (values != "depth" && values != "elevation")
      throw InputError(sec0.where(),
                       "values must be 'depth' or 'elevation', found '" + values + "'");
    o.elevation = values == "elevation";
    return load_esri_ascii(resolve(base_dir, file ? *file : sec0.string("file")), o);
  }
  if (type == "points") {
    const auto file = sec0.attribute("file");
    if (!file && !sec0.has("file")) throw InputError(sec0.where(), "points bathymetry needs file=");
    const double cell = sec0.real("cellsize", "m");
    const double radius = sec0.real_or("radius", 3.0 * cell, "m");
    return load_xyz_points(resolve(base_dir, file ? *file : sec0.string("file")), cell, radius);
  }
  if (type == "canal") {
    const io::XmlSection s = section_or_file(sec0, base_dir);
    CanalSectionSpec c;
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
                         "canal section needs slope (or slope_port and slope_starboard)");
    }
    return std::make_unique<CanalSection>(c, s.where());
  }
  throw InputError(sec0.where(),
                   "unknown bathymetry type '" + type + "' (known: grid, points, canal, mesh)");
}

std::unique_ptr<CurrentField> read_current(const io::XmlSection& s, const std::string& base_dir,
                                           const EnvironmentOptions& opt) {
  const std::string type = kind(s);
  if (type == "mesh") {
    if (!opt.start_time)
      throw InputError(s.where(), "a mesh current needs the run's start time (start_time)");
    return std::make_unique<MeshCurrent>(read_mesh_section(s, base_dir), *opt.start_time);
  }
  if (type == "uniform")
    return std::make_unique<UniformCurrent>(s.real("speed", "m/s"),
                                            s.real("direction_to", "rad", "deg"));
  if (type == "series") {
    // time, speed, direction_to (flowing towards) -> north/east components.
    const io::XmlTable& t = s.require_table("current");
    const auto time = t.column("time", "s");
    const auto speed = t.column("speed", "m/s");
    const auto dir = t.column("direction_to", "rad", "deg");
    std::vector<std::vector<double>> v;
    for (std::size_t k = 0; k < time.size(); ++k)
      v.push_back({speed[k] * std::cos(dir[k]), speed[k] * std::sin(dir[k])});
    return std::make_unique<SeriesCurrent>(TimeSeries(time, v, t.where()));
  }
  if (type == "grid") {
    GridReadOptions o;
    o.origin_north = s.real_or("origin_north", 0.0, "m");
    o.origin_east = s.real_or("origin_east", 0.0, "m");
    auto n = load_esri_ascii(resolve(base_dir, s.string("north_file")), o);
    auto e = load_esri_ascii(resolve(base_dir, s.string("east_file")), o);
    TimeSeries factor;
    if (s.find_table("factor")) factor = read_series(s, "factor", {{"factor", "-"}});
    return std::make_unique<GridCurrent>(std::move(n), std::move(e), std::move(factor));
  }
  throw InputError(s.where(), "unknown current type '" + type + "' (known: uniform, series, grid, mesh)");
}

/// <water_level type="mesh|gauge">: a level field in space and time.
std::shared_ptr<const WaterLevelField> read_level_field(const io::XmlSection& s,
                                                        const std::string& base_dir,
                                                        const std::string& type,
                                                        const std::shared_ptr<const MeshData>& mesh) {
  if (type == "mesh") return std::make_shared<MeshWaterLevel>(read_mesh_section(s, base_dir));
  reject_unknown(s, {"type", "file", "celerity", "max_gap", "gauge_lat", "gauge_lon"});
  const std::string file = text_field(s, "file");
  if (file.empty()) throw InputError(s.where(), "<water_level type=\"gauge\"> needs file=");
  GaugeRecord rec = read_gauge(resolve(base_dir, file));
  const double celerity = s.real_or("celerity", 0.0, "m/s");
  const double max_gap = s.real_or("max_gap", 3600.0, "s", "s");
  double gn = 0, ge = 0;
  if (celerity > 0) {
    // The gauge's position in the local frame of the bathymetry mesh.
    std::optional<GeoPoint> pos = rec.position;
    if (s.has("gauge_lat") || s.has("gauge_lon"))
      pos = GeoPoint{s.real("gauge_lat", "rad", "deg") * 180.0 / std::numbers::pi,
                     s.real("gauge_lon", "rad", "deg") * 180.0 / std::numbers::pi};
    if (!pos) throw InputError(s.where(), "a lag (celerity > 0) needs the gauge position");
    if (!mesh)
      throw InputError(s.where(), "a lag along the route needs a <bathymetry type=\"mesh\"> "
                                  "(its local frame places the gauge)");
    std::vector<double> n, e;
    mesh->frame.to_local("EPSG:4326", {pos->lon}, {pos->lat}, n, e, s.where());
    gn = n[0];
    ge = e[0];
  }
  return std::make_shared<GaugeWaterLevel>(std::move(rec), gn, ge, celerity, max_gap);
}

}  // namespace

std::unique_ptr<Environment> make_environment(const io::XmlSection& sec,
                                              const std::string& base_dir,
                                              const Particulars& ship) {
  return make_environment(sec, base_dir, ship, EnvironmentOptions{});
}

std::unique_ptr<Environment> make_environment(const io::XmlSection& sec,
                                              const std::string& base_dir, const Particulars& ship,
                                              const EnvironmentOptions& opt) {
  auto env = std::make_unique<ConfinedEnvironment>();
  env->level_offset = opt.water_level_offset;
  if (!std::isfinite(opt.water_level_offset))
    throw InputError(sec.where(), "water level offset must be finite");
  const io::XmlSection* bathy = sec.find_section("bathymetry");
  if (sec.has("depth") && sec.has("ukc"))
    throw InputError(sec.where(), "give either depth or ukc, not both");
  if (bathy && (sec.has("depth") || sec.has("ukc")))
    throw InputError(bathy->where(),
                     "give either a <bathymetry> or a constant depth/ukc, not both");
  env->water_level = sec.real_or("water_level", 0.0, "m");
  if (bathy) env->depth = read_bathymetry(*bathy, base_dir);
  if (const io::XmlSection* wl = sec.find_section("water_level")) {
    if (sec.has("water_level"))
      throw InputError(wl->where(), "water level given both as a constant and as a series");
    const std::string wtype = wl->attribute("type").value_or("series");
    if (wtype == "mesh" || wtype == "gauge") {
      if (!opt.start_time)
        throw InputError(wl->where(), "a " + wtype + " water level needs the run's start time "
                                      "(start_time, UTC)");
      const auto* mb = dynamic_cast<const MeshBathymetry*>(env->depth.get());
      env->level_field =
          read_level_field(*wl, base_dir, wtype, mb ? mb->shared_data() : nullptr);
      env->epoch = *opt.start_time;
    } else if (wtype == "series") {
      env->water_level_series = read_series(*wl, "water_level", {{"level", "m"}});
    } else {
      throw InputError(wl->where(), "unknown water_level type '" + wtype +
                                        "' (known: series, mesh, gauge)");
    }
  }
  if (!bathy) {
    double depth = std::numeric_limits<double>::infinity();
    if (sec.has("depth")) depth = sec.real("depth", "m");
    if (sec.has("ukc")) depth = ship.draft * (1.0 + sec.real("ukc", "-", "%"));
    if (!(depth + env->water_level > ship.draft))
      throw InputError(sec.where(), "water depth " + std::to_string(depth) +
                                        " m is not more than the draft " +
                                        std::to_string(ship.draft) + " m");
    env->depth = std::make_unique<ConstantDepth>(depth);
  }
  env->rho = sec.real_or("rho", ship.rho, "kg/m3");
  if (!(env->rho > 0)) throw InputError(sec.where(), "rho must be positive");
  const io::XmlSection* cur = sec.find_section("current");
  if (cur && (sec.has("current_speed") || sec.has("current_direction_to")))
    throw InputError(cur->where(), "give either a <current> section or current_speed, not both");
  if (cur) {
    env->current = read_current(*cur, base_dir, opt);
  } else if (sec.has("current_speed")) {
    // Direction the current flows TOWARDS, clockwise from north.
    env->current = std::make_unique<UniformCurrent>(
        sec.real("current_speed", "m/s"), sec.real_or("current_direction_to", 0.0, "rad", "deg"));
  }
  env->wind_speed = sec.real_or("wind_speed", 0.0, "m/s");
  env->wind_from = sec.real_or("wind_from", 0.0, "rad", "deg");  // COMING FROM
  if (!(env->wind_speed >= 0)) throw InputError(sec.where(), "wind_speed must be >= 0");
  return env;
}

std::vector<std::vector<std::pair<double, double>>> waterway_outline(const io::XmlSection& sec,
                                                                     const std::string& base_dir) {
  std::vector<std::vector<std::pair<double, double>>> out;
  const io::XmlSection* b = sec.find_section("bathymetry");
  if (!b || kind(*b) != "canal") return out;
  const auto field = read_bathymetry(*b, base_dir);
  const auto* canal = dynamic_cast<const CanalSection*>(field.get());
  if (!canal) return out;
  const CanalSectionSpec& c = canal->spec();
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
