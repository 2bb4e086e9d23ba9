#include "ftsim/record/array_sink.hpp"

namespace ftsim {

void ArraySink::begin(const std::vector<Column>& columns) {
  columns_ = columns;
  data_.clear();
}

void ArraySink::row(std::span<const double> values) {
  data_.insert(data_.end(), values.begin(), values.end());
}

}  // namespace ftsim
