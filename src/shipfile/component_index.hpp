#pragma once
// Shared by component readers: the 0-based index named by a 1-based id attribute of a
// <component> section (propeller="1", rudder="2"), checked against the ship's actuator count.
#include <string>

#include "ftsim/core/error.hpp"
#include "ftsim/io/xml_dialect.hpp"

namespace ftsim::detail {

inline std::size_t index_attribute(const io::XmlSection& s, const std::string& attr,
                                   std::size_t count) {
  const auto a = s.attribute(attr);
  if (!a)
    throw InputError(s.where(), "component '" + s.attribute("type").value_or(s.tag) + "' needs a " +
                                    attr + "=\"<id>\" attribute");
  const long k = io::parse_integer(*a, s.where());
  if (k < 1 || k > static_cast<long>(count))
    throw InputError(s.where(), attr + " " + *a + " is not defined in the ship (it has " +
                                    std::to_string(count) + ")");
  return static_cast<std::size_t>(k - 1);
}

}  // namespace ftsim::detail
