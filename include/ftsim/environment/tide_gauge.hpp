#pragma once
// Tide-gauge records (water level at one point against UTC time) and the water-level field they
// give along a route: level(t, x, y) = record(t - lag) + offset, with lag = distance from the
// gauge / celerity (a progressive tidal wave; celerity 0 = no lag, the same level everywhere).
// The distance is measured along a channel axis (a polyline: |chainage of the point's closest
// point on the axis - chainage of the gauge's|), or, only when asked for, in a straight line.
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

/// A polyline in the local frame (x north, y east, m) and the chainage along it.
class ChannelAxis {
 public:
  ChannelAxis() = default;
  /// At least 2 points, no zero-length segment: InputError at `where` otherwise.
  ChannelAxis(std::vector<double> x, std::vector<double> y, const SourceLocation& where);
  bool empty() const { return x_.empty(); }
  /// Chainage (m from the first point) of the point of the axis closest to (x, y).
  double chainage(double x, double y) const;
  double length() const { return s_.empty() ? 0.0 : s_.back(); }

 private:
  std::vector<double> x_, y_, s_;
};

class GaugeWaterLevel : public WaterLevelField {
 public:
  /// `gauge_north/east`: the gauge in the local frame; `celerity` (m/s, 0 = no lag); `max_gap`
  /// (s): asking for a time inside a longer gap of the record is a SimulationError. `axis`: the
  /// distance for the lag along it; empty = the straight line to the gauge.
  GaugeWaterLevel(GaugeRecord record, double gauge_north, double gauge_east, double celerity,
                  double max_gap, ChannelAxis axis = {});
  /// The lag (s) at (x, y).
  double lag(double x, double y) const;
  LevelQuery at(double t_abs, double x, double y) const override;
  const GaugeRecord& record() const { return r_; }

 private:
  GaugeRecord r_;
  double gx_, gy_, c_, max_gap_;
  ChannelAxis axis_;
  double gauge_s_ = 0;  // the gauge's chainage on the axis
};

}  // namespace ftsim
