// Point queries of a mesh file from Python (ftsim.Environment, docs/python.md "Waterway
// meshes"): the mesh read once by environment/mesh_data.hpp's load_mesh, each point sampled by
// environment/mesh_sample.hpp's sample_mesh_point, the code of `ftsim mesh --at`. The sample goes
// back in the keys of `ftsim mesh --json` (its JSON text; the package makes the dict).
#include <nanobind/nanobind.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ftsim/core/datetime.hpp"
#include "ftsim/environment/mesh_data.hpp"
#include "ftsim/environment/mesh_sample.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace ftsim_py {
namespace {

/// A mesh file read once, shared read-only by its samples.
struct MeshFile {
  std::string file;
  std::shared_ptr<const ftsim::MeshData> data;
};

MeshFile open_mesh(const std::string& file, ftsim::MeshReadOptions o,
                   const std::string& current_depth,
                   const std::optional<std::pair<double, double>>& origin,
                   const std::optional<std::string>& reference_date) {
  o.current_depth = ftsim::point_current_depth(current_depth, o.draft, {"current_depth", 0, ""});
  if (origin) o.origin = ftsim::GeoPoint{origin->first, origin->second};
  if (reference_date)
    o.reference_time = ftsim::parse_utc(*reference_date, {"reference_date", 0, ""});
  nb::gil_scoped_release unlocked;
  return MeshFile{file, ftsim::load_mesh(file, o)};
}

/// One point: t_abs (UTC s, or an undated file's seconds) or t_text (as `--at`'s TIME).
std::string sample(const MeshFile& m, double x, double y, std::optional<double> t_abs,
                   const std::optional<std::string>& t_text, const std::string& crs) {
  ftsim::MeshPoint p{x, y, t_abs, crs};
  const ftsim::SourceLocation tw{"t", 0, t_text.value_or("")};
  if (t_text) p.t = ftsim::parse_mesh_time(*m.data, *t_text, tw);
  const std::string used = crs.empty() ? m.data->crs : crs;
  return ftsim::to_json(ftsim::sample_mesh_point(m.data, p, {"x, y", 0, "crs '" + used + "'"}, tw))
      .dump();
}

}  // namespace

void bind_mesh(nb::module_& m) {
  using O = ftsim::MeshReadOptions;
  nb::class_<O>(m, "MeshReadOptions", "How to read a mesh file (environment/mesh_data.hpp).")
      .def(nb::init<>())
      .def_rw("format", &O::format)
      .def_rw("crs", &O::crs)
      .def_rw("bed_variable", &O::bed_variable)
      .def_rw("bed_positive", &O::bed_positive)
      .def_rw("level_variable", &O::level_variable)
      .def_rw("total_depth_variable", &O::total_depth_variable)
      .def_rw("u_variable", &O::u_variable)
      .def_rw("v_variable", &O::v_variable)
      .def_rw("bedlevtype", &O::bedlevtype)
      .def_rw("draft", &O::draft);
  nb::class_<MeshFile>(m, "MeshFile", "A mesh file read into ftsim's local frame.")
      .def_ro("file", &MeshFile::file)
      .def_prop_ro("format", [](const MeshFile& f) { return f.data->format; })
      .def_prop_ro("crs", [](const MeshFile& f) { return f.data->crs; })
      .def_prop_ro("crs_operation", [](const MeshFile& f) { return f.data->crs_operation; })
      .def_prop_ro("frame_origin",
                   [](const MeshFile& f) {
                     return std::make_pair(f.data->frame.origin().lat, f.data->frame.origin().lon);
                   })
      .def_prop_ro("nodes", [](const MeshFile& f) { return f.data->mesh->nodes(); })
      .def_prop_ro("cells", [](const MeshFile& f) { return f.data->mesh->cells(); })
      .def_prop_ro("undated", [](const MeshFile& f) { return f.data->undated; })
      .def_prop_ro("times", [](const MeshFile& f) { return f.data->times; })
      .def_prop_ro("warnings", [](const MeshFile& f) { return f.data->warnings; })
      .def("sample", &sample, "x"_a, "y"_a, "t_abs"_a.none(), "t_text"_a.none(), "crs"_a,
           "One point as `ftsim mesh --at X,Y[,TIME] --at-crs CRS --json` gives it (JSON text).");
  m.def("open_mesh", &open_mesh, "file"_a, "options"_a, "current_depth"_a, "origin"_a.none(),
        "reference_date"_a.none(), "Read a mesh file (`ftsim mesh FILE` with these options).");
  m.def(
      "parse_utc",
      [](const std::string& text, const std::string& what) {
        return ftsim::parse_utc(text, {what, 0, ""});
      },
      "text"_a, "what"_a, "UTC text (2024-05-23T03:00:00Z) -> s since 1970.");
}

}  // namespace ftsim_py
