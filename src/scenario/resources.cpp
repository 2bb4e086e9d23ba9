#include "ftsim/scenario/resources.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>

#include "ftsim/shipfile/ship_loader.hpp"

namespace ftsim {

namespace fs = std::filesystem;

std::string canonical_key(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? fs::absolute(path).lexically_normal().string() : p.string();
}

struct Resources::Slot {
  std::shared_future<std::shared_ptr<const void>> value;
};

std::shared_ptr<const void> Resources::get(
    const std::string& key, int Loads::*counter,
    const std::function<std::shared_ptr<const void>()>& load) {
  std::promise<std::shared_ptr<const void>> made;
  std::shared_ptr<Slot> slot;
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto& s = slots_[key];
    if (s) {
      slot = s;
    } else {
      s = std::make_shared<Slot>();
      s->value = made.get_future().share();
    }
  }
  if (slot) return slot->value.get();  // loaded, or being loaded by another thread
  try {
    auto v = load();
    {
      std::lock_guard<std::mutex> lock(mu_);
      ++(loads_.*counter);
    }
    made.set_value(v);
    return v;
  } catch (...) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      slots_.erase(key);  // not kept: a later request tries again
    }
    made.set_exception(std::current_exception());
    throw;
  }
}

std::shared_ptr<const ShipModel> Resources::ship(const std::string& folder) {
  return std::static_pointer_cast<const ShipModel>(
      get("ship|" + canonical_key(folder), &Loads::ships, [&] { return load_ship(folder); }));
}

void Resources::put_ship(const std::string& folder, std::shared_ptr<const ShipModel> model) {
  auto s = std::make_shared<Slot>();
  std::promise<std::shared_ptr<const void>> p;
  p.set_value(std::move(model));
  s->value = p.get_future().share();
  std::lock_guard<std::mutex> lock(mu_);
  slots_["ship|" + canonical_key(folder)] = std::move(s);
}

void Resources::set_time_window(double from, double to) {
  if (!(from <= to)) throw InputError("time window: need from <= to");
  std::lock_guard<std::mutex> lock(mu_);
  window_ = std::make_pair(from, to);
}

std::optional<std::pair<double, double>> Resources::time_window() const {
  std::lock_guard<std::mutex> lock(mu_);
  return window_;
}

std::shared_ptr<const MeshData> Resources::mesh(const std::string& path,
                                                const MeshReadOptions& given) {
  MeshReadOptions opt = given;
  if (const auto w = time_window(); w && !opt.windowed()) {
    opt.window_from = w->first;
    opt.window_to = w->second;
  }
  char window[80] = "";
  if (opt.windowed())
    std::snprintf(window, sizeof window, "%.17g,%.17g", opt.window_from, opt.window_to);
  char org[64] = "";
  if (opt.origin) std::snprintf(org, sizeof org, "%.10f,%.10f", opt.origin->lat, opt.origin->lon);
  char draft[32] = "";  // the current over the draft depends on it (MeshReadOptions::draft)
  if (std::isfinite(opt.draft)) std::snprintf(draft, sizeof draft, "%.17g", opt.draft);
  const std::string key =
      "mesh|" + canonical_key(path) + "|" + opt.format + "|" + opt.crs + "|" + org + "|" +
      opt.bed_variable + "|" + opt.bed_positive + "|" + opt.level_variable + "|" +
      opt.total_depth_variable + "|" + opt.u_variable + "|" + opt.v_variable + "|" +
      opt.speed_variable + "|" + opt.direction_variable + "|" + opt.direction_convention + "|" +
      std::to_string(opt.bedlevtype) + "|" + std::to_string(opt.reference_time) + "|" +
      opt.current_depth + "|" + draft + "|" + window;
  return std::static_pointer_cast<const MeshData>(
      get(key, &Loads::meshes, [&] { return load_mesh(path, opt); }));
}

std::shared_ptr<const DepthGrid> Resources::esri_grid(const std::string& path,
                                                      const GridReadOptions& opt) {
  char o[96];
  std::snprintf(o, sizeof o, "%.17g,%.17g,%d", opt.origin_north, opt.origin_east,
                opt.elevation ? 1 : 0);
  return std::static_pointer_cast<const DepthGrid>(
      get("grid|" + canonical_key(path) + "|" + o, &Loads::grids,
          [&] { return std::shared_ptr<const DepthGrid>(load_esri_ascii(path, opt)); }));
}

std::shared_ptr<const RasterGrid> Resources::raster(const std::string& path,
                                                    const RasterReadOptions& opt,
                                                    const SourceLocation& where) {
  char o[160] = "";
  std::snprintf(o, sizeof o, "%d,%d,%.17g,%.17g", opt.band, opt.elevation ? 1 : 0, opt.origin_north,
                opt.origin_east);
  char org[64] = "";
  if (opt.origin) std::snprintf(org, sizeof org, "%.10f,%.10f", opt.origin->lat, opt.origin->lon);
  return std::static_pointer_cast<const RasterGrid>(
      get("raster|" + canonical_key(path) + "|" + opt.crs + "|" + o + "|" + org, &Loads::grids,
          [&] { return load_raster(path, opt, where); }));
}

std::shared_ptr<const DepthGrid> Resources::xyz_points(const std::string& path, double cell,
                                                       double radius) {
  char o[64];
  std::snprintf(o, sizeof o, "%.17g,%.17g", cell, radius);
  return std::static_pointer_cast<const DepthGrid>(
      get("points|" + canonical_key(path) + "|" + o, &Loads::grids,
          [&] { return std::shared_ptr<const DepthGrid>(load_xyz_points(path, cell, radius)); }));
}

std::shared_ptr<const GaugeRecord> Resources::gauge(const std::string& path) {
  return std::static_pointer_cast<const GaugeRecord>(
      get("gauge|" + canonical_key(path), &Loads::gauges,
          [&] { return std::make_shared<const GaugeRecord>(read_gauge(path)); }));
}

Resources::Loads Resources::loads() const {
  std::lock_guard<std::mutex> lock(mu_);
  return loads_;
}

}  // namespace ftsim
