#pragma once
// Reading a DepthTable (model/depth_table.hpp) from a ship-file <table>: the argument column(s)
// and the "T/h=<value>" columns (format in model/depth_table.hpp).
#include <string>

#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/model/depth_table.hpp"

namespace ftsim {

/// Read a depth table from `sec` by name; missing -> empty table (if !required) or InputError.
DepthTable read_depth_table(const io::XmlSection& sec, const std::string& name,
                            const DepthTableSpec& spec = {}, bool required = false);

/// Parse the T/h value from a column name "T/h=0.833" (InputError naming the column if not).
double parse_t_over_h(const io::XmlColumn& col, const io::XmlTable& t);

}  // namespace ftsim
