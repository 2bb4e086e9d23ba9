// Track files, XML and CSV.
#include "ftsim/autopilot/io/track.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string t = fuzz::text(data, size);
  fuzz::guarded([&] { ftsim::autopilot::parse_track_xml(t, "track.xml"); });
  return fuzz::guarded([&] { ftsim::autopilot::parse_track_csv(t, "track.csv"); });
}
