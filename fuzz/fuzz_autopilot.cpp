// Autopilot file (thesis 10.2): typed reader, the pilot it builds (controllers, filters, speed
// control, track) and the unknown-field check, against the KVLCC2 L7 model.
#include "ftsim/autopilot/io/autopilot_config.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/pilotfile/pilot_registry.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto ship =
      ftsim::load_ship(std::string(FTSIM_SOURCE_DIR) + "/config/ships/kvlcc2_l7");
  const auto path = (fuzz::sandbox() / "config/fuzz/autopilot.xml").string();
  return fuzz::guarded([&] {
    const auto file = ftsim::io::parse_xml(fuzz::text(data, size), path);
    ftsim::io::expect_root(file, {"autopilot"});
    ftsim::PilotContext ctx;
    ctx.model = ship.get();
    ctx.base_dir = (fuzz::sandbox() / "config/fuzz").string();
    ctx.approach_speed = 1.0;
    ctx.approach_rps = 10.0;
    ftsim::make_pilot(file, ctx);
    ftsim::io::check_consumed(file);
  });
}
