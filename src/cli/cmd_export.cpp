// ftsim export RUN_OR_STUDY_FOLDER --out DIR [--format geojson|gpkg|both] [--report]
// GIS layers of a run or study (gis_export.hpp) and optionally its HTML report (docs/gis.md).
#include <iostream>

#include "command.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/record/output_folder.hpp"
#include "ftsim/record/safe_output.hpp"
#include "gis_export.hpp"
#include "html_report.hpp"

namespace {

struct ExportArgs {
  std::string folder, out, format = "both";
  bool report = false;
};

const ftsim::cli::Registrar reg("export", [](CLI::App& app) {
  auto a = std::make_shared<ExportArgs>();
  auto* s = app.add_subcommand(
      "export", "GIS layers (GeoJSON, GeoPackage) of a run or study folder, and its HTML report");
  s->add_option("folder", a->folder, "a run folder (ftsim run) or a study folder (ftsim study)")
      ->required();
  s->add_option("--out,-o", a->out, "output folder")->required();
  s->add_option("--format", a->format, "geojson, gpkg or both (default)")
      ->check(CLI::IsMember({"geojson", "gpkg", "both"}));
  s->add_flag("--report", a->report, "also write report.html (one self-contained page)");
  s->callback([a] {
    const ftsim::cli::OutputsModel m = ftsim::cli::load_outputs(a->folder);
    if (const std::string p = ftsim::cli::gis_problem(m); !p.empty()) throw ftsim::InputError(p);
    ftsim::OutputFolder folder(a->out);
    ftsim::cli::GisFormats f;
    f.geojson = a->format != "gpkg";
    f.gpkg = a->format != "geojson";
    auto files = ftsim::cli::write_gis(m, folder.path(), f);
    if (a->report) {
      ftsim::output::write_file(folder.file("report.html"), ftsim::cli::html_report(m));
      files.push_back("report.html");
    }
    folder.commit();
    std::cout << "wrote " << m.runs.size() << (m.study ? " cases" : " run") << " of " << m.name
              << " (" << m.crs << ") to " << a->out << ":";
    for (const auto& n : files) std::cout << " " << n;
    std::cout << "\n";
  });
});

}  // namespace
