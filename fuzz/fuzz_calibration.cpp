// Calibration spec (config/calibration/*.xml), read as if it were in a folder of config/.
#include "ftsim/analysis/calibration.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto p = fuzz::write("config/fuzz/calibration.xml", data, size);
  return fuzz::guarded([&] { ftsim::analysis::read_calibration_spec(p.string()); });
}
