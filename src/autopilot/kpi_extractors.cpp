// KPIs of the autopilot runs in `ftsim run` summaries: the performance metrics of thesis 5.10.2
// (mTEI_m, MTE_m, mRI_deg, mRTV_deg, mHEI_deg) for COURSECONTROL, TRACKCONTROL and VOLG_BAAN.
// Course control has no track: its cross-track metrics are null.
#include <cmath>

#include "ftsim/autopilot/metrics.hpp"
#include "ftsim/manoeuvres/kpi_registry.hpp"

namespace ftsim::autopilot {
namespace {

bool has_column(const Trajectory& t, const std::string& name) {
  for (const auto& c : t.columns)
    if (c.name == name) return true;
  return false;
}

nlohmann::json metrics_kpis(const Trajectory& traj, const PilotSpec& spec) {
  nlohmann::json j;
  if (traj.rows.size() < 2 || !has_column(traj, "heading_error")) return j;
  const std::string type = spec.type();
  const bool track = has_column(traj, "cross_track") && type != "COURSECONTROL";
  Trajectory t = traj;
  if (!track) {  // course control: no cross-track error defined
    t.columns.push_back({"cross_track", "m"});
    for (auto& r : t.rows) r.push_back(0.0);
  }
  const PerformanceMetrics m = performance_metrics(t);
  j["mTEI_m"] = track ? nlohmann::json(m.mTEI_m) : nlohmann::json(nullptr);
  j["MTE_m"] = track ? nlohmann::json(m.MTE_m) : nlohmann::json(nullptr);
  j["mRI_deg"] = m.mRI_deg;
  j["mRTV_deg"] = m.mRTV_deg;
  j["mHEI_deg"] = m.mHEI_deg;
  return j;
}

const manoeuvres::KpiRegistrar kCourse("COURSECONTROL", metrics_kpis);
const manoeuvres::KpiRegistrar kTrack("TRACKCONTROL", metrics_kpis);
const manoeuvres::KpiRegistrar kVolgBaan("VOLG_BAAN", metrics_kpis);

}  // namespace
}  // namespace ftsim::autopilot
