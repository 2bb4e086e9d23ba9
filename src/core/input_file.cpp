#include "ftsim/core/input_file.hpp"

#include <filesystem>
#include <fstream>

#include "ftsim/core/error.hpp"

namespace ftsim::paths {

namespace fs = std::filesystem;

namespace {
[[noreturn]] void too_large(const std::string& path, std::uintmax_t bytes, std::uintmax_t max) {
  throw InputError({path, 0, ""}, "the file is " + std::to_string(bytes) +
                                      " bytes: more than the " + std::to_string(max) +
                                      " bytes ftsim reads from such a file (file size limit)");
}
}  // namespace

void check_input_size(const std::string& path, std::uintmax_t max_bytes) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec) || ec) return;
  const std::uintmax_t bytes = fs::file_size(path, ec);
  if (!ec && bytes > max_bytes) too_large(path, bytes, max_bytes);
}

std::string read_input_file(const std::string& path, std::uintmax_t max_bytes,
                            const std::string& element) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, element}, "cannot open file");
  check_input_size(path, max_bytes);
  std::string text;
  char buf[1 << 16];
  while (in && text.size() <= max_bytes) {
    in.read(buf, sizeof buf);
    text.append(buf, static_cast<std::size_t>(in.gcount()));
  }
  if (text.size() > max_bytes) too_large(path, text.size(), max_bytes);
  return text;
}

}  // namespace ftsim::paths
