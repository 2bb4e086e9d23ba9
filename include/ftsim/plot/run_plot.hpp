#pragma once
// PNG plot of a run (OpenCV drawing): the track (north up, east right, equal scale, ship outline
// every few seconds) next to time histories of heading, rudder, speed, yaw rate and propeller
// rate, each panel with axes, ticks, grid and labels.
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ftsim/sim/simulation.hpp"

namespace ftsim::plot {

struct PlotInfo {
  std::string title;                  // top line, e.g. "KVLCC2 - ZIGZAG 20/20 - 15.5 kn"
  std::string subtitle;               // second line (KPIs)
  std::optional<double> lpp, beam;    // ship outline size (m); no outlines if unknown
  std::vector<double> heading_lines;  // reference lines on the heading panel (deg), e.g. +-b
  int width = 1800, height = 1050;    // pixels
  /// Waterway outline (bank toes, waterline edges) as polylines of (x north, y east), drawn under
  /// the track (environment_loader.hpp waterway_outline).
  std::vector<std::vector<std::pair<double, double>>> waterway;
};

/// Title, subtitle and ship size from a summary.json written by ftsim (missing file: defaults).
PlotInfo info_from_summary(const std::string& summary_json_path);
/// The same from a run's summary in memory (what summary.json holds).
PlotInfo info_from_summary(const nlohmann::json& summary);

/// Draw and write the PNG (atomically). The trajectory needs time, x, y and heading columns;
/// panels whose columns are missing are left out. InputError if the track is too short to plot.
void plot_run(const Trajectory& traj, const PlotInfo& info, const std::string& png_path);

/// Measured against simulated (ftsim replay): the two tracks, heading and yaw rate, with the
/// recorded rudder and propeller rate below. `comparison` has the columns of
/// analysis::ReplayResult::comparison (time, x/y/heading/r _measured and _simulated, ...).
void plot_comparison(const Trajectory& comparison, const PlotInfo& info,
                     const std::string& png_path);

}  // namespace ftsim::plot
