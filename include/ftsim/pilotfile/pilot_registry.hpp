#pragma once
// The autopilot-file readers. An autopilot file (thesis 10.2) is read once, by the reader
// registered for its `type_auto` (thesis 10.2.2.1: standard manoeuvres ZIGZAG, TURNINGCIRCLE,
// RUDDERSTEP, ACCELERATION, STOP; COURSECONTROL, TRACKCONTROL and VOLG_BAAN), into a PilotSpec
// (sim/pilot_spec.hpp). Each module registers its readers with a PilotRegistrar; the key is the
// upper-case type_auto value.
#include <functional>
#include <memory>
#include <string>

#include "ftsim/core/registry.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/sim/pilot_spec.hpp"

namespace ftsim {

/// Reads an autopilot file of one type_auto into its spec. ctx.model (if set) validates
/// against the ship with the file's line numbers; ctx.base_dir resolves relative paths.
using PilotReader =
    std::function<PilotSpecPtr(const io::XmlSection& file, const PilotContext& ctx)>;
using PilotRegistry = Registry<PilotReader>;
using PilotRegistrar = Registrar<PilotReader>;

/// Read an autopilot file into its typed spec (by its type_auto). Strict: a field no reader
/// consumed is an InputError naming it (io::reading).
PilotSpecPtr read_pilot_spec(const io::XmlSection& file, const PilotContext& ctx);

/// read_pilot_spec(file, ctx)->make(ctx).
std::unique_ptr<Pilot> make_pilot(const io::XmlSection& file, const PilotContext& ctx);

}  // namespace ftsim
