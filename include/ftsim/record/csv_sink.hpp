#pragma once
// Trajectory CSV, streamed: a header of "name [unit]" cells, then one line per row. Numbers are
// written with std::to_chars in the shortest form that reads back to the same double (bit
// identical), NaN as an empty cell, infinities as inf / -inf. The file is written under a
// temporary name next to the target ("<path>.part") and renamed into place by end(); a sink
// destroyed before end() removes the partial file. Write failures throw OutputError.
#include <cstdio>
#include <string>

#include "ftsim/record/record.hpp"

namespace ftsim {

/// Append the shortest round-trip text of v to out (empty for NaN).
void append_number(std::string& out, double v);

/// The events.csv header and one event's line: t [s], kind, detail (',' and newlines replaced by
/// ';': one line per event, no quoting), x [m], y [m]; numbers as append_number.
inline constexpr const char* kEventCsvHeader = "t [s],kind,detail,x [m],y [m]\n";
void append_event_line(std::string& out, const Event& e);

/// events.csv of a run, from the events streamed to it (rows are ignored): written at end()
/// through a temporary file and a rename (output::write_file); nothing without end().
class EventCsvSink : public RowSink {
 public:
  explicit EventCsvSink(std::string path) : path_(std::move(path)), text_(kEventCsvHeader) {}
  void begin(const std::vector<Column>&) override {}
  void row(std::span<const double>) override {}
  void event(const Event& e) override { append_event_line(text_, e); }
  void end() override;

 private:
  std::string path_, text_;
};

class CsvSink : public RowSink {
 public:
  explicit CsvSink(std::string path);
  ~CsvSink() override;
  CsvSink(const CsvSink&) = delete;
  CsvSink& operator=(const CsvSink&) = delete;
  void begin(const std::vector<Column>& columns) override;
  void row(std::span<const double> values) override;
  void end() override;
  const std::string& path() const { return path_; }

 private:
  void flush();
  std::string path_, part_;
  std::FILE* f_ = nullptr;
  std::string buf_;       // fixed size; rows are formatted straight into it
  std::size_t used_ = 0;  // bytes of buf_ not yet written
};

}  // namespace ftsim
