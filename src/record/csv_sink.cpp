#include "ftsim/record/csv_sink.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "ftsim/core/output_error.hpp"

namespace ftsim {

void append_number(std::string& out, double v) {
  if (std::isnan(v)) return;
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  out.append(buf, r.ptr);
}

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
  const fs::path p(path_);
  std::error_code ec;
  if (p.has_parent_path()) fs::create_directories(p.parent_path(), ec);
  if (ec) throw OutputError(p.parent_path().string(), "cannot create folder: " + ec.message());
  f_ = std::fopen(part_.c_str(), "wb");
  if (!f_) throw OutputError(path_, std::string("cannot write file: ") + std::strerror(errno));
  buf_.clear();
  buf_.reserve(1 << 17);
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i) buf_ += ',';
    buf_ += columns[i].name;
    buf_ += " [";
    buf_ += columns[i].unit;
    buf_ += ']';
  }
  buf_ += '\n';
}

void CsvSink::row(std::span<const double> values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) buf_ += ',';
    append_number(buf_, values[i]);
  }
  buf_ += '\n';
  if (buf_.size() >= (1 << 16)) flush();
}

void CsvSink::flush() {
  if (!buf_.empty() && std::fwrite(buf_.data(), 1, buf_.size(), f_) != buf_.size())
    throw OutputError(path_, std::string("write failed: ") + std::strerror(errno));
  buf_.clear();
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
