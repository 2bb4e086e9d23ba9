// ftsim plan (--map FILE.png --resolution M | --bathymetry FILE --draft T [--ukc-min PCT])
//            --start X,Y --goal X,Y [--method fmm|fms|tfms|atfms] [--saturation S]
//            [--heading DEG --turning-angle DEG --range M] --out DIR [--json]
// Plans a track with the fast marching planners of thesis 4.2.3 (docs/path_planning.md) and
// writes DIR/track.xml (TRACKCONTROL's track format), DIR/track.csv, DIR/plan.png, DIR/plan.json.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "command.hpp"
#include "ftsim/core/error.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/planning/plan_output.hpp"
#include "ftsim/planning/planner.hpp"
#include "ftsim/record/safe_output.hpp"

namespace {

namespace pl = ftsim::planning;

struct PlanArgs {
  std::string map, bathymetry, start, goal, method = "tfms", out, name, extent, safety = "edt";
  double resolution = 0, draft = 0, ukc_min_pct = 0, squat = 0, squat_speed_kn = 0, cb = 0;
  double water_level = 0, time = 0, cell = 0, saturation = 0.8;
  double heading_deg = 0, turning_deg = 30, range = 0, tolerance = -1;
  int threshold = 128, order = 2, neighbours = 4;
  bool json = false, bend_radii = false;
};

std::vector<double> numbers(const std::string& s, std::size_t n, const std::string& opt,
                            const std::string& what) {
  std::vector<double> out;
  std::stringstream ss(s);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    try {
      std::size_t used = 0;
      const double v = std::stod(cell, &used);
      if (cell.find_first_not_of(" \t", used) != std::string::npos) throw std::invalid_argument("");
      out.push_back(ftsim::require_finite(v, opt));
    } catch (const std::logic_error&) {
      throw ftsim::InputError({"", 0, opt}, opt + " must be " + what + ", found '" + s + "'");
    }
  }
  if (out.size() != n)
    throw ftsim::InputError({"", 0, opt}, opt + " must be " + what + ", found '" + s + "'");
  return out;
}

