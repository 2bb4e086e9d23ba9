// Scenario file (with its environment and the autopilot and ship it names), read as if it were
// in a folder of config/.
#include "ftsim/scenario/scenario.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto p = fuzz::write("config/fuzz/scenario.xml", data, size);
  return fuzz::guarded([&] { ftsim::load_scenario(p.string()); });
}
