#pragma once
// KPI extractors keyed by the autopilot's type_auto: each turns a run's trajectory (and the
// typed spec of the pilot that drove it) into a JSON object of named KPIs with units in the key
// names. Key names are a contract (docs/manoeuvres.md): zigzag first_overshoot_deg,
// second_overshoot_deg, third_overshoot_deg, period_s; turning advance_m, transfer_m,
// tactical_diameter_m; acceleration steady_speed_ms; KPIs the data do not define are null.
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ftsim/core/registry.hpp"
#include "ftsim/pilotfile/pilot_registry.hpp"
#include "ftsim/sim/simulation.hpp"

namespace ftsim::manoeuvres {

using KpiExtractor = std::function<nlohmann::json(const Trajectory& traj, const PilotSpec& spec)>;
using KpiRegistry = Registry<KpiExtractor>;
using KpiRegistrar = Registrar<KpiExtractor>;

/// KPIs for the run's type_auto; an empty object when no extractor is registered for it.
nlohmann::json extract_kpis(const Trajectory& traj, const PilotSpec& spec);

/// The trajectory columns the KPI extractor of the autopilot's type_auto reads (empty = every
/// column: a type this list does not know keeps them all).
std::vector<std::string> kpi_channels(const PilotSpec& spec);

/// A row sink that computes the KPIs of a streamed run: on the fly (turning circle) or from the
/// kpi_channels kept in memory; kpis() after the run (the same JSON as extract_kpis).
class KpiSink : public RowSink {
 public:
  virtual nlohmann::json kpis() = 0;
};
std::unique_ptr<KpiSink> make_kpi_sink(PilotSpecPtr spec);

}  // namespace ftsim::manoeuvres
