#include "ftsim/environment/tide_gauge.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "ftsim/core/datetime.hpp"
#include "ftsim/core/input_file.hpp"
#include "ftsim/core/text.hpp"
#include "ftsim/io/xml_dialect.hpp"

namespace ftsim {

namespace {

bool missing(double v) { return !std::isfinite(v) || v <= -999.0 || v >= 999.0; }

using text::trim;

void push(GaugeRecord& r, double t, double v, const SourceLocation& w) {
  if (!r.times.empty() && !(t > r.times.back()))
    throw InputError(
        w, "time " + format_utc(t) + " is not after the previous " + format_utc(r.times.back()));
  r.times.push_back(t);
  r.values.push_back(v);
}

}  // namespace

GaugeRecord read_noos(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError({path, 0, ""}, "tide-gauge file not found");
  paths::check_input_size(path);
  GaugeRecord r;
  r.file = path;
  std::string line;
  int ln = 0;
  while (std::getline(in, line)) {
    ++ln;
    const SourceLocation w{path, ln, ""};
    const std::string t = trim(line);
    if (t.empty()) continue;
    if (t[0] == '#') {
      const auto colon = t.find(':');
      if (colon == std::string::npos) continue;
      const std::string key = text::lower(trim(t.substr(1, colon - 1)));
      const std::string val = trim(t.substr(colon + 1));
      if (key == "location") r.location = val;
      if (key == "position") {
        double lon, lat;
        if (std::sscanf(val.c_str(), "(%lf,%lf)", &lon, &lat) != 2)
          throw InputError(w, "cannot read the position '" + val + "' (expected (lon,lat))");
        r.position = GeoPoint{lat, lon};
      }
      if (key == "timezone" && text::lower(val) != "gmt" && text::lower(val) != "utc" &&
          text::lower(val) != "gmt+0" && text::lower(val) != "utc+0")
        throw InputError(w, "time zone '" + val + "' (ftsim reads GMT/UTC records only)");
      continue;
    }
    std::istringstream ss(t);
    std::string stamp, value, extra;
    ss >> stamp >> value;
    if (stamp.empty() || value.empty() || (ss >> extra))
      throw InputError(w, "expected 'YYYYMMDDhhmm value', found '" + t + "'");
    if (stamp.size() != 12 && stamp.size() != 14)
      throw InputError(w, "time stamp '" + stamp + "' is not YYYYMMDDhhmm");
    const double time = parse_utc(stamp, w);
    const double v = io::parse_real(value, w);
    if (missing(v)) continue;
    push(r, time, v, w);
  }
  if (r.times.size() < 2) throw InputError({path, 0, ""}, "fewer than two water levels");
  return r;
}

GaugeRecord read_gauge_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError({path, 0, ""}, "tide-gauge file not found");
  paths::check_input_size(path);
  GaugeRecord r;
  r.file = path;
  std::string line;
  int ln = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++ln;
    const SourceLocation w{path, ln, ""};
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto comma = t.find(',');
    if (comma == std::string::npos || t.find(',', comma + 1) != std::string::npos)
      throw InputError(w, "expected two columns 'time,level', found '" + t + "'");
    const std::string a = trim(t.substr(0, comma)), b = trim(t.substr(comma + 1));
    if (!header) {
      if (text::lower(a) != "time" || (text::lower(b) != "level [m]" && text::lower(b) != "level"))
        throw InputError(w, "header must be 'time,level [m]', found '" + t + "'");
      header = true;
      continue;
    }
    const double time = parse_utc(a, w);
    const double v = io::parse_real(b, w);
    if (missing(v)) continue;
    push(r, time, v, w);
  }
  if (r.times.size() < 2) throw InputError({path, 0, ""}, "fewer than two water levels");
  return r;
}

GaugeRecord read_gauge(const std::string& path) {
  const std::string ext = text::lower(std::filesystem::path(path).extension().string());
  if (ext == ".noos") return read_noos(path);
  if (ext == ".csv") return read_gauge_csv(path);
  throw InputError({path, 0, ""}, "unknown tide-gauge format '" + ext + "' (known: .noos, .csv)");
}

