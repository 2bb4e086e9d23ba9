#include "ftsim/environment/mesh_data.hpp"

#include <algorithm>
#include <cmath>

#include "ftsim/core/datetime.hpp"
#include "ftsim/core/text.hpp"

namespace ftsim {

FrameRange frames_in_window(const std::vector<double>& times, double from, double to) {
  FrameRange r{0, times.size()};
  if (times.empty()) return r;
  // The last frame at or before `from`, the first at or after `to` (NaN bounds: unbounded).
  while (r.first + 1 < times.size() && times[r.first + 1] <= from) ++r.first;
  std::size_t last = times.size() - 1;
  while (last > r.first && times[last - 1] >= to) --last;
  r.last = last + 1;
  return r;
}

void MeshData::bracket(double t, std::size_t& k, double& w) const {
  k = 0;
  w = 0;
  // A file of one frame is steady; one frame left by a time window is not (record_*).
  if (times.size() <= 1 && record_first == record_last) return;
  const double tol = 1e-6;
  if (!(t >= times.front() - tol) || !(t <= times.back() + tol))
    throw SimulationError("time " + format_utc(t) + " is outside the record of " + file + " (" +
                          format_utc(times.front()) + " .. " + format_utc(times.back()) +
                          (times.front() != record_first || times.back() != record_last
                               ? ": the frames read for this program's time window; the file has " +
                                     format_utc(record_first) + " .. " + format_utc(record_last) +
                                     ")"
                               : ")"));
  if (times.size() == 1) return;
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
  const std::size_t nc = raw.cell_offsets.empty() ? 0 : raw.cell_offsets.size() - 1;
  auto check_frames = [&](const std::vector<std::vector<double>>& fr, bool faces,
                          const char* what) {
    if (fr.empty()) return;
    if (fr.size() != raw.times.size())
      throw InputError(w, std::string(what) + ": " + std::to_string(fr.size()) + " frames but " +
                              std::to_string(raw.times.size()) + " times");
    for (const auto& f : fr)
      if (f.size() != (faces ? nc : nn))
        throw InputError(w, std::string(what) + ": a frame has the wrong size");
  };
  check_frames(raw.level, raw.level_on_faces, "water level");
  check_frames(raw.u_east, raw.current_on_faces, "current");
  for (std::size_t k = 1; k < raw.times.size(); ++k)
    if (!(raw.times[k] > raw.times[k - 1]))
      throw InputError(w, "time axis not increasing at frame " + std::to_string(k));
  if (!raw.bed.empty() && raw.bed.size() != (raw.bed_on_faces ? nc : nn))
    throw InputError(w, "bed has the wrong size");
  if (raw.bed.empty() && raw.level.empty() && raw.u_east.empty())
    throw InputError(w, "the file has no bed, water level or current ftsim can read");

  // D-Flow FM's BedlevType: which of the file's bed values the model uses, and how.
  d->bed_rule = raw.bed_on_faces ? "tiles (bed given at the faces)" : "interpolated in the cell";
  if (opt.bedlevtype != 0) {
    const int b = opt.bedlevtype;
    if (b == 2 || b < 1 || b > 6)
      throw InputError(w, "bedlevtype " + std::to_string(b) +
                              " (ftsim reads 1: cell centres, 3/4/5: mean/min/max of the cell's "
                              "nodes, 6: nodes interpolated)");
    if (raw.bed.empty()) throw InputError(w, "bedlevtype given but the file has no bed");
    if (b == 1 && !raw.bed_on_faces)
      throw InputError(
          w,
          "bedlevtype 1 takes the bed at the cell centres, but the file's bed is at "
          "the nodes (give the face variable, e.g. bed_variable=\"mesh2d_flowelem_bl\")");
    if (b >= 3 && raw.bed_on_faces)
      throw InputError(w, "bedlevtype " + std::to_string(b) +
                              " takes the bed at the nodes, but the file's bed is at the faces");
    if (b >= 3 && b <= 5) {
      std::vector<double> tile(nc);
      for (std::size_t c = 0; c < nc; ++c) {
        double acc = b == 3 ? 0.0
                            : raw.bed[static_cast<std::size_t>(
                                  raw.cell_nodes[static_cast<std::size_t>(raw.cell_offsets[c])])];
        const auto k0 = raw.cell_offsets[c], k1 = raw.cell_offsets[c + 1];
        for (auto k = k0; k < k1; ++k) {
          const double z =
              raw.bed[static_cast<std::size_t>(raw.cell_nodes[static_cast<std::size_t>(k)])];
          // bed as depth (positive down): the min LEVEL is the max depth
          acc = b == 3 ? acc + z : (b == 4 ? std::max(acc, z) : std::min(acc, z));
        }
        tile[c] = b == 3 ? acc / (k1 - k0) : acc;
      }
      raw.bed = std::move(tile);
      raw.bed_on_faces = true;
    }
    static const char* names[] = {"",
                                  "tiles at the cell centres (bedlevtype 1)",
                                  "",
                                  "tiles of the mean of the cell's nodes (bedlevtype 3)",
                                  "tiles of the lowest of the cell's nodes (bedlevtype 4)",
                                  "tiles of the highest of the cell's nodes (bedlevtype 5)",
                                  "nodes interpolated in the cell (bedlevtype 6)"};
    d->bed_rule = names[b];
  }

  // Projection into the local frame (x north, y east).
  std::vector<double> north, east;
  if (text::lower(d->crs) == "local") {
    north = raw.y;
    east = raw.x;
    d->crs_operation = "none (crs=\"local\": coordinates taken as metres, x east, y north)";
  } else {
    const GeoPoint origin = opt.origin ? *opt.origin : centroid_lonlat(d->crs, raw.x, raw.y, w);
    d->frame = LocalFrame(origin.lat, origin.lon);
    d->crs_operation = d->frame.to_local(d->crs, raw.x, raw.y, north, east, w);
  }
  // Active cells: every node (or the cell itself, for fields on faces) has the data the mesh
  // serves (bed; level and current in every frame).
  std::vector<bool> node_ok(nn, true), active(nc, true);
  auto need = [&](const std::vector<double>& f, bool faces) {
    auto& ok = faces ? active : node_ok;
    for (std::size_t i = 0; i < ok.size(); ++i) ok[i] = ok[i] && std::isfinite(f[i]);
  };
  if (!raw.bed.empty()) need(raw.bed, raw.bed_on_faces);
  for (const auto& f : raw.level) need(f, raw.level_on_faces);
  for (std::size_t k = 0; k < raw.u_east.size(); ++k) {
    need(raw.u_east[k], raw.current_on_faces);
    need(raw.v_north[k], raw.current_on_faces);
  }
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
  if (raw.record) {
    d->record_first = raw.record->first;
    d->record_last = raw.record->second;
  } else if (!d->times.empty()) {
    d->record_first = d->times.front();
    d->record_last = d->times.back();
  }
  d->level = std::move(raw.level);
  for (auto& f : d->level) zero_nan(f);
  d->bed_on_faces = raw.bed_on_faces;
  d->undated = raw.undated;
  d->current_method = raw.current_method;
  // Frames too far apart for the tide: linear in time between them is not the tide's curve.
  double gap = 0;
  for (std::size_t k = 1; k < d->times.size(); ++k)
    gap = std::max(gap, d->times[k] - d->times[k - 1]);
  if (gap > 3600.0 + 1e-6) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%s: frames up to %.2f h apart; levels and currents between frames are "
                  "interpolated linearly in time, which does not follow the tide (M2 period 12.42 "
                  "h) over more than 1 h",
                  file.c_str(), gap / 3600.0);
    d->warnings.emplace_back(buf);
  }
  d->level_on_faces = raw.level_on_faces;
  d->current_on_faces = raw.current_on_faces;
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
