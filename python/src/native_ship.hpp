#pragma once
// The Ship of the Python module (ftsim.Ship): a ship model loaded from its folder, and, for a
// ship whose tables were edited in memory (Ship.with_factor / with_table), the edited files the
// model was loaded from (nothing is written: shipfile/ship_loader.hpp's load_ship with a reader, as
// calibration loads its candidates).
#include <memory>
#include <string>

#include "ftsim/analysis/calibration.hpp"
#include "ftsim/model/ship_model.hpp"

namespace ftsim_py {

struct Ship {
  std::string folder;
  std::shared_ptr<const ftsim::ShipModel> model;
  /// The files as edited (file name -> section); null: the folder's files, unchanged.
  std::shared_ptr<const ftsim::analysis::ShipFiles> edited;
};

}  // namespace ftsim_py
