#pragma once
// In-place edit of an autopilot file's <coeff> values (ftsim tune --write-autopilot, ftsim
// autotune): only the text inside each named coeff's value="..." changes; every other byte
// (comments, layout, other fields, attribute order and quoting) is kept.
#include <map>
#include <string>

namespace ftsim::analysis {

/// Replace the value attribute of each <coeff name="NAME" ...> (names case-insensitive) with the
/// given text. InputError naming the file when a name is missing or appears more than once, or a
/// coeff has no value attribute. Coeffs inside XML comments are left alone.
std::string set_coeff_values(const std::string& xml,
                             const std::map<std::string, std::string>& values,
                             const std::string& file_name);

/// A gain as written into an autopilot file: 6 significant digits.
std::string format_gain(double v);

}  // namespace ftsim::analysis
