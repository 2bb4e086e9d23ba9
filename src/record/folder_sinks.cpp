#include "ftsim/record/folder_sinks.hpp"

#include <set>

#include "ftsim/core/registry.hpp"
#include "ftsim/record/csv_sink.hpp"

namespace ftsim {

namespace {

using FolderSinkRegistry = Registry<FolderSinkFactory>;

const bool kFolderSinksRegistered = [] {
  auto& r = FolderSinkRegistry::instance();
  r.add("trajectory", [](const OutputFolder& f) -> std::unique_ptr<RowSink> {
    return std::make_unique<CsvSink>(f.file("trajectory.csv"));
  });
  r.add("events", [](const OutputFolder& f) -> std::unique_ptr<RowSink> {
    return std::make_unique<EventCsvSink>(f.file("events.csv"));
  });
  return true;
}();

const FolderSinkRegistry& registry() {
  (void)kFolderSinksRegistered;
  return FolderSinkRegistry::instance();
}

}  // namespace

const std::vector<std::string>& default_folder_sinks() {
  static const std::vector<std::string> names = {"trajectory", "events"};
  return names;
}

std::vector<std::string> folder_sink_names() { return registry().keys(); }

void check_folder_sinks(const std::vector<std::string>& names, const SourceLocation& where) {
  std::set<std::string> seen;
  for (const auto& n : names) {
    (void)registry().get(n, "case file", where);
    if (!seen.insert(n).second) throw InputError(where, "case file '" + n + "' named twice");
  }
}

namespace {
std::vector<std::unique_ptr<RowSink>> make_sinks(const OutputFolder& folder,
                                                 const std::vector<std::string>& names) {
  std::vector<std::unique_ptr<RowSink>> own;
  for (const auto& n : names) own.push_back(registry().get(n, "case file")(folder));
  return own;
}
std::vector<RowSink*> pointers(const std::vector<std::unique_ptr<RowSink>>& own, RowSink* also) {
  std::vector<RowSink*> p;
  for (const auto& s : own) p.push_back(s.get());
  p.push_back(also);  // (TeeSink skips a null entry)
  return p;
}
}  // namespace

FolderSinks::FolderSinks(const OutputFolder& folder, const std::vector<std::string>& names,
                         RowSink* also)
    : FolderSinks(make_sinks(folder, names), also) {}

// The sinks do not move when the vector does: the TeeSink's pointers stay valid.
FolderSinks::FolderSinks(std::vector<std::unique_ptr<RowSink>> own, RowSink* also)
    : TeeSink(pointers(own, also)), own_(std::move(own)) {}

}  // namespace ftsim