pl::Point point(const std::string& s, const std::string& opt) {
  const auto v = numbers(s, 2, opt, "X,Y in metres (x north, y east)");
  return {v[0], v[1]};
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

void run(const PlanArgs& a, const CLI::App& cmd) {
  const bool has_map = !a.map.empty(), has_bathy = !a.bathymetry.empty();
  if (has_map == has_bathy)
    throw ftsim::InputError({"", 0, "--map"}, "give either --map FILE.png or --bathymetry FILE");
  const auto given = [&](const char* o) { return cmd.get_option(o)->count() > 0; };
  const auto t0 = std::chrono::steady_clock::now();
  pl::GridMap map;
  if (has_map) {
    if (!given("--resolution"))
      throw ftsim::InputError({"", 0, "--resolution"}, "--map needs --resolution (m per pixel)");
    for (const char* o : {"--draft", "--ukc-min", "--squat", "--squat-speed", "--water-level",
                          "--cell", "--extent"})
      if (given(o))
        throw ftsim::InputError({"", 0, o}, std::string(o) + " applies to --bathymetry only");
    if (a.threshold < 1 || a.threshold > 255)
      throw ftsim::InputError({"", 0, "--threshold"}, "--threshold must be in 1..255");
    map = pl::load_image_map(a.map, a.resolution, a.threshold);
  } else {
    if (!given("--draft"))
      throw ftsim::InputError({"", 0, "--draft"}, "--bathymetry needs --draft");
    if (given("--resolution"))
      throw ftsim::InputError({"", 0, "--resolution"},
                              "--resolution applies to --map; use --cell for bathymetry");
    pl::BathymetryMapOptions o;
    o.draft = ftsim::require_finite(a.draft, "--draft");
    o.ukc_min = ftsim::require_finite(a.ukc_min_pct, "--ukc-min") / 100.0;
    if (given("--squat") && given("--squat-speed"))
      throw ftsim::InputError({"", 0, "--squat"}, "give --squat or --squat-speed, not both");
    o.squat = ftsim::require_finite(a.squat, "--squat");
    if (given("--squat-speed")) {
      if (!(a.cb > 0 && a.cb < 1))
        throw ftsim::InputError({"", 0, "--cb"}, "--squat-speed needs --cb in (0, 1)");
      o.squat = pl::barrass_open_water_squat(
          a.cb, ftsim::require_finite(a.squat_speed_kn, "--squat-speed") * 1852.0 / 3600.0);
    }
    if (given("--water-level"))
      o.water_level = ftsim::require_finite(a.water_level, "--water-level");
    o.time = ftsim::require_finite(a.time, "--time");
    if (given("--cell")) o.cell = ftsim::require_finite(a.cell, "--cell");
    if (given("--extent")) {
      const auto e = numbers(a.extent, 4, "--extent", "XMIN,XMAX,YMIN,YMAX in metres");
      o.extent = pl::Extent{e[0], e[1], e[2], e[3]};
    }
    map = pl::load_bathymetry_map(a.bathymetry, o);
  }
  pl::PlanOptions po;
  po.method = pl::parse_method(a.method);
  po.saturation = ftsim::require_finite(a.saturation, "--saturation");
  po.fmm.order = a.order;
  po.fmm.neighbours = a.neighbours;
  if (a.order != 1 && a.order != 2)
    throw ftsim::InputError({"", 0, "--order"}, "--order must be 1 or 2");
  if (a.neighbours != 4 && a.neighbours != 8)
    throw ftsim::InputError({"", 0, "--neighbours"}, "--neighbours must be 4 or 8");
  po.tolerance = ftsim::require_finite(a.tolerance, "--tolerance");
  if (given("--tolerance") && !(a.tolerance > 0))
    throw ftsim::InputError({"", 0, "--tolerance"}, "--tolerance must be positive (m)");
  po.bend_radii = a.bend_radii;
  if (a.safety != "edt" && a.safety != "fmm")
    throw ftsim::InputError({"", 0, "--safety"},
                            "--safety must be edt or fmm, found '" + a.safety + "'");
  po.safety = a.safety == "fmm" ? pl::SafetyDistance::fmm : pl::SafetyDistance::edt;
  if (po.method == pl::Method::atfms) {
    if (!given("--heading") || !given("--range"))
      throw ftsim::InputError({"", 0, "--heading"},
                              "--method atfms needs --heading DEG and --range M (and optionally "
                              "--turning-angle DEG, default 30)");
    po.guidance.heading =
        ftsim::require_finite(a.heading_deg, "--heading") * std::numbers::pi / 180.0;
    po.guidance.turning_angle =
        ftsim::require_finite(a.turning_deg, "--turning-angle") * std::numbers::pi / 180.0;
    po.guidance.range = ftsim::require_finite(a.range, "--range");
  } else {
    for (const char* o : {"--heading", "--turning-angle", "--range"})
      if (given(o))
        throw ftsim::InputError({"", 0, o}, std::string(o) + " applies to --method atfms only");
  }
  if (given("--saturation") && (po.method == pl::Method::fmm || po.method == pl::Method::fms))
    throw ftsim::InputError({"", 0, "--saturation"},
                            "--saturation applies to --method tfms and atfms only");
  const pl::Point start = point(a.start, "--start"), goal = point(a.goal, "--goal");
  const pl::PlanResult r = pl::plan(map, start, goal, po);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::ostringstream how;
  how << "Planned by ftsim plan (docs/path_planning.md): method " << pl::method_name(r.method)
      << ", " << (has_map ? "map " + a.map : "bathymetry " + a.bathymetry) << " (" << map.rows
      << " x " << map.cols << " cells of " << map.cell << " m), start " << start.x << ", "
      << start.y << " m, goal " << goal.x << ", " << goal.y << " m";
  if (r.method == pl::Method::tfms || r.method == pl::Method::atfms)
    how << ", saturation " << po.saturation;
  if (r.method == pl::Method::atfms)
    how << ", heading " << a.heading_deg << " deg, turning angle " << a.turning_deg
        << " deg, range " << a.range << " m";
  if (has_bathy) how << ", draft " << a.draft << " m, UKC_min " << a.ukc_min_pct << " %";
  if (r.method != pl::Method::fmm) how << ", safety potential by " << a.safety;
  how << ", FMM order " << a.order << " / " << a.neighbours << " neighbours, Douglas-Peucker "
      << "tolerance " << r.tolerance << " m. Frame: x north, y east (m)";
  const std::string name = a.name.empty() ? pl::method_name(r.method) + "_plan" : a.name;

  nlohmann::json j;
  j["method"] = pl::method_name(r.method);
  j["length_m"] = r.length;
  j["min_clearance_m"] = number_or_null(r.min_clearance);
  j["path_length_m"] = r.path_length;
  j["path_min_clearance_m"] = number_or_null(r.path_min_clearance);
  j["waypoints"] = r.waypoints.size();
  j["cells"] = map.size();
  j["rows"] = map.rows;
  j["cols"] = map.cols;
  j["cell_m"] = map.cell;
  j["time_s"] = secs;
  j["tolerance_m"] = r.tolerance;
  j["saturation"] = po.saturation;
  j["arrival_time"] = r.arrival[map.cell_of(goal)];
  const ftsim::output::OutputDir od(a.out);  // checked, locked, marked (record/safe_output.hpp)
  const std::filesystem::path out(od.path());
  ftsim::io::write_file_atomic((out / "track.xml").string(), pl::track_xml(r, name, how.str()));
  ftsim::io::write_file_atomic((out / "track.csv").string(), pl::track_csv(r, how.str()));
  pl::write_plan_png(map, r, start, goal, (out / "plan.png").string());
  ftsim::io::write_file_atomic((out / "plan.json").string(), j.dump(2) + "\n");
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << pl::method_name(r.method) << ": " << r.waypoints.size() << " waypoints, length "
              << r.length << " m, min clearance " << r.min_clearance << " m, " << map.size()
              << " cells, " << secs << " s -> " << (out / "track.xml").string() << "\n";
  }
}

