// ftsim_fuzz_replay TARGET PATH...: runs every file (a folder: every file in it, sorted) through
// the entry point of one fuzz target, as libFuzzer would run one input. Built in every
// non-fuzzing build (each fuzz_*.cpp compiled with LLVMFuzzerTestOneInput renamed to
// <target>_entry, CMakeLists.txt), so that ctest replays tests/data/fuzz_regressions/<target>/
// without clang. The targets' rule holds: an InputError is the answer to a bad input (the entry
// point catches it); anything else escapes, and the replay fails (exit 1 with the file named,
// or a crash).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#define FTSIM_FUZZ_TARGET(name) extern "C" int name##_entry(const std::uint8_t*, std::size_t);
#include "fuzz_targets.inc"
#undef FTSIM_FUZZ_TARGET

namespace {
using Entry = int (*)(const std::uint8_t*, std::size_t);
struct Target {
  const char* name;
  Entry entry;
};
const Target kTargets[] = {
#define FTSIM_FUZZ_TARGET(name) {#name, &name##_entry},
#include "fuzz_targets.inc"
#undef FTSIM_FUZZ_TARGET
};
}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc < 3) {
    std::fprintf(stderr, "usage: ftsim_fuzz_replay TARGET FILE|FOLDER...\n");
    return 2;
  }
  Entry entry = nullptr;
  for (const auto& t : kTargets)
    if (std::strcmp(t.name, argv[1]) == 0) entry = t.entry;
  if (!entry) {
    std::fprintf(stderr, "ftsim_fuzz_replay: unknown target '%s'\n", argv[1]);
    return 2;
  }
  std::vector<fs::path> files;
  for (int i = 2; i < argc; ++i) {
    if (fs::is_directory(argv[i])) {
      for (const auto& e : fs::directory_iterator(argv[i]))
        if (e.is_regular_file() && e.path().filename().string().front() != '.')
          files.push_back(e.path());
    } else {
      files.emplace_back(argv[i]);
    }
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "ftsim_fuzz_replay: cannot read %s\n", f.string().c_str());
      return 2;
    }
    const std::vector<char> bytes{std::istreambuf_iterator<char>(in), {}};
    std::printf("%s: %s (%zu bytes)\n", argv[1], f.string().c_str(), bytes.size());
    std::fflush(stdout);
    try {
      entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: FINDING on %s: %s\n", argv[1], f.string().c_str(), e.what());
      return 1;
    }
  }
  std::printf("%s: %zu inputs replayed, no finding\n", argv[1], files.size());
  return files.empty() ? 1 : 0;
}
