#pragma once
// Error types. Every bad input is reported as an InputError naming where it came from
// (file, line, element/field) and what was expected versus found.
#include <stdexcept>
#include <string>

namespace ftsim {

/// Where in an input file something was found. line = 0 means "unknown / whole file".
struct SourceLocation {
  std::string file;
  int line = 0;
  std::string element;  // element or field name, e.g. "coeff 'Heading'"
  std::string str() const;
};

/// A user-input error: malformed file, unknown code, missing field, NaN, ...
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, const std::string& message);
  explicit InputError(const std::string& message);
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

/// A failure of the simulation itself (e.g. integrator failure, non-finite state).
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `v` when it is finite; otherwise InputError "<option> must be a finite number" (a value from
/// the command line or an API; file readers name file:line instead).
double require_finite(double v, const std::string& option);

}  // namespace ftsim
