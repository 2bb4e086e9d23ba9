#pragma once
// `ftsim regression --records DIR --ship DIR [--junit FILE] [--json]` (regression_records.cpp).
#include <string>

namespace ftsim::cli {

/// Run every record of the folder against the ship; the table (or JSON) on stdout, JUnit XML to
/// `junit` when given. Returns the exit code: 0 all within tolerance, 4 some case failed.
int records_regression(const std::string& dir, const std::string& ship_dir,
                       const std::string& junit, bool json);

}  // namespace ftsim::cli
