#pragma once
// The editable scalar fields of a typed pilot spec, one table per spec kind (the JSBSim
// property tree / Drake parameters idea on a small scale): each field's name as in the autopilot
// file (aliases too), its SI unit and the unit the file dialect assumes, and how a value is
// checked and stored. A study's coeff axis and autotune edit a copy of the spec through it
// (PilotSpec::with_field); the file is never re-read or re-written to change a number.
#include <cstdio>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "ftsim/core/error.hpp"
#include "ftsim/core/nearest_name.hpp"
#include "ftsim/core/text.hpp"
#include "ftsim/io/xml_dialect.hpp"

namespace ftsim {

template <class Spec>
struct SpecField {
  std::vector<std::string> names;  // the file's name first, then its aliases
  std::string si = "-";            // SI unit of the value stored
  std::string unit;                // the unit the file assumes when none is written ("" = si)
  /// Check (the reader's rule) and store a value in SI; `written` is the value as given, for
  /// messages; `where` the field in the file or the edit's origin.
  std::function<void(Spec&, double, const std::string&, const SourceLocation&)> set;
};

template <class Spec>
class SpecFields {
 public:
  explicit SpecFields(std::vector<SpecField<Spec>> fields) : fields_(std::move(fields)) {}

  /// The field named `name` (case-insensitive, aliases included); nullptr if none.
  const SpecField<Spec>* find(const std::string& name) const {
    for (const auto& f : fields_)
      for (const auto& n : f.names)
        if (text::lower(n) == text::lower(name)) return &f;
    return nullptr;
  }
  /// The file names of the fields (no aliases).
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& f : fields_) out.push_back(f.names.front());
    return out;
  }
  /// Set field `name` of `spec` to `value` in `unit` ("" = the field's file unit). InputError
  /// naming the field (and the nearest known name) otherwise.
  void set(Spec& spec, const std::string& kind, const std::string& name, double value,
           const std::string& unit, const SourceLocation& where) const {
    const SpecField<Spec>* f = find(name);
    if (!f) {
      std::set<std::string> known;
      std::string list;
      for (const auto& k : fields_) {
        for (const auto& n : k.names) known.insert(n);
        list += (list.empty() ? "" : ", ") + k.names.front();
      }
      throw InputError(where, "unknown field '" + name + "' for type_auto " + kind +
                                  text::did_you_mean(name, known) + " (editable: " + list + ")");
    }
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", value);
    const SourceLocation w{
        where.file, where.line,
        where.element.empty() ? "field '" + f->names.front() + "'" : where.element};
    f->set(spec, io::to_si(value, unit, f->si, f->unit, w), buf, w);
  }

 private:
  std::vector<SpecField<Spec>> fields_;
};

}  // namespace ftsim
