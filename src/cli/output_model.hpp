#pragma once
// A run folder (`ftsim run`) or a study folder (`ftsim study`) read back for `ftsim export` (GIS
// layers, gis_export.hpp) and the study report (html_report.hpp): the tracks with the channels a
// chart is styled by, the events, the planned track, the statistics along the route and, for a
// study, its tables. docs/gis.md.
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ftsim/environment/geo_frame.hpp"
#include "ftsim/io/csv.hpp"

namespace ftsim::cli {

struct TrackEvent {
  double t = 0;
  std::string kind, detail;  // bank_contact, grounding, outside_domain; min_ukc (added here)
  double north = 0, east = 0;
  double value = std::numeric_limits<double>::quiet_NaN();  // min_ukc: the UKC (m)
};

struct RunTrack {
  std::string id;         // the case id, or the run folder's name
  std::string departure;  // summary.json start_time ("" if none)
  std::string status, end_reason;
  // Per trajectory row: time (s), position in the local frame (m), the smallest UKC of bow,
  // midship and stern (m) and its gross % of the draft, cross-track error (m, + starboard; NaN
  // without a track pilot), speed (kn), heading (deg), rudder 1 (deg), running distance (m).
  std::vector<double> t, north, east, ukc, ukc_pct, xte, speed_kn, heading_deg, rudder_deg, along;
  std::vector<TrackEvent> events;
  double min_ukc_m = std::numeric_limits<double>::quiet_NaN();
  double max_abs_xte_m = std::numeric_limits<double>::quiet_NaN();
};

/// stats/along_route_Q.csv of a study.
struct RouteStat {
  std::string quantity;  // ukc, cross_track, rudder, current_long, current_lat
  std::string unit;      // from the header
  std::vector<double> from, to, cases, p5, p25, p50, p75, p95, min, max;
};

struct OutputsModel {
  std::string folder, name;
  bool study = false;
  std::string crs;                            // the waterway's CRS ("" = none: a local frame only)
  std::optional<GeoPoint> origin;             // the local frame's origin
  std::vector<double> plan_north, plan_east;  // the planned track (empty without a track pilot)
  std::vector<RunTrack> runs;
  std::vector<RouteStat> along_route;
  io::CsvTable cases, windows;  // a study's cases.csv and stats/windows.csv
  nlohmann::json study_json;    // a study's study.json
};

/// Read `folder`: a study folder (study.json) or a run folder (summary.json and trajectory.csv).
/// InputError naming the folder and what is missing otherwise.
OutputsModel load_outputs(const std::string& folder);

/// Positions along a polyline at running distances (m from its first point; clamped to it).
void along_polyline(const std::vector<double>& north, const std::vector<double>& east,
                    const std::vector<double>& s, std::vector<double>& pn, std::vector<double>& pe);

/// The part of a polyline between running distances s0 < s1 (its vertices inside, and the end
/// points interpolated).
void polyline_part(const std::vector<double>& north, const std::vector<double>& east, double s0,
                   double s1, std::vector<double>& pn, std::vector<double>& pe);

}  // namespace ftsim::cli
