#pragma once
// Tide-gauge records (water level at one point against UTC time) and the water-level field they
// give along a route: level(t, x, y) = record(t - lag) + offset, with lag = distance from the
// gauge / celerity (a progressive tidal wave; celerity 0 = no lag, the same level everywhere).
// Readers: NOOS text ('#' header lines with "Position : (lon,lat)" and "Timezone : GMT", then
// "YYYYMMDDhhmm value" lines) and CSV (header "time,level [m]", ISO UTC times).
#include <optional>
#include <string>
#include <vector>

#include "ftsim/environment/geo_frame.hpp"
#include "ftsim/environment/water_level.hpp"

namespace ftsim {

struct GaugeRecord {
  std::string file, location;
  std::optional<GeoPoint> position;  // from the NOOS header, if given
  std::vector<double> times;         // s since 1970 UTC, strictly increasing
  std::vector<double> values;        // m above datum
};

/// NOOS: InputError (file:line) for a line that is neither a comment nor "time value", a
/// time zone other than GMT/UTC, a non-increasing or duplicate time, a non-finite value, or no
/// data. Missing values (-999, -9999, NaN) are left out (they become gaps).
GaugeRecord read_noos(const std::string& path);
/// CSV with columns time (ISO 8601 UTC) and level (m); the same checks.
GaugeRecord read_gauge_csv(const std::string& path);
/// By extension: .noos -> NOOS, .csv -> CSV; anything else is an InputError.
GaugeRecord read_gauge(const std::string& path);

class GaugeWaterLevel : public WaterLevelField {
 public:
  /// `gauge_north/east`: the gauge in the local frame; `celerity` (m/s, 0 = no lag); `max_gap`
  /// (s): asking for a time inside a longer gap of the record is a SimulationError.
  GaugeWaterLevel(GaugeRecord record, double gauge_north, double gauge_east, double celerity,
                  double max_gap);
  LevelQuery at(double t_abs, double x, double y) const override;
  const GaugeRecord& record() const { return r_; }

 private:
  GaugeRecord r_;
  double gx_, gy_, c_, max_gap_;
};

}  // namespace ftsim
