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

FolderSinks::FolderSinks(const OutputFolder& folder, const std::vector<std::string>& names,
                         RowSink* also)
    : also_(also) {
  for (const auto& n : names) own_.push_back(registry().get(n, "case file")(folder));
}

void FolderSinks::begin(const std::vector<Column>& columns) {
  for (auto& s : own_) s->begin(columns);
  if (also_) also_->begin(columns);
}
void FolderSinks::row(std::span<const double> values) {
  for (auto& s : own_) s->row(values);
  if (also_) also_->row(values);
}
void FolderSinks::event(const Event& e) {
  for (auto& s : own_) s->event(e);
  if (also_) also_->event(e);
}
void FolderSinks::end() {
  for (auto& s : own_) s->end();
  if (also_) also_->end();
}

}  // namespace ftsim