const ftsim::cli::Registrar reg("plan", [](CLI::App& app) {
  auto a = std::make_shared<PlanArgs>();
  auto* s =
      app.add_subcommand("plan", "Plan a track: FMM, FMS, TFMS, ATFMS (docs/path_planning.md)");
  s->add_option("--map", a->map, "grid map image (dark = obstacle, light = water)");
  s->add_option("--resolution", a->resolution, "metres per pixel of --map");
  s->add_option("--threshold", a->threshold, "grey level below which a pixel is an obstacle (128)");
  s->add_option("--bathymetry", a->bathymetry,
                "bathymetry: ESRI .asc grid, .xyz points, canal-section XML or a scenario XML");
  s->add_option("--draft", a->draft, "ship draft T (m) for the navigability rule");
  s->add_option("--ukc-min", a->ukc_min_pct, "minimum under-keel clearance (% of T, default 0)");
  s->add_option("--squat", a->squat, "squat allowance (m) added to the draft");
  s->add_option("--squat-speed", a->squat_speed_kn,
                "planning speed (kn): Barrass squat C_B V^2/100");
  s->add_option("--cb", a->cb, "block coefficient for --squat-speed");
  s->add_option("--water-level", a->water_level, "water level above datum (m)");
  s->add_option("--time", a->time, "time (s) of a scenario's water-level series");
  s->add_option("--cell", a->cell, "planning cell size (m) for --bathymetry");
  s->add_option("--extent", a->extent, "XMIN,XMAX,YMIN,YMAX (m) for --bathymetry");
  s->add_option("--start", a->start, "start X,Y (m; x north, y east)")->required();
  s->add_option("--goal", a->goal, "goal X,Y (m)")->required();
  s->add_option("--method", a->method, "fmm | fms | tfms | atfms (default tfms)");
  s->add_option("--saturation", a->saturation, "TFMS/ATFMS saturation in [0, 1] (eq. 4.10; 0.8)");
  s->add_option("--heading", a->heading_deg, "ATFMS initial heading (deg from north)");
  s->add_option("--turning-angle", a->turning_deg, "ATFMS turning angle theta_A (deg; 30)");
  s->add_option("--range", a->range, "ATFMS range distance d (m)");
  s->add_option("--safety", a->safety,
                "FMS safety potential: edt (exact distance transform, default) or fmm (march)");
  s->add_option("--order", a->order, "fast marching order 1 or 2 (2)");
  s->add_option("--neighbours", a->neighbours, "stencil 4 or 8 (4)");
  s->add_option("--tolerance", a->tolerance, "Douglas-Peucker tolerance (m; default one cell)");
  s->add_flag("--bend-radii", a->bend_radii, "write bend radii in the track's radius column");
  s->add_option("--name", a->name, "track name (default METHOD_plan)");
  s->add_option("--out,-o", a->out, "output folder")->required();
  s->add_flag("--json", a->json, "print the plan summary as one JSON object");
  s->callback([a, s] { run(*a, *s); });
});

}  // namespace
