#include "ftsim/record/csv_sink.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "ftsim/core/output_error.hpp"
#include "ftsim/record/number_format.hpp"
#include "ftsim/record/safe_output.hpp"

namespace ftsim {

namespace {
constexpr std::size_t kBuffer = 1 << 17;   // bytes
constexpr std::size_t kFlushAt = 1 << 16;  // write out once this much is formatted
constexpr std::size_t kCell = 25;          // 24 characters of a double and a comma
}  // namespace

void append_number(std::string& out, double v) {
  if (std::isnan(v)) return;
  char buf[kShortestRoom];
  out.append(buf, write_shortest(buf, v));  // shortest round-trip form
}

void append_event_line(std::string& out, const Event& e) {
  append_number(out, e.t);
  out += ',';
  out += e.kind;
  out += ',';
  for (char c : e.detail) out += c == ',' || c == '\n' ? ';' : c;
  out += ',';
  append_number(out, e.x);
  out += ',';
  append_number(out, e.y);
  out += '\n';
}

void EventCsvSink::end() { output::write_file(path_, text_); }

CsvSink::CsvSink(std::string path) : path_(std::move(path)), part_(path_ + ".part") {}

CsvSink::~CsvSink() {
  if (f_) {  // the run did not finish: leave nothing behind
    std::fclose(f_);
    std::error_code ec;
    std::filesystem::remove(part_, ec);
  }
}

void CsvSink::begin(const std::vector<Column>& columns) {
  namespace fs = std::filesystem;
  const fs::path p(output::file_target(path_));  // never through a device, FIFO or link
  if (p.has_parent_path()) output::create_folders(p.parent_path().string());
  f_ = std::fopen(part_.c_str(), "wb");
  if (!f_) throw OutputError(path_, std::string("cannot write file: ") + std::strerror(errno));
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i) header += ',';
    header += columns[i].name;
    header += " [";
    header += columns[i].unit;
    header += ']';
  }
  header += '\n';
  buf_.assign(std::max<std::size_t>(kBuffer, header.size()), '\0');
  header.copy(buf_.data(), header.size());
  used_ = header.size();
}

void CsvSink::row(std::span<const double> values) {
  // At most kCell characters per cell (the longest shortest form of a double,
  // "-1.2345678901234567e-308", and its comma) and the newline: flush first if the row might not
  // fit.
  const std::size_t worst = kCell * values.size() + 1 + kShortestRoom;  // (room for the last cell)
  if (used_ + worst > buf_.size()) {
    flush();
    if (worst > buf_.size()) buf_.resize(worst);
  }
  char* p = buf_.data() + used_;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) *p++ = ',';
    if (!std::isnan(values[i])) p = write_shortest(p, values[i]);  // shortest round-trip
  }
  *p++ = '\n';
  used_ = static_cast<std::size_t>(p - buf_.data());
  if (used_ >= kFlushAt) flush();
}

void CsvSink::flush() {
  if (used_ > 0 && std::fwrite(buf_.data(), 1, used_, f_) != used_)
    throw OutputError(path_, std::string("write failed: ") + std::strerror(errno));
  used_ = 0;
}

void CsvSink::end() {
  if (!f_) return;
  flush();
  const bool ok = std::fflush(f_) == 0 && !std::ferror(f_);
  const int err = errno;
  std::fclose(f_);
  f_ = nullptr;
  std::error_code ec;
  if (!ok) {
    std::filesystem::remove(part_, ec);
    throw OutputError(path_, std::string("write failed: ") + std::strerror(err));
  }
  std::filesystem::rename(part_, path_, ec);
  if (ec) {
    std::filesystem::remove(part_, ec);
    throw OutputError(path_, "cannot rename into place: " + ec.message());
  }
}

}  // namespace ftsim
