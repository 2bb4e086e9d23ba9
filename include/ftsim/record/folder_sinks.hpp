#pragma once
// The files a run folder gets from the run's stream, chosen by name through a registry
// (core/registry.hpp): "trajectory" (trajectory.csv, CsvSink) and "events" (events.csv,
// EventCsvSink); docs/outputs.md. A study chooses them with its `case_files` field (a 10,000-case
// study without trajectory.csv per case); `ftsim run` and a batch write both.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ftsim/core/error.hpp"
#include "ftsim/record/output_folder.hpp"
#include "ftsim/record/record.hpp"

namespace ftsim {

/// Makes the sink writing one file of a run folder.
using FolderSinkFactory = std::function<std::unique_ptr<RowSink>(const OutputFolder&)>;

/// The names every run folder gets unless told otherwise: {"trajectory", "events"}.
const std::vector<std::string>& default_folder_sinks();

/// The registered names, sorted.
std::vector<std::string> folder_sink_names();

/// Check a list of names (unknown: InputError at `where` with the known names and a did-you-mean;
/// a name twice: InputError).
void check_folder_sinks(const std::vector<std::string>& names, const SourceLocation& where = {});

/// The sinks of `names` writing into `folder`, as one sink: a TeeSink over them (in the order
/// named), then `also` if set; it owns the sinks it made.
class FolderSinks : public TeeSink {
 public:
  FolderSinks(const OutputFolder& folder, const std::vector<std::string>& names,
              RowSink* also = nullptr);

 private:
  FolderSinks(std::vector<std::unique_ptr<RowSink>> own, RowSink* also);
  std::vector<std::unique_ptr<RowSink>> own_;
};

}  // namespace ftsim
