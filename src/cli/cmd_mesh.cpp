// ftsim mesh FILE [--crs CRS] [--origin-lat DEG --origin-lon DEG] [--nodes CSV] [--at LON,LAT]
// Reads a mesh (UGRID / D-Flow FM / FVCOM / SELAFIN), prints its size, frame and time axis, and
// optionally writes its nodes in the local frame (x north, y east, bed depth) or converts a
// lon/lat point into the frame (for writing tracks and start positions).
#include <cstdio>
#include <iostream>

#include "command.hpp"
#include "ftsim/core/datetime.hpp"
#include "ftsim/environment/mesh_data.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/record/safe_output.hpp"

namespace {
struct MeshArgs {
  std::string file, crs, nodes;
  double lat = 1e9, lon = 1e9;
};

const ftsim::cli::Registrar reg("mesh", [](CLI::App& app) {
  auto a = std::make_shared<MeshArgs>();
  auto* s = app.add_subcommand("mesh", "Describe a mesh file and its local frame");
  s->add_option("file", a->file, "mesh file")->required();
  s->add_option("--crs", a->crs, "CRS of the file's coordinates (when it states none)");
  auto* lat = s->add_option("--origin-lat", a->lat, "frame origin latitude (deg)")
                  ->check(CLI::Range(-90.0, 90.0));
  auto* lon = s->add_option("--origin-lon", a->lon, "frame origin longitude (deg)")
                  ->check(CLI::Range(-180.0, 360.0));
  lat->needs(lon);  // one without the other would be dropped
  lon->needs(lat);
  s->add_option("--nodes", a->nodes, "write the nodes (x north, y east, bed depth) to this CSV");
  s->callback([a] {
    ftsim::MeshReadOptions o;
    o.crs = a->crs;
    if (a->lat < 1e8 && a->lon < 1e8) o.origin = ftsim::GeoPoint{a->lat, a->lon};
    if (!a->nodes.empty()) {  // both targets checked at once (never a device, FIFO or link)
      ftsim::output::file_target(a->nodes);
      ftsim::output::file_target(a->nodes + ".triangles.csv");
    }
    const auto d = ftsim::load_mesh(a->file, o);
    std::cout << d->format << ": " << d->mesh->nodes() << " nodes, " << d->mesh->cells()
              << " cells, " << d->mesh->triangles() << " triangles; CRS " << d->crs
              << "; frame origin " << d->frame.origin().lat << " N " << d->frame.origin().lon
              << " E; extent x " << d->mesh->min_x() << " .. " << d->mesh->max_x() << " m, y "
              << d->mesh->min_y() << " .. " << d->mesh->max_y() << " m\n";
    if (!d->times.empty())
      std::cout << d->times.size() << " frames " << ftsim::format_utc(d->times.front()) << " .. "
                << ftsim::format_utc(d->times.back()) << "\n";
    if (!a->nodes.empty()) {
      std::string csv = "x [m],y [m],bed_depth [m],cells\n";
      // cell-membership: a node is wet/used if any active triangle touches it
      std::vector<int> used(d->mesh->nodes(), 0);
      for (std::size_t t = 0; t < d->mesh->triangles(); ++t)
        for (auto n : d->mesh->triangle_nodes(t)) used[static_cast<std::size_t>(n)] += 1;
      char buf[128];
      for (std::size_t i = 0; i < d->mesh->nodes(); ++i) {
        std::snprintf(buf, sizeof buf, "%.3f,%.3f,%.3f,%d\n", d->mesh->x()[i], d->mesh->y()[i],
                      d->has_bed() ? d->bed[i] : 0.0, used[i]);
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
