#pragma once
// The XML dialect of every ftsim file (ship, autopilot, scenario), after thesis 10.2:
//
//   <coeff name="Heading" unit="deg" type="real" value="-10.0" comment="gewenste koershoek"/>
//   <table name="thrusters">              (optional wrapper; loose <col>/<row> runs also form a
//   table)
//     <col name="nr" type="integer" unit="-"/>  <col name="toeren" type="real" unit="omw/s"/>
//     <row>1; 1.0373</row>
//   </table>
//
// Attribute names are case-insensitive (the thesis prints both type= and Type=), elements may be
// self-closing or open/close, comments anywhere. Any other element is a *section* that holds
// coeffs, tables and sections of its own (e.g. <propeller id="1"> in a ship file).
// Values are converted to SI when read: the caller says which SI unit it expects.
//
// Readers consume, then check: every accessor marks what it returned as used and remembers the
// name it was asked for. check_consumed() then turns whatever is left (a misspelt coeff, an
// unknown section, table column or attribute) into an InputError naming file:line, the field and
// the nearest name the reader knows ("did you mean 'kzz'?"). expect_root() checks the root tag.
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ftsim/core/error.hpp"
#include "ftsim/core/nearest_name.hpp"

namespace ftsim::io {

struct XmlCoeff {
  std::string name, unit, type, value, comment;
  int line = 0;
  mutable bool used = false;
};

struct XmlColumn {
  std::string name, unit, type, comment;
  int line = 0;
  mutable bool used = false;
};

class XmlSection;

/// A table: typed columns and rows of ';'-separated cells, every row as long as the header.
class XmlTable {
 public:
  std::string name;  // from <table name=...>, or empty for a loose col/row run
  std::vector<XmlColumn> cols;
  std::vector<std::vector<std::string>> cells;
  std::vector<int> row_lines;
  int line = 0;
  std::string file;
  mutable bool used = false;
  mutable std::set<std::string> asked;  // column names readers looked for (lower case)
  // Rows of three cells under a shorter header, only in two blocks the thesis prints so (the
  // thruster block, one column `toeren` with "nr; toeren; type" rows, 10.2.2.2; the speed table
  // auto_positie, auto_snelheid with a leading row number, 10.2.4): kept whole, and an error (this
  // message, at ragged_line) for every reader but the one that calls accept_longer_rows().
  std::string ragged;
  int ragged_line = 0;
  mutable bool ragged_accepted = false;

  std::size_t rows() const { return cells.size(); }
  /// The reader takes the rows' extra cells itself (from cells[r]); see `ragged`.
  void accept_longer_rows() const { ragged_accepted = true; }
  /// InputError (the parser's "row has N cells" message) if rows are longer than the header
  /// and the reader did not accept it.
  void check_shape() const;
  /// Mark the table and all its columns as read (for readers that take every column).
  void mark_used() const;
  /// Index of a column by name (case-insensitive), or nullopt.
  std::optional<std::size_t> find_col(const std::string& col) const;
  /// A whole column converted to si_unit (see XmlSection::real for the unit rules).
  std::vector<double> column(const std::string& col, const std::string& si_unit,
                             const std::string& default_unit = "") const;
  /// One cell as a number converted to si_unit.
  double number(std::size_t row, const std::string& col, const std::string& si_unit,
                const std::string& default_unit = "") const;
  long integer(std::size_t row, const std::string& col) const;
  SourceLocation where(std::size_t row) const;
  SourceLocation where() const;
};

/// A section: the root element or any nested non-dialect element.
class XmlSection {
 public:
  std::string tag;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::vector<XmlCoeff> coeffs;
  std::vector<XmlTable> tables;
  std::vector<XmlSection> sections;
  int line = 0;
  std::string file;
  mutable bool used = false;
  mutable std::vector<bool> attribute_used;  // parallel to attributes (sized lazily)
  mutable std::set<std::string> asked;       // names readers looked for here (lower case)

  /// Mark this section and everything in it as read (readers that copy a section whole).
  void mark_used() const;
  /// Mark one coeff as read without reading it (a field that is accepted but has no effect).
  void accept(const std::string& name) const;

  /// Attribute of the section element itself (case-insensitive name).
  std::optional<std::string> attribute(const std::string& name) const;

  const XmlCoeff* find(const std::string& name) const;  // case-insensitive
  bool has(const std::string& name) const { return find(name) != nullptr; }
  const XmlCoeff& require(const std::string& name) const;  // InputError if missing

  /// A real value converted to si_unit. If the file gives no unit (or "-"), default_unit is
  /// assumed (empty default = already SI). A unit of another dimension is an error.
  double real(const std::string& name, const std::string& si_unit = "-",
              const std::string& default_unit = "") const;
  double real_or(const std::string& name, double fallback, const std::string& si_unit = "-",
                 const std::string& default_unit = "") const;
  long integer(const std::string& name) const;
  long integer_or(const std::string& name, long fallback) const;
  std::string string(const std::string& name) const;
  std::string string_or(const std::string& name, const std::string& fallback) const;

  /// Table by <table name=...>, or else the table that has a column of that name.
  const XmlTable* find_table(const std::string& name) const;
  const XmlTable& require_table(const std::string& name) const;

  const XmlSection* find_section(const std::string& tag) const;
  const XmlSection& require_section(const std::string& tag) const;
  std::vector<const XmlSection*> sections_named(const std::string& tag) const;

  SourceLocation where() const { return {file, line, "<" + tag + ">"}; }
  SourceLocation where(const XmlCoeff& c) const { return {file, c.line, "coeff '" + c.name + "'"}; }
};

/// Every coeff, attribute, table, column and section below `root` that no reader used is an
/// InputError (free-text provenance / description / note / source coeffs excepted):
/// "unknown field 'kzzz' in <particulars> (did you mean 'kzz'?)". Call it once the
/// reader (and every factory it fed) is done with the file.
void check_consumed(const XmlSection& root);

/// A reader failed on `root`: if an unread coeff below it is a near miss of a name the reader
/// asked for, that misspelling is the likelier cause, and this throws it ("unknown field
/// 'PMTC_Settingg' ... (did you mean 'PMTC_Setting'?)"); otherwise it returns.
void check_misspellings(const XmlSection& root);

/// Run `read` on `root`; an InputError it throws is first checked for a misspelling below root.
template <class F>
auto reading(const XmlSection& root, F&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const InputError&) {
    check_misspellings(root);
    throw;
  }
}

/// The root element must be one of `tags` (case-insensitive); InputError naming the file otherwise.
void expect_root(const XmlSection& root, const std::vector<std::string>& tags);

/// The nearest of `candidates` to `name` if it is a plausible misspelling (core/nearest_name.hpp).
using text::nearest_name;

/// Parse a file / a string in the dialect. Malformed XML, rows that do not match their columns,
/// unknown value types, values that do not parse as their declared type: InputError.
XmlSection load_xml(const std::string& path);
XmlSection parse_xml(const std::string& text, const std::string& name = "<string>");

/// Convert a number given in `unit` (or default_unit if unit is empty/"-") to si_unit.
double to_si(double value, const std::string& unit, const std::string& si_unit,
             const std::string& default_unit, const SourceLocation& where);
/// Parse a finite double; InputError naming `where` if it is not one (NaN and inf included).
double parse_real(const std::string& text, const SourceLocation& where);
long parse_integer(const std::string& text, const SourceLocation& where);

}  // namespace ftsim::io
