#include "ftsim/io/csv.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ftsim/core/error.hpp"
#include "ftsim/core/input_file.hpp"
#include "ftsim/core/output_error.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/record/csv_sink.hpp"
#include "ftsim/record/safe_output.hpp"

namespace ftsim::io {

void write_file_atomic(const std::string& path, const std::string& text) {
  output::write_file(path, text);  // the one safe writer (record/safe_output.hpp)
}

std::string trajectory_csv(const Trajectory& traj) {
  std::string s;
  s.reserve(traj.rows.size() * traj.columns.size() * 14 + 256);
  for (std::size_t i = 0; i < traj.columns.size(); ++i) {
    if (i) s += ',';
    s += traj.columns[i].name + " [" + traj.columns[i].unit + "]";
  }
  s += '\n';
  for (const auto& r : traj.rows) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (i) s += ',';
      append_number(s, r[i]);  // shortest round-trip (record/csv_sink.hpp)
    }
    s += '\n';
  }
  return s;
}

void write_trajectory_csv(const std::string& path, const Trajectory& traj) {
  write_file_atomic(path, trajectory_csv(traj));
}

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
    out.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}
}  // namespace

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError({path, 0, ""}, "cannot open file");
  paths::check_input_size(path);
  CsvTable t;
  t.file = path;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#' || line == "\r") continue;
    auto cells = split(line);
    if (t.header.empty()) {
      t.header = cells;
      continue;
    }
    if (cells.size() != t.header.size())
      throw InputError({path, lineno, ""}, "row has " + std::to_string(cells.size()) +
                                               " cells, header has " +
                                               std::to_string(t.header.size()));
    t.rows.push_back(cells);
  }
  if (t.header.empty()) throw InputError({path, 0, ""}, "empty CSV file");
  return t;
}

std::size_t CsvTable::col(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  throw InputError({file, 0, ""}, "missing column '" + name + "'");
}

double CsvTable::number(std::size_t row, const std::string& name) const {
  return parse_real(rows.at(row).at(col(name)),
                    {file, 0, "row " + std::to_string(row + 1) + ", column '" + name + "'"});
}

Trajectory read_trajectory_csv(const std::string& path) {
  CsvTable t = read_csv(path);
  Trajectory tr;
  for (const auto& h : t.header) {
    Column c;
    const auto lb = h.find(" [");
    if (lb != std::string::npos && h.back() == ']') {
      c.name = h.substr(0, lb);
      c.unit = h.substr(lb + 2, h.size() - lb - 3);
    } else {
      c.name = h;
    }
    tr.columns.push_back(c);
  }
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    std::vector<double> row;
    for (std::size_t i = 0; i < t.rows[r].size(); ++i) {
      const std::string& cell = t.rows[r][i];
      // Empty = not defined (NaN); "inf" = what the writer prints for deep water (depth, UKC).
      if (cell.empty())
        row.push_back(std::nan(""));
      else if (cell == "inf" || cell == "-inf")
        row.push_back(cell[0] == '-' ? -HUGE_VAL : HUGE_VAL);
      else
        row.push_back(parse_real(cell, {path, static_cast<int>(r + 2), tr.columns[i].name}));
    }
    tr.rows.push_back(std::move(row));
  }
  return tr;
}

}  // namespace ftsim::io
