#pragma once
// The ship-file readers of the force components with a typed coefficient set or a class in
// model/ (each also registered by its <component type="..."> name, shipfile/ship_loader.hpp).
// Every reader checks its fields and names the file and line of a bad one (InputError).
#include <memory>

#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/model/hydrostatics.hpp"
#include "ftsim/model/mmg.hpp"
#include "ftsim/model/tabular_hull.hpp"
#include "ftsim/model/tabular_propeller.hpp"
#include "ftsim/model/tabular_rudder.hpp"

namespace ftsim {

MmgHullCoefficients read_mmg_hull(const io::XmlSection& s);
MmgPropellerCoefficients read_mmg_propeller(const io::XmlSection& s);
MmgRudderCoefficients read_mmg_rudder(const io::XmlSection& s);

HydrostaticsCoefficients read_hydrostatics(const io::XmlSection& s);

std::unique_ptr<TabularHull> read_tabular_hull(const io::XmlSection& sec, const ShipModel& m);
std::unique_ptr<TabularPropeller> read_tabular_propeller(const io::XmlSection& sec,
                                                         const ShipModel& m);
std::unique_ptr<TabularRudder> read_tabular_rudder(const io::XmlSection& sec, const ShipModel& m);

}  // namespace ftsim
