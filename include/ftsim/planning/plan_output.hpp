#pragma once
// Writing a plan: the waypoint track in the format TRACKCONTROL reads (docs/track_format.md:
// the XML dialect with table "waypoints", columns x, y, radius in metres; or the plain CSV), and
// a picture of the map, the speed map, the arrival time and the path (OpenCV PNG).
#include <string>

#include "ftsim/planning/planner.hpp"

namespace ftsim::planning {

/// The track as an XML document (read back by autopilot::read_track). `comment` goes in a
/// header comment (how the track was planned).
std::string track_xml(const PlanResult& r, const std::string& name, const std::string& comment);
/// The track as plain CSV (`x [m],y [m],radius [m]`).
std::string track_csv(const PlanResult& r, const std::string& comment);
/// Four panels (map, speed map, arrival time, path over the map), x (north) up, y (east) right.
void write_plan_png(const GridMap& map, const PlanResult& r, const Point& start, const Point& goal,
                    const std::string& path);

}  // namespace ftsim::planning
