#include "ftsim/core/path_checks.hpp"

namespace ftsim::paths {

namespace fs = std::filesystem;

bool exists(const fs::path& p) noexcept {
  std::error_code ec;
  return fs::exists(p, ec) && !ec;
}

bool is_file(const fs::path& p) noexcept {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && !ec;
}

bool is_folder(const fs::path& p) noexcept {
  std::error_code ec;
  return fs::is_directory(p, ec) && !ec;
}

}  // namespace ftsim::paths
