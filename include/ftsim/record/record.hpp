#pragma once
// Record types of a run: named output columns, events, the in-memory trajectory, and the row
// sinks a run streams its rows to as they are produced (docs/architecture.md: record/ sits below
// sim/, so the run loop, readers and writers share these types without a cycle).
//
// A run calls begin(columns) once, row(values) for every recorded row (values.size() ==
// columns.size(); NaN = not defined), event(e) for every event as it happens (grounding, bank
// contact, the pilot's events; between rows, possibly at the start before any row), and end()
// when it finished normally. A sink that is
// destroyed without end() (the run threw) discards what it wrote.
#include <span>
#include <string>
#include <vector>

namespace ftsim {

/// A named output column with its unit, e.g. {"cross_track", "m"}.
struct Column {
  std::string name;
  std::string unit;
};

/// A recorded event: grounding, bank contact, track end, ...
struct Event {
  double t = 0;
  std::string kind;
  std::string detail;
  double x = 0, y = 0;
};

/// Every recorded row in memory (tests, plots, small runs). Row-major.
struct Trajectory {
  std::vector<Column> columns;
  std::vector<std::vector<double>> rows;
  std::size_t col(const std::string& name) const;  // index; SimulationError if missing
  bool has(const std::string& name) const;
  std::vector<double> series(const std::string& name) const;
};

class RowSink {
 public:
  virtual ~RowSink() = default;
  virtual void begin(const std::vector<Column>& columns) = 0;
  virtual void row(std::span<const double> values) = 0;
  virtual void event(const Event& e) { (void)e; }
  virtual void end() {}
};

/// Keeps the rows in a Trajectory: all columns, or only the named ones (in the order named;
/// names the run does not produce are skipped), so a caller can keep a few channels of a long run.
class TrajectorySink : public RowSink {
 public:
  TrajectorySink() = default;
  explicit TrajectorySink(std::vector<std::string> channels)
      : channels_(std::move(channels)), select_(true) {}
  void begin(const std::vector<Column>& columns) override;
  void row(std::span<const double> values) override;
  Trajectory& trajectory() { return traj_; }
  Trajectory take() { return std::move(traj_); }

 private:
  std::vector<std::string> channels_;
  bool select_ = false;
  std::vector<std::size_t> index_;
  Trajectory traj_;
};

/// Forwards every call to several sinks (null entries are skipped).
class TeeSink : public RowSink {
 public:
  explicit TeeSink(std::vector<RowSink*> sinks) : sinks_(std::move(sinks)) {}
  void begin(const std::vector<Column>& columns) override;
  void row(std::span<const double> values) override;
  void event(const Event& e) override;
  void end() override;

 private:
  std::vector<RowSink*> sinks_;
};

}  // namespace ftsim
