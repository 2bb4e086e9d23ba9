// Study manifest (the batch manifest of ftsim: a base scenario and its sweep axes), read as if it
// were in a folder of config/, then expanded into its cases (which reads the files they name).
#include "ftsim/study/study.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto p = fuzz::write("config/fuzz/study.xml", data, size);
  return fuzz::guarded([&] {
    const auto m = ftsim::study::load_manifest(p.string());
    std::size_t n = 1;  // expand only what a fuzz iteration can afford
    for (const auto& a : m.axes) n *= std::max<std::size_t>(1, a.labels.size());
    if (n <= 64) ftsim::study::expand(m);
  });
}
