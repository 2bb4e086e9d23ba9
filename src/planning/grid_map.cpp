#include "ftsim/planning/grid_map.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "ftsim/core/error.hpp"
#include "ftsim/core/input_file.hpp"
#include "ftsim/core/path_checks.hpp"
#include "ftsim/core/text.hpp"
#include "ftsim/environment/confined_environment.hpp"
#include "ftsim/environment/depth_field.hpp"
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/environment/environment_spec.hpp"
#include "ftsim/io/png.hpp"
#include "ftsim/io/xml_dialect.hpp"

namespace ftsim::planning {

namespace fs = std::filesystem;

namespace {
// Size limit of a planning grid (map image or bathymetry raster): beyond it a plan takes minutes.
constexpr double kMaxPlanCells = 5e7;
constexpr const char* kMaxPlanCellsText = "5e7";
}  // namespace

bool GridMap::contains(const Point& p) const {
  return p.x >= x0 && p.y >= y0 && p.x <= x0 + static_cast<double>(rows) * cell &&
         p.y <= y0 + static_cast<double>(cols) * cell;
}

std::size_t GridMap::cell_of(const Point& p) const {
  const auto i = std::min(rows - 1, static_cast<std::size_t>(std::max(0.0, (p.x - x0) / cell)));
  const auto j = std::min(cols - 1, static_cast<std::size_t>(std::max(0.0, (p.y - y0) / cell)));
  return index(i, j);
}

GridMap load_image_map(const std::string& path, double resolution, int threshold) {
  if (!(resolution > 0) || !std::isfinite(resolution))
    throw InputError({path, 0, "--resolution"},
                     "resolution must be a positive number of metres "
                     "per pixel");
  if (!paths::exists(path)) throw InputError({path, 0, "--map"}, "map image not found");
  io::GreyImage grey = io::read_png_grey(path);  // PNG through libpng (io/png.hpp)
  const cv::Mat img(grey.height, grey.width, CV_8U, grey.pixels.data());
  if (img.empty()) throw InputError({path, 0, "--map"}, "empty map image");
  if (img.rows < 2 || img.cols < 2)
    throw InputError({path, 0, "--map"}, "map image must be at least 2 x 2 pixels");
  if (static_cast<double>(img.rows) * static_cast<double>(img.cols) > kMaxPlanCells)
    throw InputError({path, 0, "--map"},
                     "map image of " + std::to_string(img.cols) + " x " + std::to_string(img.rows) +
                         " pixels is too large to plan on (more than " + kMaxPlanCellsText +
                         " cells, map size limit): scale the image down and "
                         "give a larger --resolution");
  GridMap m;
  m.rows = static_cast<std::size_t>(img.rows);
  m.cols = static_cast<std::size_t>(img.cols);
  m.cell = resolution;
  m.source = path;
  m.free.assign(m.size(), 0);
  std::size_t n_free = 0;
  for (std::size_t i = 0; i < m.rows; ++i) {
    // Row i (north) is image row rows-1-i: the image's lower-left corner is the origin.
    const auto* row = img.ptr<std::uint8_t>(static_cast<int>(m.rows - 1 - i));
    for (std::size_t j = 0; j < m.cols; ++j) {
      const bool water = row[j] >= threshold;
      m.free[m.index(i, j)] = water;
      n_free += water;
    }
  }
  if (n_free == 0) throw InputError({path, 0, "--map"}, "the map has no navigable (light) pixel");
  return m;
}

double barrass_open_water_squat(double block_coefficient, double speed_ms) {
  const double v_kn = speed_ms / (1852.0 / 3600.0);
  return block_coefficient * v_kn * v_kn / 100.0;
}

GridMap bathymetry_map(const DepthField& field, double water_level, const Extent& e, double cell,
                       const BathymetryMapOptions& opt, const std::string& name) {
  if (!(cell > 0) || !std::isfinite(cell))
    throw InputError({name, 0, "--cell"}, "planning cell size must be positive");
  if (!(e.x_max > e.x_min) || !(e.y_max > e.y_min))
    throw InputError({name, 0, "--extent"}, "empty planning extent");
  GridMap m;
  m.cell = cell;
  m.x0 = e.x_min;
  m.y0 = e.y_min;
  m.rows = static_cast<std::size_t>(std::ceil((e.x_max - e.x_min) / cell));
  m.cols = static_cast<std::size_t>(std::ceil((e.y_max - e.y_min) / cell));
  if (m.rows < 2 || m.cols < 2)
    throw InputError({name, 0, "--cell"},
                     "planning cell too large for the extent (fewer than "
                     "2 x 2 cells)");
  if (static_cast<double>(m.rows) * static_cast<double>(m.cols) > kMaxPlanCells)
    throw InputError({name, 0, "--cell"}, "planning grid of " + std::to_string(m.rows) + " x " +
                                              std::to_string(m.cols) +
                                              " cells is too large (more than " +
                                              kMaxPlanCellsText + "): give a larger --cell");
  m.source = name;
  m.free.assign(m.size(), 0);
  m.depth.assign(m.size(), 0.0);
  // Navigability rule: water depth >= T (1 + UKC_min) + squat.
  const double need = opt.draft * (1.0 + opt.ukc_min) + opt.squat;
  std::size_t n_free = 0;
  for (std::size_t i = 0; i < m.rows; ++i)
    for (std::size_t j = 0; j < m.cols; ++j) {
      const BedQuery q = field.bed(m.x_of(static_cast<double>(i)), m.y_of(static_cast<double>(j)));
      const double h = q.depth + water_level;
      const std::size_t k = m.index(i, j);
      m.depth[k] = q.inside ? h : std::numeric_limits<double>::quiet_NaN();
      m.free[k] = q.inside && h >= need;
      n_free += m.free[k];
    }
  if (n_free == 0)
    throw InputError({name, 0, "--draft"}, "no cell of the bathymetry is navigable: depth " +
                                               std::to_string(need) +
                                               " m needed (draft x (1 + UKC_min) + squat)");
  return m;
}

namespace {

std::string slurp(const std::string& path) {
  return paths::read_input_file(path, paths::kMaxTextInputBytes, "--bathymetry");
}

Extent canal_extent(const CanalSection& c) {
  const CanalSectionSpec& s = c.spec();
  double half = 0;
  if (s.profile_e.empty())
    half = 0.5 * s.bottom_width + s.depth * std::max(s.slope_port, s.slope_starboard);
  else
    for (double e : s.profile_e) half = std::max(half, std::abs(e));
  half *= 1.05;
  Extent e{*std::min_element(s.x.begin(), s.x.end()) - half,
           *std::max_element(s.x.begin(), s.x.end()) + half,
           *std::min_element(s.y.begin(), s.y.end()) - half,
           *std::max_element(s.y.begin(), s.y.end()) + half};
  return e;
}

}  // namespace

GridMap load_bathymetry_map(const std::string& path, const BathymetryMapOptions& opt) {
  if (!(opt.draft > 0) || !std::isfinite(opt.draft))
    throw InputError({path, 0, "--draft"}, "draft must be a positive number of metres");
  if (!(opt.ukc_min >= 0) || !std::isfinite(opt.ukc_min))
    throw InputError({path, 0, "--ukc-min"}, "minimum UKC must be >= 0");
  if (!(opt.squat >= 0) || !std::isfinite(opt.squat))
    throw InputError({path, 0, "--squat"}, "squat allowance must be >= 0");
  if (!paths::exists(path))
    throw InputError({path, 0, "--bathymetry"}, "bathymetry file not found");
  const std::string ext = text::lower(fs::path(path).extension().string());
  const std::string base = fs::path(path).parent_path().string();
  const std::string abs = fs::absolute(path).lexically_normal().string();

  // The typed environment spec (environment/environment_spec.hpp) the depth field and the
  // water level are built from: a grid or points file directly; a canal-section file or a
  // scenario's <environment> through the environment module's (strict) reader.
  EnvironmentSpec spec;
  spec.where = {path, 0, "--bathymetry"};
  const std::string text = slurp(path);
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '<') {
    const io::XmlSection root = io::parse_xml(text, path);
    if (text::lower(root.tag) == "scenario") {
      spec = read_environment(root.require_section("environment"), base);
      if (!spec.bathymetry)
        throw InputError({path, 0, "--bathymetry"},
                         "the scenario's <environment> has no <bathymetry>");
    } else {
      io::XmlSection env, bathy;
      env.tag = "environment";
      env.file = path;
      bathy.tag = "bathymetry";
      bathy.file = path;
      bathy.attributes = {{"type", "canal"}, {"file", abs}};
      env.sections.push_back(bathy);
      spec = read_environment(env, base);
    }
  } else {
    BathymetrySpec b;
    b.file = abs;
    b.where = {path, 0, "--bathymetry"};
    if (ext == ".asc") {
      b.type = "grid";
    } else {
      b.type = "points";
      if (!opt.cell)
        throw InputError({path, 0, "--cell"},
                         "scattered depth points need --cell (the gridding "
                         "and planning cell size)");
      b.cellsize = *opt.cell;
      b.radius = 3.0 * *opt.cell;  // the environment reader's default search radius
    }
    spec.bathymetry = b;
  }
  Particulars ship;
  ship.draft = opt.draft;
  auto e = make_environment(spec, ship);
  auto* ce = dynamic_cast<ConfinedEnvironment*>(e.get());
  if (!ce || !ce->depth) throw InputError({path, 0, "--bathymetry"}, "no depth field");
  const double level = opt.water_level ? *opt.water_level : ce->level(opt.time);

  Extent extent;
  double cell = 0;
  if (const auto* canal = dynamic_cast<const CanalSection*>(ce->depth.get())) {
    extent = canal_extent(*canal);
    const CanalSectionSpec& s = canal->spec();
    double width = s.bottom_width;
    if (!s.profile_e.empty())
      width = *std::max_element(s.profile_e.begin(), s.profile_e.end()) -
              *std::min_element(s.profile_e.begin(), s.profile_e.end());
    cell = width / 12.0;
  } else if (const auto* grid = dynamic_cast<const DepthGrid*>(ce->depth.get())) {
    cell = grid->cell();  // the grid's own domain (a scenario may have moved it into a local frame)
    extent = {grid->north_min(), grid->north_max(), grid->east_min(), grid->east_max()};
  } else {
    if (!opt.extent)
      throw InputError({path, 0, "--extent"},
                       "this depth field has no extent of its own: give "
                       "--extent");
  }
  if (opt.extent) extent = *opt.extent;
  if (opt.cell) cell = *opt.cell;
  return bathymetry_map(*ce->depth, level, extent, cell, opt, path);
}

}  // namespace ftsim::planning
