// <environment> section: uniform depth, water level, bathymetry (grid / points / canal files
// under bathymetry/), currents, wind; then the Environment built from the typed spec.
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/shipfile/ship_loader.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto ship = ftsim::load_ship(std::string(FTSIM_SOURCE_DIR) + "/config/ships/kvlcc2");
  return fuzz::guarded([&] {
    const auto sec = ftsim::io::parse_xml(fuzz::text(data, size), "environment.xml");
    const auto spec = ftsim::read_environment(sec, (fuzz::sandbox() / "config/fuzz").string());
    const auto env = ftsim::make_environment(spec, ship->particulars);
    ftsim::Vec6 eta = ftsim::Vec6::Zero(), nu = ftsim::Vec6::Zero();
    nu[0] = 5.0;
    env->sample(0.0, eta, nu, ship->particulars);
  });
}
