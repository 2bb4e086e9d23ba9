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
