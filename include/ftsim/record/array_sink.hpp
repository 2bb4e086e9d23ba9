#pragma once
// Keeps every row of a run in one contiguous row-major buffer (rows x columns doubles), so the
// whole trajectory can be handed over as one array without a per-value copy (the Python package
// gives it to NumPy as is). NaN = not defined, as in every sink.
#include <vector>

#include "ftsim/record/record.hpp"

namespace ftsim {

class ArraySink : public RowSink {
 public:
  void begin(const std::vector<Column>& columns) override;
  void row(std::span<const double> values) override;
  const std::vector<Column>& columns() const { return columns_; }
  std::size_t rows() const { return columns_.empty() ? 0 : data_.size() / columns_.size(); }
  /// The buffer, row-major: value (i, j) at [i * columns().size() + j].
  std::vector<double>& data() { return data_; }

 private:
  std::vector<Column> columns_;
  std::vector<double> data_;
};

}  // namespace ftsim
