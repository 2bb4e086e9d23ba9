#include "ftsim/record/record.hpp"

#include "ftsim/core/error.hpp"

namespace ftsim {

std::size_t Trajectory::col(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i].name == name) return i;
  throw SimulationError("trajectory has no column '" + name + "'");
}

bool Trajectory::has(const std::string& name) const {
  for (const auto& c : columns)
    if (c.name == name) return true;
  return false;
}

std::vector<double> Trajectory::series(const std::string& name) const {
  const std::size_t c = col(name);
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& r : rows) out.push_back(r[c]);
  return out;
}

void TrajectorySink::begin(const std::vector<Column>& columns) {
  traj_ = Trajectory{};
  index_.clear();
  if (!select_) {
    traj_.columns = columns;
    return;
  }
  for (const auto& name : channels_)
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i].name == name) {
        index_.push_back(i);
        traj_.columns.push_back(columns[i]);
        break;
      }
}

void TrajectorySink::row(std::span<const double> values) {
  if (!select_) {
    traj_.rows.emplace_back(values.begin(), values.end());
    return;
  }
  std::vector<double> r(index_.size());
  for (std::size_t k = 0; k < index_.size(); ++k) r[k] = values[index_[k]];
  traj_.rows.push_back(std::move(r));
}

void TeeSink::begin(const std::vector<Column>& columns) {
  for (auto* s : sinks_)
    if (s) s->begin(columns);
}
void TeeSink::row(std::span<const double> values) {
  for (auto* s : sinks_)
    if (s) s->row(values);
}
void TeeSink::event(const Event& e) {
  for (auto* s : sinks_)
    if (s) s->event(e);
}
void TeeSink::end() {
  for (auto* s : sinks_)
    if (s) s->end();
}

}  // namespace ftsim
