#pragma once
// The composite environment of a run: a depth field (constant, grid, canal section), a water
// level (constant or series), a current field (uniform, series, grid), uniform wind and the
// water density. Samples the depth at midship, bow and stern, the banks (keel-level bank lines,
// toes and a lateral depth profile for bank-force models) and the current with its material rate.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ftsim/environment/current_field.hpp"
#include "ftsim/environment/depth_field.hpp"
#include "ftsim/environment/environment.hpp"
#include "ftsim/environment/geo_frame.hpp"
#include "ftsim/environment/series.hpp"
#include "ftsim/environment/water_level.hpp"

namespace ftsim {

class ConfinedEnvironment : public Environment {
 public:
  std::shared_ptr<const DepthField> depth;  // required (shared read-only: grids, meshes)
  double water_level = 0.0;                 // constant level above datum (m), if no series
  TimeSeries water_level_series;            // channel 0 = level (m); overrides the constant
  std::unique_ptr<CurrentField> current;    // may be null = no current
  double wind_speed = 0.0;
  double wind_from = 0.0;
  double rho = 1025.0;
  bool bank_profile = true;  // fill BankSample's lateral depth profile
  /// Lateral extent of the bank search and profile, in ship breadths.
  double bank_range_beams = 10.0;

  /// A water level in space and absolute time (mesh frames or a tide gauge): overrides the
  /// constant and the series; evaluated at bow, midship and stern at time epoch + t.
  std::shared_ptr<const WaterLevelField> level_field;
  double epoch = 0.0;         // absolute time (UTC s since 1970) of simulation time 0
  double level_offset = 0.0;  // added to every water level (m), e.g. a study's sweep

  /// What the run's summary must say about the waterway data (e.g. "crs_operation", the PROJ
  /// operations that placed a mesh; "bed_rule"), and warnings about it (frames too far apart).
  std::vector<std::pair<std::string, std::string>> notes;
  std::vector<std::string> warnings;
  /// The geographic reference of the local frame, from the bathymetry mesh: its CRS ("EPSG:28992";
  /// "" when the waterway has none, e.g. crs="local" or an analytic channel) and the frame's
  /// origin. summary.json's "geo" (ftsim export, docs/gis.md).
  std::string crs;
  std::optional<GeoPoint> frame_origin;

  double level(double t) const;
  void sample_into(double t, const Vec6& eta, const Vec6& nu, const Particulars& ship,
                   const SampleNeeds& needs, EnvironmentSample& out) const override;
};

}  // namespace ftsim
