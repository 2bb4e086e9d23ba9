// ESRI ASCII bathymetry grid and x/y/depth point files.
#include "ftsim/environment/depth_field.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::guarded([&] {
    const auto g = ftsim::parse_esri_ascii(fuzz::text(data, size), "grid.asc");
    g->bed(0.0, 0.0);
  });
  const auto p = fuzz::write("config/fuzz/points.xyz", data, size);
  return fuzz::guarded([&] {
    const auto g = ftsim::load_xyz_points(p.string(), 10.0, 30.0);
    g->bed(0.0, 0.0);
  });
}
