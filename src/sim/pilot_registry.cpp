#include "ftsim/sim/pilot_registry.hpp"

#include <algorithm>
#include <cctype>

#include "ftsim/core/text.hpp"

namespace ftsim {

std::unique_ptr<Pilot> make_pilot(const io::XmlSection& file, const PilotContext& ctx) {
  const auto& c = file.require("type_auto");
  const std::string key = text::upper(c.value);
  const auto& factory = PilotRegistry::instance().get(key, "type_auto", file.where(c));
  return io::reading(file, [&] { return factory(file, ctx); });
}

}  // namespace ftsim
