#pragma once
// Scenarios from XML text as well as from files (load_scenario, scenario/scenario.hpp): the
// Python package's ftsim.run(dict) writes the dict as scenario XML and reads it here.
#include <string>

#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/scenario/scenario.hpp"

namespace ftsim {

/// An autopilot file's root section read into its typed spec, strictly (an unknown field is an
/// InputError naming it, file:line). Relative paths (the track) resolve against base_dir. The
/// section's own marks are left alone (a copy is read).
PilotSpecPtr read_autopilot(const io::XmlSection& file, const std::string& base_dir);
/// An autopilot file read (io::load_xml, root <autopilot>) into its spec; relative paths resolve
/// against the file's folder.
PilotSpecPtr load_autopilot(const std::string& path);

/// A scenario from XML text (`name` names it in messages, e.g. "<dict>"); relative paths
/// resolve against base_dir. Scenario::file stays empty.
Scenario parse_scenario(const std::string& xml, const std::string& name,
                        const std::string& base_dir = ".");

/// The reader of load_scenario and parse_scenario: the <scenario> root of a file `path` (empty
/// for text) whose relative paths resolve against base_dir.
Scenario read_scenario(const io::XmlSection& root, const std::string& path,
                       const std::string& base_dir);

}  // namespace ftsim
