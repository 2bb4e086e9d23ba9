#pragma once
// Loading a ship folder: config/ships/<name>/ship.xml (see docs/ship_file.md).
//
//   <ship name="KVLCC2">
//     <coeff name="provenance" type="string" value="..."/>
//     <particulars> Lpp, B, T, (T_F, T_A), volume, rho, xG, KG | zG, kxx|Ixx, kyy|Iyy, kzz|Izz,
//                   Aw, GM_T, GM_L, scale </particulars>
//     <rudder id="1"> x, y, z, area, span, max_angle, max_rate </rudder>
//     <propeller id="1"> x, y, z, diameter, max_rps, max_rps_rate, handedness, kind,
//                        pitch_control (fixed | cpp), design_pitch_ratio, and for cpp:
//                        shaft_rps, max_pitch_rate </propeller>
//     <engine> telegraph table (position; rpm_full [; pitch_ratio for cpp]) </engine>
//     <component type="mmg_hull" [file="hull.xml"]> ...its own fields... </component>
//     ...
//   </ship>
//
// Components are created by type from the component registry; their order in the file is the
// evaluation order (propellers before rudders). file="..." loads the component's section from a
// separate file in the ship folder.
#include <functional>
#include <memory>
#include <string>

#include "ftsim/core/registry.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/model/ship_model.hpp"

namespace ftsim {

/// Creates a force component from its <component> section. The model's particulars and
/// actuator lists are already loaded when factories run.
using ComponentFactory =
    std::function<std::unique_ptr<ForceComponent>(const io::XmlSection&, const ShipModel&)>;
using ComponentRegistry = Registry<ComponentFactory>;
using ComponentRegistrar = Registrar<ComponentFactory>;

/// Default pitch actuator rate of a controllable-pitch propeller at full scale (P/D per second;
/// x sqrt(scale) for a model-scale file): full ahead P/D ~ 1 to full astern ~ -0.7 in about
/// 17 s, the order of a hydraulic CPP hub's stroke time. Not a thesis value
/// (docs/tabular_model.md).
inline constexpr double kDefaultMaxPitchRate = 0.1;

/// Load a ship from a folder (containing ship.xml) or directly from an .xml file.
std::shared_ptr<const ShipModel> load_ship(const std::string& path);

/// The section of a file the ship file references (component file="..."), by that name.
using ShipFileReader = std::function<io::XmlSection(const std::string& name)>;
/// Load a ship from its parsed ship file `root` (`path` names it: its folder is the ship's
/// source_dir and, without a name attribute, its name), with the referenced files from
/// `read_file`: e.g. sections edited in memory (calibration) instead of files.
std::shared_ptr<const ShipModel> load_ship(const std::string& path, const io::XmlSection& root,
                                           const ShipFileReader& read_file);

/// Particulars from a <particulars> section (exposed for tools that build ships).
Particulars read_particulars(const io::XmlSection& sec);

}  // namespace ftsim
