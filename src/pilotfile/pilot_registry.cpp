#include "ftsim/pilotfile/pilot_registry.hpp"

#include <algorithm>
#include <cctype>

#include "ftsim/core/text.hpp"

namespace ftsim {

PilotSpecPtr read_pilot_spec(const io::XmlSection& file, const PilotContext& ctx) {
  const auto& c = file.require("type_auto");
  const std::string key = text::upper(c.value);
  const auto& reader = PilotRegistry::instance().get(key, "type_auto", file.where(c));
  return io::reading(file, [&] { return reader(file, ctx); });
}

std::unique_ptr<Pilot> make_pilot(const io::XmlSection& file, const PilotContext& ctx) {
  // Made inside the reading too: a check against the ship that fails (e.g. no telegraph table
  // for PMTC_Propeller) may come from a misspelt field, and then that is the error.
  return io::reading(file, [&] { return read_pilot_spec(file, ctx)->make(ctx); });
}

}  // namespace ftsim
