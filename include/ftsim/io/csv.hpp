#pragma once
// CSV output. Every header cell carries its unit: "heading [deg]". Files are written to a
// temporary name beside it and renamed on success (record/safe_output.hpp: the one safe writer,
// which also refuses devices, FIFOs, sockets and symbolic links), so a failed run never leaves half
// a file; failures throw OutputError (core/output_error.hpp). Numbers: shortest round-trip text. A
// run streams its rows through record/csv_sink.hpp instead of building the text in memory.
#include <string>
#include <vector>

#include "ftsim/record/record.hpp"

namespace ftsim::io {

/// Write text to `path` atomically (temp file + rename). Creates parent folders. OutputError.
void write_file_atomic(const std::string& path, const std::string& text);

std::string trajectory_csv(const Trajectory& traj);
void write_trajectory_csv(const std::string& path, const Trajectory& traj);

/// Read a CSV written by write_trajectory_csv (or any header + numeric rows; '#' lines skipped).
Trajectory read_trajectory_csv(const std::string& path);

/// A plain numeric CSV table with a header row (used for shared/data files). '#' lines skipped.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::string file;
  std::size_t col(const std::string& name) const;  // InputError if missing
  double number(std::size_t row, const std::string& name) const;
};
CsvTable read_csv(const std::string& path);

}  // namespace ftsim::io
