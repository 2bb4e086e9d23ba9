#pragma once
// A scenario run written to its result folder exactly as `ftsim run --out DIR` writes it, for the
// CLI's run commands and the Python package alike.
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ftsim/record/output_folder.hpp"
#include "ftsim/scenario/run_plan.hpp"

namespace ftsim {

/// Run and write DIR: the rows stream to DIR/trajectory.csv (and to `also`, if given), then
/// summary.json, events.csv and the `extra` (file name, text) files, all in a fresh folder
/// (record/output_folder.hpp) that replaces DIR after `before_commit` (e.g. a plot of the run,
/// given the folder and the run's output) has run. A failed run (RunResult::failure) is written
/// too.
RunOutput run_to_folder(
    const Scenario& s, const std::string& dir, std::shared_ptr<const ShipModel> ship = nullptr,
    RowSink* also = nullptr, const std::vector<std::pair<std::string, std::string>>& extra = {},
    const std::function<void(const OutputFolder&, const RunOutput&)>& before_commit = {});

}  // namespace ftsim
