// summary.json of a run (summarize) and the run's folder (write_run_files, write_run).
#include <cmath>
#include <filesystem>

#include "ftsim/autopilot/pilots/heading_pilots.hpp"
#include "ftsim/core/datetime.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/environment/confined_environment.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/manoeuvres/imo_criteria.hpp"
#include "ftsim/record/csv_sink.hpp"
#include "ftsim/record/output_folder.hpp"
#include "ftsim/scenario/run_plan.hpp"

namespace ftsim {

namespace fs = std::filesystem;

namespace {

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

}  // namespace

nlohmann::json summarize(const RunPlan& plan, const RunOutput& o) {
  const Scenario& s = plan.scenario;
  using nlohmann::json;
  const Particulars& p = o.ship->particulars;
  json j;
  j["scenario"] = s.name;
  j["manoeuvre"] = o.manoeuvre;
  j["autopilot_file"] = s.autopilot_file;
  j["ship"] = {{"name", p.name},   {"folder", s.ship},   {"lpp_m", p.lpp},
               {"beam_m", p.beam}, {"draft_m", p.draft}, {"scale", p.scale}};
  j["speed_ms"] = s.speed;
  j["speed_kn"] = units::to_kn(s.speed);
  j["rps"] = o.approach.rps;
  j["rpm"] = units::to_rpm(o.approach.rps);
  j["rps_source"] = o.approach.pitch_ratio ? "shaft_rps (controllable pitch)"
                    : s.rps                ? "given"
                                           : "self-propulsion";
  if (o.approach.pitch_ratio) {
    j["pitch_ratio"] = *o.approach.pitch_ratio;
    j["pitch_ratio_source"] = "self-propulsion";
  }
  j["depth_m"] = finite_or_null(o.depth);
  j["h_over_t"] = finite_or_null(o.depth / p.draft);
  j["ukc_pct"] = finite_or_null(100.0 * (o.depth / p.draft - 1.0));
  j["sinkage_m"] = o.approach.sinkage;
  j["trim_m"] = p.lpp * std::sin(o.approach.trim_angle);
  j["initial_heading_deg"] = units::to_deg(s.heading);
  j["integrator"] = o.config.integrator;
  j["dt_s"] = o.config.dt;
  j["control_period_s"] = o.config.dt * o.config.control_every;
  j["output_period_s"] = o.config.dt * o.config.output_every;
  if (s.start_time) j["start_time"] = format_utc(*s.start_time);
  if (s.water_level_offset != 0) j["water_level_offset_m"] = s.water_level_offset;
  j["status"] = o.result.failure.empty() ? "ok" : "failed";
  if (!o.result.failure.empty()) j["failure"] = o.result.failure;
  j["warnings"] = o.result.warnings;
  for (const auto& [k, v] : o.environment_notes) j["environment"][k] = v;
  j["end_reason"] = o.result.end_reason;
  j["sailed_time_s"] = o.result.sailed_time;
  j["ticks"] = o.result.ticks;
  // KPIs: at the top level (the contract keys, e.g. first_overshoot_deg) and grouped in "kpis".
  for (const auto& [k, v] : o.kpis.items()) j[k] = v;
  j["kpis"] = o.kpis;
  double max_rudder = 35.0;
  for (const auto& r : o.ship->rudders)
    max_rudder = std::min(max_rudder, units::to_deg(r.max_angle));
  // The IMO criteria (MSC.137(76)) are for a steady forward approach: not with the propellers
  // astern (e.g. --rps -1, a ship slowing from its approach speed).
  const bool astern = o.approach.rps < 0;
  if (o.result.failure.empty() && !astern)
    j["imo_criteria"] = manoeuvres::imo_criteria(o.manoeuvre, o.kpis, p.lpp, s.speed, max_rudder);
  if (o.result.failure.empty() && astern) {
    j["imo_criteria"] = json::array();
    j["warnings"].push_back("the approach's propeller rate " + std::to_string(o.approach.rps) +
                            " rps is astern: not a steady forward approach, so no IMO criteria "
                            "(MSC.137(76)) are reported");
  }
  json ev = json::array();
  for (const auto& e : o.result.events)
    ev.push_back(
        {{"t_s", e.t}, {"kind", e.kind}, {"detail", e.detail}, {"x_m", e.x}, {"y_m", e.y}});
  j["events"] = ev;
  // Where the run is on the earth and what it was to follow (ftsim export, docs/gis.md): the
  // waterway's CRS and the local frame's origin (absent: no geographic CRS), the planned track
  // in the local frame.
  json geo = json::object();
  if (const auto* ce = dynamic_cast<const ConfinedEnvironment*>(plan.environment.get());
      ce && !ce->crs.empty() && ce->frame_origin) {
    geo["crs"] = ce->crs;
    geo["frame_origin_lat_deg"] = ce->frame_origin->lat;
    geo["frame_origin_lon_deg"] = ce->frame_origin->lon;
  }
  if (const auto* tc = dynamic_cast<const autopilot::TrackControlSpec*>(plan.pilot.get())) {
    json x = json::array(), y = json::array();
    for (const auto& w : tc->track.points) {
      x.push_back(w.x);
      y.push_back(w.y);
    }
    geo["planned_track"] = {{"x_m", x}, {"y_m", y}};
  }
  if (!geo.empty()) j["geo"] = geo;
  return j;
}

void write_run_files(const RunOutput& out, const std::string& dir, bool events_streamed) {
  if (!out.result.trajectory.columns.empty())
    io::write_trajectory_csv((fs::path(dir) / "trajectory.csv").string(), out.result.trajectory);
  io::write_file_atomic((fs::path(dir) / "summary.json").string(), out.summary.dump(2) + "\n");
  if (events_streamed) return;
  std::string ev = kEventCsvHeader;
  for (const auto& e : out.result.events) append_event_line(ev, e);
  io::write_file_atomic((fs::path(dir) / "events.csv").string(), ev);
}

void write_run(const RunOutput& out, const std::string& dir) {
  OutputFolder folder(dir);
  write_run_files(out, folder.path());
  folder.commit();
}

}  // namespace ftsim
