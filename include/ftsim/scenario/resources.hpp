#pragma once
// Resources: every loaded input a program's runs share — ship models, meshes, ESRI grids,
// gridded point sets, tide-gauge records — each read once, kept until the Resources object is
// destroyed (an explicit lifetime: the CLI command, the study, the calibration or the Python
// object that made it), and handed out read-only to any number of runs and threads. Keys are the
// canonical path (symlinks and `..` resolved) plus the read options, so two spellings of one file
// share one copy. Thread-safe: concurrent requests for one key wait for a single load; a load
// that fails is not kept (the next request tries again and gets the same error).
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include "ftsim/environment/environment_data.hpp"
#include "ftsim/model/ship_model.hpp"

namespace ftsim {

class Resources final : public EnvironmentData {
 public:
  Resources() = default;
  Resources(const Resources&) = delete;
  Resources& operator=(const Resources&) = delete;

  /// The ship of a folder (or ship file), loaded on first use (shipfile/ship_loader.hpp).
  std::shared_ptr<const ShipModel> ship(const std::string& folder);
  /// Use `model` as the ship of `folder` (a ship built or edited in memory, e.g. calibration);
  /// replaces what was there.
  void put_ship(const std::string& folder, std::shared_ptr<const ShipModel> model);

  std::shared_ptr<const MeshData> mesh(const std::string& path,
                                       const MeshReadOptions& opt) override;
  std::shared_ptr<const DepthGrid> esri_grid(const std::string& path,
                                             const GridReadOptions& opt) override;
  std::shared_ptr<const RasterGrid> raster(const std::string& path, const RasterReadOptions& opt,
                                           const SourceLocation& where) override;
  std::shared_ptr<const DepthGrid> xyz_points(const std::string& path, double cell,
                                              double radius) override;
  std::shared_ptr<const GaugeRecord> gauge(const std::string& path) override;

  /// The absolute times (UTC s) the runs of this program will sample, when the caller knows
  /// them (`ftsim run`: the scenario's start to its duration; a study: its earliest departure to
  /// its latest end): meshes are then read for that window only (MeshReadOptions::window_from,
  /// issue 23 item 6). Set before the first mesh is read; the default is every frame.
  void set_time_window(double from, double to);
  std::optional<std::pair<double, double>> time_window() const;

  /// How many files of each kind were read so far (a request served from memory is no load).
  struct Loads {
    int ships = 0, meshes = 0, grids = 0, gauges = 0;
  };
  Loads loads() const;

 private:
  struct Slot;
  /// The value under `key`, made by `load` once (outside the lock; other callers of the same key
  /// wait for it). `counter` counts the loads.
  std::shared_ptr<const void> get(const std::string& key, int Loads::*counter,
                                  const std::function<std::shared_ptr<const void>()>& load);

  mutable std::mutex mu_;
  std::map<std::string, std::shared_ptr<Slot>> slots_;
  Loads loads_;
  std::optional<std::pair<double, double>> window_;
};

/// The canonical form of a path for keys: absolute, symlinks and `..` resolved where the file
/// exists (else lexically normalised).
std::string canonical_key(const std::string& path);

}  // namespace ftsim
