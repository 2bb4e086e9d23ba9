#pragma once
// Shared by the run-type subcommands: run a scenario streaming its rows into DIR/trajectory.csv,
// write DIR/summary.json + DIR/events.csv (+ plot.png, + extra files), all inside a fresh
// temporary folder that replaces DIR only when everything was written (record/output_folder.hpp),
// and report on stdout (one JSON object with --json, else a short human-readable summary).
#include <string>
#include <utility>
#include <vector>

#include "ftsim/scenario/scenario.hpp"

namespace ftsim::cli {

struct OutputOptions {
  std::string out_dir;
  bool json = false;
  bool plot = false;
  std::vector<std::vector<std::pair<double, double>>> waterway;  // drawn on the plot
};

/// Run, write, commit, report. `extra` = more (file name, text) pairs for the folder.
void run_and_finish(const Scenario& s, const OutputOptions& opt,
                    const std::vector<std::pair<std::string, std::string>>& extra = {});

}  // namespace ftsim::cli
