#pragma once
// Statistics of a study (thesis 7.7.3.3, Figs. 7.57-7.63): per case the minimum gross UKC (7.2)
// with where and when, cross-track error, rudder and currents, binned along the running distance;
// across cases their percentiles (5/25/50/75/95, min, max) against running distance and against
// departure time, and the admissible departure windows of a UKC rule.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ftsim/study/study.hpp"

namespace ftsim::study {

/// The record of one completed case (case.json): parameters, KPIs, per-case statistics and the
/// per-bin values along the running distance.
nlohmann::json case_record(const RunOutput& out, const Case& c, double bin);

/// Write DIR/cases.csv, DIR/study.json and DIR/stats/ from the plan and the case records (in plan
/// order); returns study.json.
nlohmann::json write_statistics(const std::string& dir, const nlohmann::json& plan,
                                const std::vector<nlohmann::json>& records,
                                std::optional<double> ukc_min_pct);

/// Linear-interpolation percentile (q in [0, 1]) of unsorted values (not empty).
double percentile(std::vector<double> v, double q);

}  // namespace ftsim::study
