// ftsim mesh FILE [--crs CRS] [--origin-lat DEG --origin-lon DEG] [--nodes CSV]
//                 [--at X,Y[,TIME]]... [--at-crs CRS] [--json]
//                 [--bed-var V --bed-positive up|down --level-var V --total-depth-var V
//                  --u-var V --v-var V --speed-var V --direction-var V
//                  --direction-convention to|from --bedlevtype N --reference-date UTC --format F
//                  --current-depth draft|surface|depth_mean --draft T]
// Reads a mesh (UGRID / D-Flow FM / FVCOM / SELAFIN), prints its size, frame, the PROJ operation
// that placed it, its time axis and warnings; optionally writes its nodes in the local frame
// (x north, y east, bed depth) and samples points (--at): bed depth, water level, water depth,
// current with the interpolation rule, inside/outside and dry. docs/environment.md ("ftsim mesh").
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "ftsim/core/datetime.hpp"
#include "ftsim/environment/mesh_data.hpp"
#include "ftsim/environment/mesh_sample.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/record/safe_output.hpp"

namespace {
struct MeshArgs {
  std::string file, crs, nodes, at_crs, reference_date, current_depth;
  ftsim::MeshReadOptions o;
  std::vector<std::string> at;
  bool json = false;
  double lat = 1e9, lon = 1e9;
};

/// "x,y[,time]": time as UTC ("2024-05-23T03:00:00Z") or, for an undated file, seconds.
ftsim::MeshPoint parse_at(const std::string& s, const ftsim::MeshData& d, const std::string& crs) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : s) {
    if (c == ',') {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  parts.push_back(cur);
  const ftsim::SourceLocation w{"--at", 0, s};
  if (parts.size() < 2 || parts.size() > 3)
    throw ftsim::InputError(w, "--at takes X,Y or X,Y,TIME (found '" + s + "')");
  auto num = [&](const std::string& v, const char* what) {
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (v.empty() || *end != '\0' || !std::isfinite(x))
      throw ftsim::InputError(w, std::string(what) + " '" + v + "' is not a number");
    return x;
  };
  ftsim::MeshPoint p{num(parts[0], "X"), num(parts[1], "Y"), std::nullopt, crs};
  if (parts.size() == 3) p.t = ftsim::parse_mesh_time(d, parts[2], w);
  return p;
}

nlohmann::json sample(const std::shared_ptr<const ftsim::MeshData>& d, const MeshArgs& a,
                      const std::string& text) {
  const ftsim::MeshPoint p = parse_at(text, *d, a.at_crs);
  nlohmann::json j = ftsim::to_json(ftsim::sample_mesh_point(d, p, {"--at", 0, text}));
  j["at"] = text;
  return j;
}

const ftsim::cli::Registrar reg("mesh", [](CLI::App& app) {
  auto a = std::make_shared<MeshArgs>();
  auto* s = app.add_subcommand("mesh", "Describe a mesh file and its local frame; sample points");
  s->add_option("file", a->file, "mesh file")->required();
  s->add_option("--crs", a->o.crs, "CRS of the file's coordinates (when it states none)");
  s->add_option("--format", a->o.format, "auto | dflowfm_net | ugrid | fvcom | selafin");
  auto* lat = s->add_option("--origin-lat", a->lat, "frame origin latitude (deg)")
                  ->check(CLI::Range(-90.0, 90.0));
  auto* lon = s->add_option("--origin-lon", a->lon, "frame origin longitude (deg)")
                  ->check(CLI::Range(-180.0, 360.0));
  lat->needs(lon);  // one without the other would be dropped
  lon->needs(lat);
  s->add_option("--bed-var", a->o.bed_variable, "UGRID: bed level or depth variable");
  s->add_option("--bed-positive", a->o.bed_positive, "UGRID: the bed variable is positive up|down");
  s->add_option("--level-var", a->o.level_variable, "UGRID: water level variable");
  s->add_option("--total-depth-var", a->o.total_depth_variable,
                "UGRID: total water depth variable (level = depth - bed depth)");
  s->add_option("--u-var", a->o.u_variable, "UGRID: east velocity variable");
  s->add_option("--v-var", a->o.v_variable, "UGRID: north velocity variable");
  s->add_option("--speed-var", a->o.speed_variable,
                "UGRID: current speed variable (with --direction-var; D-Flow FM mesh2d_ucmag)");
  s->add_option("--direction-var", a->o.direction_variable,
                "UGRID: current direction variable, clockwise from north (mesh2d_ucdir)");
  s->add_option("--direction-convention", a->o.direction_convention,
                "to | from: where the flow goes or comes from (default: the variable's "
                "standard_name)")
      ->check(CLI::IsMember({"to", "from"}));
  s->add_option("--bedlevtype", a->o.bedlevtype, "D-Flow FM BedlevType (1, 3, 4, 5, 6)");
  s->add_option("--reference-date", a->reference_date,
                "SELAFIN: UTC time of time 0 for a file without a date");
  s->add_option("--current-depth", a->current_depth,
                "layered files: the current over the draft (needs --draft), the surface layer "
                "or the depth mean: draft | surface | depth_mean (default: draft with --draft, "
                "else depth_mean)");
  s->add_option("--draft", a->o.draft, "ship's draft T (m) for --current-depth draft")
      ->check(CLI::PositiveNumber);
  s->add_option("--nodes", a->nodes, "write the nodes (x north, y east, bed depth) to this CSV");
  s->add_option("--at", a->at,
                "sample X,Y[,TIME] (X, Y in --at-crs, default the file's CRS; TIME UTC, default "
                "the first frame); repeatable");
  s->add_option("--at-crs", a->at_crs,
                "CRS of the --at points (e.g. EPSG:4326: lon,lat; local: x east, y north m)");
  s->add_flag("--json", a->json, "print one JSON object on stdout");
  s->callback([a] {
    ftsim::MeshReadOptions o = a->o;
    if (a->lat < 1e8 && a->lon < 1e8) o.origin = ftsim::GeoPoint{a->lat, a->lon};
    o.current_depth =
        ftsim::point_current_depth(a->current_depth, o.draft, {"--current-depth", 0, ""});
    if (!a->nodes.empty()) {  // both targets checked at once (never a device, FIFO or link)
      ftsim::output::file_target(a->nodes);
      ftsim::output::file_target(a->nodes + ".triangles.csv");
    }
    if (!a->reference_date.empty())
      o.reference_time = ftsim::parse_utc(a->reference_date, {"--reference-date", 0, ""});
    const auto d = ftsim::load_mesh(a->file, o);
    nlohmann::json j;
    j["file"] = a->file;
    j["format"] = d->format;
    j["nodes"] = d->mesh->nodes();
    j["cells"] = d->mesh->cells();
    j["triangles"] = d->mesh->triangles();
    j["crs"] = d->crs;
    j["crs_operation"] = d->crs_operation;
    j["frame_origin"] = {{"lat_deg", d->frame.origin().lat}, {"lon_deg", d->frame.origin().lon}};
    if (d->has_bed()) j["bed_rule"] = d->bed_rule;
    if (d->has_current()) j["current_method"] = d->current_method;
    if (!d->times.empty()) {
      j["frames"] = d->times.size();
      if (d->undated) {
        j["undated"] = true;
      } else {
        j["first_frame"] = ftsim::format_utc(d->times.front());
        j["last_frame"] = ftsim::format_utc(d->times.back());
      }
    }
    j["warnings"] = d->warnings;
    nlohmann::json pts = nlohmann::json::array();
    for (const auto& at : a->at) pts.push_back(sample(d, *a, at));
    if (!a->at.empty()) j["points"] = pts;
    if (a->json) {
      std::cout << j.dump(2) << "\n";
    } else {
      std::cout << d->format << ": " << d->mesh->nodes() << " nodes, " << d->mesh->cells()
                << " cells, " << d->mesh->triangles() << " triangles; CRS " << d->crs
                << "; frame origin " << d->frame.origin().lat << " N " << d->frame.origin().lon
                << " E; extent x " << d->mesh->min_x() << " .. " << d->mesh->max_x() << " m, y "
                << d->mesh->min_y() << " .. " << d->mesh->max_y() << " m\n";
      std::cout << "coordinate operation: " << d->crs_operation << "\n";
      if (d->has_bed()) std::cout << "bed: " << d->bed_rule << "\n";
      if (!d->times.empty()) {
        if (d->undated)
          std::cout << d->times.size() << " frames, undated (" << d->times.front() << " .. "
                    << d->times.back() << " s)\n";
        else
          std::cout << d->times.size() << " frames " << ftsim::format_utc(d->times.front())
                    << " .. " << ftsim::format_utc(d->times.back()) << "\n";
      }
      for (const auto& w : d->warnings) std::cout << "warning: " << w << "\n";
      for (const auto& p : pts) {
        std::cout << "at " << p["at"].get<std::string>() << ":";
        for (const auto& [k, v] : p.items())
          if (k != "at")
            std::cout << " " << k << "=" << (v.is_string() ? v.get<std::string>() : v.dump());
        std::cout << "\n";
      }
    }
    if (!a->nodes.empty()) {
      std::string csv = "x [m],y [m],bed_depth [m],cells\n";
      // cell-membership: a node is wet/used if any active triangle touches it
      std::vector<int> used(d->mesh->nodes(), 0);
      for (std::size_t t = 0; t < d->mesh->triangles(); ++t)
        for (auto n : d->mesh->triangle_nodes(t)) used[static_cast<std::size_t>(n)] += 1;
      char buf[128];
      for (std::size_t i = 0; i < d->mesh->nodes(); ++i) {
        std::snprintf(buf, sizeof buf, "%.3f,%.3f,%.3f,%d\n", d->mesh->x()[i], d->mesh->y()[i],
                      d->has_bed() && !d->bed_on_faces ? d->bed[i] : 0.0, used[i]);
        csv += buf;
      }
      ftsim::io::write_file_atomic(a->nodes, csv);
      std::string tri = "n0,n1,n2\n";
      for (std::size_t t = 0; t < d->mesh->triangles(); ++t) {
        const auto& n = d->mesh->triangle_nodes(t);
        tri +=
            std::to_string(n[0]) + "," + std::to_string(n[1]) + "," + std::to_string(n[2]) + "\n";
      }
      ftsim::io::write_file_atomic(a->nodes + ".triangles.csv", tri);
    }
  });
});
}  // namespace
