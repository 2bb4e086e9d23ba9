// Ship file with its components (the KVLCC2 folder's hull.xml beside it).
#include "ftsim/shipfile/ship_loader.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  const fs::path dir = fuzz::sandbox() / "config" / "fuzz" / "ship";
  if (!fs::exists(dir / "hull.xml")) {
    fs::create_directories(dir);
    fs::copy_file(fs::path(FTSIM_SOURCE_DIR) / "config/ships/kvlcc2/hull.xml", dir / "hull.xml");
  }
  fuzz::write("config/fuzz/ship/ship.xml", data, size);
  return fuzz::guarded([&] { ftsim::load_ship(dir.string()); });
}
