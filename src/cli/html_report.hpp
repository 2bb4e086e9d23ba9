#pragma once
// The report of a run or study folder in one self-contained HTML page (ftsim study --report,
// ftsim export --report; docs/gis.md): no network, the style inlined, every picture an SVG drawn
// here. Sections (element ids): #track (the tracks on the waterway: the planned track, every
// case, the events), #along-route (UKC and cross-track error along the route: a study's
// percentile bands, a run's own curve), #windows (the departures on a timeline, admissible or
// not, and the windows), #cases (one table row per case), #kpis (distributions of the per-case
// KPIs).
#include <string>

#include "output_model.hpp"

namespace ftsim::cli {

/// The page. `notes`: lines shown at the top (e.g. why there are no GIS layers).
std::string html_report(const OutputsModel& m, const std::vector<std::string>& notes = {});

}  // namespace ftsim::cli