ChannelAxis::ChannelAxis(std::vector<double> x, std::vector<double> y, const SourceLocation& where)
    : x_(std::move(x)), y_(std::move(y)) {
  if (x_.size() != y_.size() || x_.size() < 2)
    throw InputError(where, "a channel axis needs at least 2 points (x, y)");
  s_.assign(1, 0.0);
  for (std::size_t i = 1; i < x_.size(); ++i) {
    const double d = std::hypot(x_[i] - x_[i - 1], y_[i] - y_[i - 1]);
    if (!(d > 0) || !std::isfinite(d))
      throw InputError(where, "channel axis: points " + std::to_string(i) + " and " +
                                  std::to_string(i + 1) + " coincide (or are not numbers)");
    s_.push_back(s_.back() + d);
  }
}

double ChannelAxis::chainage(double x, double y) const {
  double best = std::numeric_limits<double>::infinity(), s = 0;
  for (std::size_t i = 0; i + 1 < x_.size(); ++i) {
    const double dx = x_[i + 1] - x_[i], dy = y_[i + 1] - y_[i];
    const double len2 = dx * dx + dy * dy;
    const double u = std::clamp(((x - x_[i]) * dx + (y - y_[i]) * dy) / len2, 0.0, 1.0);
    const double px = x_[i] + u * dx - x, py = y_[i] + u * dy - y;
    const double d2 = px * px + py * py;
    if (d2 < best) {
      best = d2;
      s = s_[i] + u * (s_[i + 1] - s_[i]);
    }
  }
  return s;
}

GaugeWaterLevel::GaugeWaterLevel(GaugeRecord record, double gauge_north, double gauge_east,
                                 double celerity, double max_gap, ChannelAxis axis)
    : r_(std::move(record)),
      gx_(gauge_north),
      gy_(gauge_east),
      c_(celerity),
      max_gap_(max_gap),
      axis_(std::move(axis)) {
  if (!axis_.empty()) gauge_s_ = axis_.chainage(gx_, gy_);
  if (!(celerity >= 0) || !std::isfinite(celerity))
    throw InputError({r_.file, 0, ""}, "tidal celerity must be >= 0 m/s (0 = no lag)");
  if (!(max_gap > 0)) throw InputError({r_.file, 0, ""}, "max_gap must be positive");
}

double GaugeWaterLevel::lag(double x, double y) const {
  if (!(c_ > 0)) return 0.0;
  const double dist =
      axis_.empty() ? std::hypot(x - gx_, y - gy_) : std::abs(axis_.chainage(x, y) - gauge_s_);
  return dist / c_;
}

LevelQuery GaugeWaterLevel::at(double t_abs, double x, double y) const {
  // A progressive tidal wave: the level here is the gauge's of lag = distance / celerity ago.
  const double lag = this->lag(x, y);
  const double t = t_abs - lag;
  const auto& ts = r_.times;
  if (!(t >= ts.front()) || !(t <= ts.back()))
    throw SimulationError("time " + format_utc(t) + " (lag " + std::to_string(lag) +
                          " s) is outside the tide record of " + r_.file + " (" +
                          format_utc(ts.front()) + " .. " + format_utc(ts.back()) + ")");
  const auto it = std::upper_bound(ts.begin(), ts.end(), t);
  const std::size_t k1 =
      std::min<std::size_t>(static_cast<std::size_t>(it - ts.begin()), ts.size() - 1);
  const std::size_t k0 = k1 - 1;
  const double span = ts[k1] - ts[k0];
  if (span > max_gap_)
    throw SimulationError("time " + format_utc(t) + " falls in a gap of " +
                          std::to_string(span / 60) + " min in the tide record of " + r_.file);
  const double w = (t - ts[k0]) / span;
  return {true, (1 - w) * r_.values[k0] + w * r_.values[k1]};
}

}  // namespace ftsim
