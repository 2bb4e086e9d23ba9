#include "ftsim/environment/mesh_data.hpp"

#include <cmath>

#include "ftsim/core/datetime.hpp"
#include "ftsim/core/text.hpp"

namespace ftsim {

void MeshData::bracket(double t, std::size_t& k, double& w) const {
  if (times.size() <= 1) {
    k = 0;
    w = 0;
    return;
  }
  const double tol = 1e-6;
  if (!(t >= times.front() - tol) || !(t <= times.back() + tol))
    throw SimulationError("time " + format_utc(t) + " is outside the record of " + file + " (" +
                          format_utc(times.front()) + " .. " + format_utc(times.back()) + ")");
  std::size_t lo = 0, hi = times.size() - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (times[mid] <= t ? lo : hi) = mid;
  }
  k = lo;
  w = std::clamp((t - times[lo]) / (times[hi] - times[lo]), 0.0, 1.0);
}

std::shared_ptr<const MeshData> build_mesh_data(RawMesh raw, const MeshReadOptions& opt,
                                                const std::string& file) {
  auto d = std::make_shared<MeshData>();
  d->file = file;
  d->format = raw.format;
  d->crs = opt.crs.empty() ? raw.crs : opt.crs;
  const SourceLocation& w = raw.where;
  if (d->crs.empty())
    throw InputError(w,
                     "the file states no coordinate reference system: give crs=\"EPSG:...\" "
                     "(or crs=\"local\" for coordinates already in metres, x east y north)");
  const std::size_t nn = raw.x.size();
  auto check_frames = [&](const std::vector<std::vector<double>>& fr, const char* what) {
    if (fr.empty()) return;
    if (fr.size() != raw.times.size())
      throw InputError(w, std::string(what) + ": " + std::to_string(fr.size()) + " frames but " +
                              std::to_string(raw.times.size()) + " times");
    for (const auto& f : fr)
      if (f.size() != nn) throw InputError(w, std::string(what) + ": a frame has the wrong size");
  };
  check_frames(raw.level, "water level");
  check_frames(raw.u_east, "current");
  for (std::size_t k = 1; k < raw.times.size(); ++k)
    if (!(raw.times[k] > raw.times[k - 1]))
      throw InputError(w, "time axis not increasing at frame " + std::to_string(k));
  if (!raw.bed.empty() && raw.bed.size() != nn) throw InputError(w, "bed has the wrong size");
  if (raw.bed.empty() && raw.level.empty() && raw.u_east.empty())
    throw InputError(w, "the file has no bed, water level or current ftsim can read");

  // Projection into the local frame (x north, y east).
  std::vector<double> north, east;
  if (text::lower(d->crs) == "local") {
    north = raw.y;
    east = raw.x;
  } else {
    const GeoPoint origin = opt.origin ? *opt.origin : centroid_lonlat(d->crs, raw.x, raw.y, w);
    d->frame = LocalFrame(origin.lat, origin.lon);
    d->frame.to_local(d->crs, raw.x, raw.y, north, east, w);
  }
  // Active cells: every node has the data the mesh serves (bed; level and current in every frame).
  const std::size_t nc = raw.cell_offsets.empty() ? 0 : raw.cell_offsets.size() - 1;
  std::vector<bool> node_ok(nn, true);
  for (std::size_t n = 0; n < nn; ++n) {
    if (!raw.bed.empty() && !std::isfinite(raw.bed[n])) node_ok[n] = false;
    for (const auto& f : raw.level) node_ok[n] = node_ok[n] && std::isfinite(f[n]);
    for (std::size_t k = 0; k < raw.u_east.size(); ++k)
      node_ok[n] =
          node_ok[n] && std::isfinite(raw.u_east[k][n]) && std::isfinite(raw.v_north[k][n]);
  }
  std::vector<bool> active(nc, true);
  for (std::size_t c = 0; c < nc; ++c)
    for (auto k = raw.cell_offsets[c]; k < raw.cell_offsets[c + 1]; ++k)
      if (!node_ok[static_cast<std::size_t>(raw.cell_nodes[static_cast<std::size_t>(k)])])
        active[c] = false;
  d->mesh = std::make_shared<TriMesh>(std::move(north), std::move(east), raw.cell_nodes,
                                      raw.cell_offsets, w, active);
  auto zero_nan = [](std::vector<double>& v) {  // values only on inactive nodes: never read
    for (double& x : v)
      if (!std::isfinite(x)) x = 0.0;
  };
  d->bed = std::move(raw.bed);
  zero_nan(d->bed);
  d->times = std::move(raw.times);
  d->level = std::move(raw.level);
  for (auto& f : d->level) zero_nan(f);
  d->u_north = std::move(raw.v_north);
  d->v_east = std::move(raw.u_east);
  for (auto& f : d->u_north) zero_nan(f);
  for (auto& f : d->v_east) zero_nan(f);
  return d;
}

std::shared_ptr<const MeshData> load_mesh(const std::string& path, const MeshReadOptions& opt) {
  return build_mesh_data(read_raw_mesh(path, opt), opt, path);
}

}  // namespace ftsim
