// One point of a mesh file: `ftsim mesh --at` and ftsim.Environment.sample (mesh_sample.hpp).
#include "ftsim/environment/mesh_sample.hpp"

#include <cmath>
#include <cstdlib>
#include <vector>

#include "ftsim/core/datetime.hpp"
#include "ftsim/core/text.hpp"
#include "ftsim/environment/mesh_fields.hpp"

namespace ftsim {

namespace {

/// The point in the local frame (north, east); the operation that placed it.
std::string place(const MeshData& d, const MeshPoint& p, const std::string& crs, double& north,
                  double& east, const SourceLocation& where) {
  if (text::lower(crs) == "local") {
    north = p.y;
    east = p.x;
    return "none (local frame: x east, y north)";
  }
  if (text::lower(d.crs) == "local")
    throw InputError(where,
                     "the mesh's coordinates are local (metres, x east, y north): the "
                     "point's CRS must be 'local', not '" +
                         crs + "'");
  std::vector<double> n, e;
  const std::string op = d.frame.to_local(crs, {p.x}, {p.y}, n, e, where);
  north = n[0];
  east = e[0];
  return op;
}

/// The frame time to sample: p.t or the first frame; InputError outside the frames.
std::optional<double> frame_time(const MeshData& d, const MeshPoint& p,
                                 const SourceLocation& where) {
  if (d.times.empty()) return std::nullopt;
  const double t = p.t.value_or(d.times.front());
  const double tol = 1e-6;
  if (!(t >= d.times.front() - tol) || !(t <= d.times.back() + tol)) {
    auto text = [&](double v) { return d.undated ? std::to_string(v) + " s" : format_utc(v); };
    throw InputError(where, "time " + text(t) + " is outside the frames of " + d.file + " (" +
                                text(d.times.front()) + " .. " + text(d.times.back()) + ")");
  }
  return t;
}

void sample_fields(const std::shared_ptr<const MeshData>& sd, const MeshHit& h, double t,
                   MeshPointSample& s) {
  const MeshData& d = *sd;
  if (d.has_bed()) {
    s.bed_depth = MeshBathymetry(sd).bed(s.north, s.east).depth;
    s.bed_rule = d.bed_rule;
  }
  if (d.undated) {
    if (d.has_level() || d.has_current())
      s.note = "levels and currents not sampled: " + undated_message();
    return;
  }
  if (d.has_level()) s.water_level = MeshWaterLevel(sd).at(t, s.north, s.east).level;
  if (d.has_current()) {
    const CurrentQuery q = MeshCurrent(sd, 0.0).at(t, s.north, s.east);
    s.current_north = q.velocity[0];
    s.current_east = q.velocity[1];
    s.current_method =
        d.current_method + (d.current_on_faces ? "; constant over the cell (face values)"
                                               : std::string("; ") + cell_rule_name(h.rule));
  }
}

}  // namespace

std::string point_current_depth(const std::string& given, double draft,
                                const SourceLocation& where) {
  const std::string rule = !given.empty() ? given : std::isfinite(draft) ? "draft" : "depth_mean";
  check_current_depth(rule, where);
  return rule;
}

double parse_mesh_time(const MeshData& d, const std::string& text, const SourceLocation& where) {
  if (!d.undated) return parse_utc(text, where);
  char* end = nullptr;
  const double t = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(t))
    throw InputError(where, "TIME (seconds: the file has no date) '" + text + "' is not a number");
  return t;
}

MeshPointSample sample_mesh_point(const std::shared_ptr<const MeshData>& d, const MeshPoint& p,
                                  const SourceLocation& where, const SourceLocation& time_where) {
  MeshPointSample s;
  s.crs = p.crs.empty() ? d->crs : p.crs;
  s.undated = d->undated;
  s.crs_operation = place(*d, p, s.crs, s.north, s.east, where);
  s.time = frame_time(*d, p, time_where);
  const MeshHit h = d->mesh->locate(s.north, s.east);
  s.inside = h.inside;
  if (!h.inside) return s;
  s.cell = h.cell;
  s.cell_nodes = h.count;
  s.rule = cell_rule_name(h.rule);
  sample_fields(d, h, s.time.value_or(0.0), s);
  if (s.bed_depth && s.water_level && std::isfinite(*s.bed_depth) &&
      std::isfinite(*s.water_level)) {
    s.water_depth = *s.bed_depth + *s.water_level;
    s.dry = !(*s.water_depth > 0.0);
  }
  return s;
}

MeshPointSample sample_mesh_point(const std::shared_ptr<const MeshData>& d, const MeshPoint& p,
                                  const SourceLocation& where) {
  return sample_mesh_point(d, p, where, where);
}

nlohmann::json to_json(const MeshPointSample& s) {
  nlohmann::json j;
  j["crs"] = s.crs;
  j["crs_operation"] = s.crs_operation;
  j["x_north_m"] = s.north;
  j["y_east_m"] = s.east;
  j["inside"] = s.inside;
  if (!s.inside) return j;
  j["cell"] = s.cell;
  j["cell_nodes"] = s.cell_nodes;
  j["rule"] = s.rule;
  if (s.time) j["time"] = s.undated ? nlohmann::json(*s.time) : nlohmann::json(format_utc(*s.time));
  if (s.bed_depth) {
    j["bed_depth_m"] = *s.bed_depth;
    j["bed_rule"] = s.bed_rule;
  }
  if (s.water_level) j["water_level_m"] = *s.water_level;
  if (s.current_north) {
    j["current_north_ms"] = *s.current_north;
    j["current_east_ms"] = *s.current_east;
    j["current_speed_ms"] = std::hypot(*s.current_north, *s.current_east);
    j["current_method"] = s.current_method;
  }
  if (!s.note.empty()) j["note"] = s.note;
  if (s.water_depth) {
    j["water_depth_m"] = *s.water_depth;
    j["dry"] = *s.dry;
  }
  return j;
}

}  // namespace ftsim
