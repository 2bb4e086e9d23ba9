#pragma once
// Shared by the libFuzzer targets (fuzz/README.md): a scratch copy of the project's layout in a
// temporary folder, so that inputs with the shipped files' relative paths (../ships/kvlcc2,
// ../../bathymetry/...) resolve, and a rule: a reader may throw ftsim::InputError for any input,
// anything else (another exception, a crash, a sanitizer report) is a finding.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "ftsim/core/error.hpp"

namespace fuzz {

namespace fs = std::filesystem;

/// <tmp>/ftsim_fuzz_<pid>/project/: config/<each folder of the project's config> and bathymetry,
/// tracks as symlinks, and config/fuzz/ where the inputs are written (so ../ships/... resolves).
inline const fs::path& sandbox() {
  static const fs::path dir = [] {
    // <tmp>/ftsim_fuzz_<pid>/project mirrors the project, <tmp>/ftsim_fuzz_<pid>/shared its
    // ../shared, so that the shipped files' paths to the shared data (../../../shared/...) resolve.
    const fs::path top = fs::temp_directory_path() / ("ftsim_fuzz_" + std::to_string(getpid()));
    const fs::path d = top / "project";
    const fs::path src(FTSIM_SOURCE_DIR);
    fs::create_directories(d / "config" / "fuzz");
    std::error_code ec;
    fs::create_directory_symlink(fs::weakly_canonical(src / ".." / "shared"), top / "shared", ec);
    for (const auto& e : fs::directory_iterator(src / "config"))
      if (e.is_directory())
        fs::create_directory_symlink(e.path(), d / "config" / e.path().filename(), ec);
    for (const char* sub : {"bathymetry", "tracks"})
      fs::create_directory_symlink(src / sub, d / sub, ec);
    return d;
  }();
  return dir;
}

inline fs::path write(const fs::path& rel, const std::uint8_t* data, std::size_t size) {
  const fs::path p = sandbox() / rel;
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p;
}

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Run `f`; InputError is the expected answer to a bad input.
template <class F>
int guarded(F&& f) {
  try {
    f();
  } catch (const ftsim::InputError&) {
  }
  return 0;
}

}  // namespace fuzz
