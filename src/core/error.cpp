#include "ftsim/core/error.hpp"

#include <cmath>

namespace ftsim {

std::string SourceLocation::str() const {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) s += ":" + std::to_string(line);
  if (!element.empty()) s += ": " + element;
  return s;
}

InputError::InputError(SourceLocation where, const std::string& message)
    : std::runtime_error(where.str() + ": " + message),
      where_(std::move(where)),
      message_(message) {}

InputError::InputError(const std::string& message)
    : std::runtime_error(message), message_(message) {}

double require_finite(double v, const std::string& option) {
  if (!std::isfinite(v)) throw InputError(option + " must be a finite number");
  return v;
}

}  // namespace ftsim
