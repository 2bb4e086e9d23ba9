#include "ftsim/io/xml_dialect.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <pugixml.hpp>
#include <sstream>

#include "ftsim/core/input_file.hpp"
#include "ftsim/core/nearest_name.hpp"
#include "ftsim/core/text.hpp"
#include "ftsim/core/units.hpp"

namespace ftsim::io {

namespace {

// Size limits of every XML file ftsim reads (InputError beyond, before any work): the shipped
// files are at most ~125 kB, nest 4 elements deep and hold a few thousand elements.
constexpr std::size_t kXmlMaxBytes = std::size_t{64} << 20;  // 64 MiB
constexpr int kXmlMaxDepth = 64;
constexpr std::size_t kXmlMaxElements = 2'000'000;

using text::lower;
bool iequal(const std::string& a, const std::string& b) { return lower(a) == lower(b); }

using text::trim;

/// Maps byte offsets to 1-based line numbers.
class LineIndex {
 public:
  explicit LineIndex(const std::string& text) {
    starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') starts_.push_back(static_cast<std::ptrdiff_t>(i + 1));
  }
  int line(std::ptrdiff_t offset) const {
    auto it = std::upper_bound(starts_.begin(), starts_.end(), offset);
    return static_cast<int>(it - starts_.begin());
  }

 private:
  std::vector<std::ptrdiff_t> starts_;
};

std::string attr(const pugi::xml_node& n, const char* name) {
  for (auto a : n.attributes())
    if (iequal(a.name(), name)) return a.value();
  return {};
}
bool has_attr(const pugi::xml_node& n, const char* name) {
  for (auto a : n.attributes())
    if (iequal(a.name(), name)) return true;
  return false;
}

const char* kKnownTypes[] = {"real", "integer", "int", "string", "bool", "boolean", "double"};

void check_type(const std::string& type, const SourceLocation& where) {
  if (type.empty()) return;
  for (const char* t : kKnownTypes)
    if (iequal(type, t)) return;
  throw InputError(where,
                   "unknown type '" + type + "' (expected one of real, integer, string, bool)");
}

void check_value(const std::string& type, const std::string& value, const SourceLocation& where) {
  const std::string t = lower(type);
  if (t == "real" || t == "double")
    parse_real(value, where);
  else if (t == "integer" || t == "int")
    parse_integer(value, where);
}

struct Builder {
  const std::string& file;
  const LineIndex& lines;

  int line_of(const pugi::xml_node& n) const { return lines.line(n.offset_debug()); }

  void build(const pugi::xml_node& node, XmlSection& sec) {
    sec.tag = node.name();
    sec.file = file;
    sec.line = line_of(node);
    for (auto a : node.attributes()) sec.attributes.emplace_back(a.name(), a.value());
    XmlTable* loose = nullptr;  // current loose col/row run
    bool loose_has_rows = false;
    for (auto child : node.children()) {
      if (child.type() != pugi::node_element) {
        if (child.type() == pugi::node_pcdata && !trim(child.value()).empty())
          throw InputError({file, line_of(child), "<" + sec.tag + ">"},
                           "unexpected text '" + trim(child.value()) + "'");
        continue;
      }
      const std::string tag = lower(child.name());
      if (tag == "coeff") {
        sec.coeffs.push_back(coeff(child));
        loose = nullptr;
      } else if (tag == "table") {
        XmlTable t;
        t.name = attr(child, "name");
        t.line = line_of(child);
        t.file = file;
        for (auto c : child.children()) {
          if (c.type() != pugi::node_element) continue;
          const std::string ct = lower(c.name());
          if (ct == "col")
            add_col(t, c, !t.cells.empty());
          else if (ct == "row")
            add_row(t, c);
          else
            throw InputError({file, line_of(c), "<" + std::string(c.name()) + ">"},
                             "unexpected element in <table> (expected <col> or <row>)");
        }
        finish(t);
        sec.tables.push_back(std::move(t));
        loose = nullptr;
      } else if (tag == "col") {
        if (loose == nullptr || loose_has_rows) {
          sec.tables.emplace_back();
          loose = &sec.tables.back();
          loose->line = line_of(child);
          loose->file = file;
          loose_has_rows = false;
        }
        add_col(*loose, child, false);
      } else if (tag == "row") {
        if (loose == nullptr)
          throw InputError({file, line_of(child), "<row>"}, "row without preceding <col> header");
        add_row(*loose, child);
        loose_has_rows = true;
      } else {
        loose = nullptr;
        XmlSection sub;
        build(child, sub);
        sec.sections.push_back(std::move(sub));
      }
    }
    for (auto& t : sec.tables) finish(t);
  }

  XmlCoeff coeff(const pugi::xml_node& n) const {
    XmlCoeff c;
    c.line = line_of(n);
    c.name = trim(attr(n, "name"));
    SourceLocation where{file, c.line, "<coeff>"};
    if (c.name.empty()) throw InputError(where, "coeff without a name attribute");
    where.element = "coeff '" + c.name + "'";
    c.unit = trim(attr(n, "unit"));
    c.type = trim(attr(n, "type"));
    c.comment = attr(n, "comment");
    if (!has_attr(n, "value")) {
      // Also accept the value as element text: <coeff name="x">1.5</coeff>
      std::string text = trim(n.text().get());
      if (text.empty()) throw InputError(where, "missing value attribute");
      c.value = text;
    } else {
      c.value = trim(attr(n, "value"));
    }
    check_type(c.type, where);
    check_value(c.type, c.value, where);
    if (!c.unit.empty() && !units::lookup_unit(c.unit))
      throw InputError(where, "unknown unit '" + c.unit + "'");
    return c;
  }

  void add_col(XmlTable& t, const pugi::xml_node& n, bool after_rows) const {
    XmlColumn col;
    col.line = line_of(n);
    col.name = trim(attr(n, "name"));
    col.unit = trim(attr(n, "unit"));
    col.type = trim(attr(n, "type"));
    col.comment = attr(n, "comment");
    SourceLocation where{file, col.line, "<col>"};
    if (after_rows) throw InputError(where, "<col> after <row> in the same table");
    if (col.name.empty()) throw InputError(where, "col without a name attribute");
    where.element = "col '" + col.name + "'";
    check_type(col.type, where);
    if (!col.unit.empty() && !units::lookup_unit(col.unit))
      throw InputError(where, "unknown unit '" + col.unit + "'");
    for (const auto& c : t.cols)
      if (iequal(c.name, col.name)) throw InputError(where, "duplicate column '" + col.name + "'");
    t.cols.push_back(std::move(col));
  }

  void add_row(XmlTable& t, const pugi::xml_node& n) const {
    const int line = line_of(n);
    std::string text = n.text().get();
    std::vector<std::string> cells;
    std::stringstream ss(text);
    std::string cell;
    while (std::getline(ss, cell, ';')) cells.push_back(trim(cell));
    if (!cells.empty() && cells.back().empty() && text.find(';') != std::string::npos &&
        trim(text).back() == ';')
      cells.pop_back();  // tolerate a trailing ';'
    SourceLocation where{file, line, "<row>"};
    if (t.cols.empty()) throw InputError(where, "row without preceding <col> header");
    if (cells.size() == 3 && printed_block(t)) {
      // Kept: an error unless the reader takes the extra cells (XmlTable::ragged).
      if (t.ragged.empty()) {
        t.ragged = "row has " + std::to_string(cells.size()) + " cells, table has " +
                   std::to_string(t.cols.size()) + " columns (" + col_names(t) + ")";
        t.ragged_line = line;
      }
      for (std::size_t i = 0; i < t.cols.size(); ++i) {
        where.element = "row, column '" + t.cols[i].name + "'";
        check_value(t.cols[i].type.empty() ? "real" : t.cols[i].type, cells[i], where);
      }
      t.cells.push_back(std::move(cells));
      t.row_lines.push_back(line);
      return;
    }
    if (cells.size() != t.cols.size())
      throw InputError(where, "row has " + std::to_string(cells.size()) + " cells, table has " +
                                  std::to_string(t.cols.size()) + " columns (" + col_names(t) +
                                  ")");
    for (std::size_t i = 0; i < cells.size(); ++i) {
      where.element = "row, column '" + t.cols[i].name + "'";
      check_value(t.cols[i].type.empty() ? "real" : t.cols[i].type, cells[i], where);
    }
    t.cells.push_back(std::move(cells));
    t.row_lines.push_back(line);
  }

  /// The two blocks the thesis prints with fewer columns than their rows have cells (three): the
  /// thruster rows of 10.2.2.2 (one column `toeren`, rows nr; toeren; type) and the speed table of
  /// 10.2.4 (`auto_positie`, `auto_snelheid`, rows with a leading number). Their rows are kept
  /// (XmlTable::ragged) for the autopilot reader; any other row longer than its header is an
  /// error here.
  static bool printed_block(const XmlTable& t) {
    if (t.cols.size() == 1) return iequal(t.cols[0].name, "toeren");
    return t.cols.size() == 2 && iequal(t.cols[0].name, "auto_positie") &&
           iequal(t.cols[1].name, "auto_snelheid");
  }

  static std::string col_names(const XmlTable& t) {
    std::string s;
    for (const auto& c : t.cols) s += (s.empty() ? "" : ", ") + c.name;
    return s;
  }

  void finish(XmlTable&) const {}
};

}  // namespace

namespace {
// parse_real without the message: false where parse_real throws.
bool try_parse_real(const std::string& text, double& out) {
  const char* b = text.data();
  const char* e = text.data() + text.size();
  while (b < e && std::isspace(static_cast<unsigned char>(*b))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(e[-1]))) --e;
  if (b == e) return false;
  if (*b == '+') ++b;
  double v = 0.0;
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || p != e || !std::isfinite(v)) return false;
  out = v;
  return true;
}
}  // namespace

double parse_real(const std::string& text, const SourceLocation& where) {
  const std::string s = trim(text);
  double v = 0.0;
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (!s.empty() && *b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, v);
  if (s.empty() || ec != std::errc() || p != e)
    throw InputError(where, "expected a real number, found '" + s + "'");
  if (!std::isfinite(v)) throw InputError(where, "value '" + s + "' is not a finite number");
  return v;
}

long parse_integer(const std::string& text, const SourceLocation& where) {
  const std::string s = trim(text);
  long v = 0;
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (!s.empty() && *b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, v);
  if (s.empty() || ec != std::errc() || p != e)
    throw InputError(where, "expected an integer, found '" + s + "'");
  return v;
}

namespace {
// The factor of to_si (its errors included).
double si_factor(const std::string& unit, const std::string& si_unit,
                 const std::string& default_unit, const SourceLocation& where) {
  std::string u = trim(unit);
  if (u.empty() || u == "-") u = default_unit.empty() ? si_unit : default_unit;
  auto conv = units::lookup_unit(u);
  if (!conv) throw InputError(where, "unknown unit '" + u + "'");
  auto want = units::lookup_unit(si_unit);
  const std::string want_si = want ? want->si_unit : si_unit;
  if (conv->si_unit != want_si)
    throw InputError(where, "unit '" + u + "' is not a unit of " + want_si);
  return conv->factor;
}
}  // namespace

double to_si(double value, const std::string& unit, const std::string& si_unit,
             const std::string& default_unit, const SourceLocation& where) {
  return value * si_factor(unit, si_unit, default_unit, where);
}

std::optional<std::size_t> XmlTable::find_col(const std::string& col) const {
  asked.insert((col));
  for (std::size_t i = 0; i < cols.size(); ++i)
    if (iequal(cols[i].name, col)) {
      cols[i].used = true;
      used = true;
      return i;
    }
  return std::nullopt;
}

void XmlTable::mark_used() const {
  used = true;
  for (const auto& c : cols) c.used = true;
}

SourceLocation XmlTable::where() const {
  return {file, line, name.empty() ? std::string("table") : "table '" + name + "'"};
}
SourceLocation XmlTable::where(std::size_t row) const {
  return {file, row < row_lines.size() ? row_lines[row] : line,
          (name.empty() ? std::string("table") : "table '" + name + "'") + " row " +
              std::to_string(row + 1)};
}

void XmlTable::check_shape() const {
  if (!ragged.empty() && !ragged_accepted) throw InputError({file, ragged_line, "<row>"}, ragged);
}

double XmlTable::number(std::size_t row, const std::string& col, const std::string& si_unit,
                        const std::string& default_unit) const {
  check_shape();
  auto c = find_col(col);
  if (!c) throw InputError(where(), "missing column '" + col + "'");
  auto w = where(row);
  w.element += ", column '" + col + "'";
  return to_si(parse_real(cells.at(row).at(*c), w), cols[*c].unit, si_unit, default_unit, w);
}

long XmlTable::integer(std::size_t row, const std::string& col) const {
  check_shape();
  auto c = find_col(col);
  if (!c) throw InputError(where(), "missing column '" + col + "'");
  auto w = where(row);
  w.element += ", column '" + col + "'";
  return parse_integer(cells.at(row).at(*c), w);
}

std::vector<double> XmlTable::column(const std::string& col, const std::string& si_unit,
                                     const std::string& default_unit) const {
  // number() of every row, the column found and its unit converted once: the same values and,
  // on a bad cell or unit, the same error (number() of the first bad row throws it).
  std::vector<double> out;
  out.reserve(rows());
  if (rows() == 0) return out;
  check_shape();
  const auto c = find_col(col);
  if (!c) throw InputError(where(), "missing column '" + col + "'");
  double factor = 0.0;
  for (std::size_t r = 0; r < rows(); ++r) {
    double v = 0.0;
    const std::string& cell = cells.at(r).at(*c);
    if (!try_parse_real(cell, v) || r == 0) {
      auto w = where(r);
      w.element += ", column '" + col + "'";
      v = parse_real(cell, w);  // throws on a bad cell
      if (r == 0) factor = si_factor(cols[*c].unit, si_unit, default_unit, w);
    }
    out.push_back(v * factor);
  }
  return out;
}

std::optional<std::string> XmlSection::attribute(const std::string& name) const {
  asked.insert((name));
  attribute_used.resize(attributes.size(), false);
  for (std::size_t i = 0; i < attributes.size(); ++i)
    if (iequal(attributes[i].first, name)) {
      attribute_used[i] = true;
      return attributes[i].second;
    }
  return std::nullopt;
}

const XmlCoeff* XmlSection::find(const std::string& name) const {
  asked.insert((name));
  const XmlCoeff* found = nullptr;
  for (const auto& c : coeffs)
    if (iequal(c.name, name)) {
      c.used = true;
      if (!found) found = &c;  // duplicates are rejected by require()
    }
  return found;
}

void XmlSection::accept(const std::string& name) const { find(name); }

void XmlSection::mark_used() const {
  used = true;
  attribute_used.assign(attributes.size(), true);
  for (const auto& c : coeffs) c.used = true;
  for (const auto& t : tables) t.mark_used();
  for (const auto& sub : sections) sub.mark_used();
}

const XmlCoeff& XmlSection::require(const std::string& name) const {
  asked.insert((name));
  int count = 0;
  const XmlCoeff* found = nullptr;
  for (const auto& c : coeffs)
    if (iequal(c.name, name)) {
      c.used = true;
      ++count;
      if (!found) found = &c;
    }
  if (!found) {
    // A misspelling of the missing field is the likeliest cause: name it.
    std::set<std::string> present;
    for (const auto& c : coeffs)
      if (!c.used) present.insert(c.name);
    const std::string near = nearest_name(name, present);
    if (!near.empty())
      throw InputError(where(*std::find_if(coeffs.begin(), coeffs.end(),
                                           [&](const XmlCoeff& c) { return c.name == near; })),
                       "unknown field '" + near + "' in <" + tag + "> (did you mean '" + name +
                           "'?); the required field '" + name + "' is missing");
    throw InputError(where(), "missing required field '" + name + "' in <" + tag + ">");
  }
  if (count > 1) throw InputError(where(*found), "field given " + std::to_string(count) + " times");
  return *found;
}

double XmlSection::real(const std::string& name, const std::string& si_unit,
                        const std::string& default_unit) const {
  const auto& c = require(name);
  if (!c.type.empty() && !(iequal(c.type, "real") || iequal(c.type, "double") ||
                           iequal(c.type, "integer") || iequal(c.type, "int")))
    throw InputError(where(c), "expected a real value, field is declared type '" + c.type + "'");
  return to_si(parse_real(c.value, where(c)), c.unit, si_unit, default_unit, where(c));
}

double XmlSection::real_or(const std::string& name, double fallback, const std::string& si_unit,
                           const std::string& default_unit) const {
  return has(name) ? real(name, si_unit, default_unit) : fallback;
}

long XmlSection::integer(const std::string& name) const {
  const auto& c = require(name);
  if (!c.type.empty() && !(iequal(c.type, "integer") || iequal(c.type, "int")))
    throw InputError(where(c), "expected an integer, field is declared type '" + c.type + "'");
  return parse_integer(c.value, where(c));
}

long XmlSection::integer_or(const std::string& name, long fallback) const {
  return has(name) ? integer(name) : fallback;
}

std::string XmlSection::string(const std::string& name) const { return require(name).value; }

std::string XmlSection::string_or(const std::string& name, const std::string& fallback) const {
  return has(name) ? string(name) : fallback;
}

const XmlTable* XmlSection::find_table(const std::string& name) const {
  asked.insert((name));
  for (const auto& t : tables)
    if (!t.name.empty() && iequal(t.name, name)) {
      t.used = true;
      return &t;
    }
  for (const auto& t : tables)
    for (const auto& c : t.cols)
      if (iequal(c.name, name)) {
        t.used = true;
        return &t;
      }
  return nullptr;
}

const XmlTable& XmlSection::require_table(const std::string& name) const {
  const XmlTable* t = find_table(name);
  if (!t) throw InputError(where(), "missing table '" + name + "' in <" + tag + ">");
  return *t;
}

const XmlSection* XmlSection::find_section(const std::string& t) const {
  asked.insert((t));
  for (const auto& s : sections)
    if (iequal(s.tag, t)) {
      s.used = true;
      return &s;
    }
  return nullptr;
}

const XmlSection& XmlSection::require_section(const std::string& t) const {
  const XmlSection* s = find_section(t);
  if (!s) throw InputError(where(), "missing section <" + t + "> in <" + tag + ">");
  return *s;
}

std::vector<const XmlSection*> XmlSection::sections_named(const std::string& t) const {
  asked.insert((t));
  std::vector<const XmlSection*> out;
  for (const auto& s : sections)
    if (iequal(s.tag, t)) {
      s.used = true;
      out.push_back(&s);
    }
  return out;
}

namespace {

std::string suggestion(const std::string& name, const std::set<std::string>& candidates) {
  return text::did_you_mean(name, candidates);
}

std::string known_list(const std::set<std::string>& names) {
  if (names.empty() || names.size() > 40) return "";
  std::string s;
  for (const auto& k : names) s += (s.empty() ? "" : ", ") + k;
  return "; known here: " + s;
}

/// Free-text fields every section may carry (they document, they do not configure).
bool is_documentation(const std::string& name) {
  const std::string n = lower(name);
  return n == "provenance" || n == "description" || n == "note" || n == "source";
}

void check_section(const XmlSection& s) {
  s.attribute_used.resize(s.attributes.size(), false);
  for (std::size_t i = 0; i < s.attributes.size(); ++i)
    if (!s.attribute_used[i]) {
      const auto& a = s.attributes[i].first;
      if (lower(a).rfind("xmlns", 0) == 0 || lower(a).rfind("xsi:", 0) == 0) continue;
      throw InputError(s.where(),
                       "unknown attribute '" + a + "' of <" + s.tag + ">" + suggestion(a, s.asked));
    }
  for (const auto& c : s.coeffs)
    if (!c.used && !is_documentation(c.name))
      throw InputError(s.where(c), "unknown field '" + c.name + "' in <" + s.tag + ">" +
                                       suggestion(c.name, s.asked) + known_list(s.asked));
  for (const auto& t : s.tables) {
    t.check_shape();
    if (!t.used) {
      const std::string label =
          t.name.empty() ? (t.cols.empty() ? "" : t.cols.front().name) : t.name;
      throw InputError(t.where(), "unknown table '" + label + "' in <" + s.tag + ">" +
                                      suggestion(label, s.asked) + known_list(s.asked));
    }
    for (const auto& c : t.cols)
      if (!c.used)
        throw InputError({t.file, c.line, "col '" + c.name + "'"},
                         "unknown column '" + c.name + "' in " + t.where().element + " of <" +
                             s.tag + ">" + suggestion(c.name, t.asked) + known_list(t.asked));
  }
  for (const auto& sub : s.sections) {
    if (!sub.used)
      throw InputError(sub.where(), "unknown section <" + sub.tag + "> in <" + s.tag + ">" +
                                        suggestion(sub.tag, s.asked) + known_list(s.asked));
    check_section(sub);
  }
}

}  // namespace

namespace {
void misspellings(const XmlSection& s) {
  // Candidates: names the reader asked for that the section lacks (short names excluded: too
  // many real fields are one edit apart, Yv / Nv).
  std::set<std::string> missing;
  for (const auto& a : s.asked) {
    bool present = false;
    for (const auto& c : s.coeffs) present = present || iequal(c.name, a);
    if (!present && a.size() >= 4) missing.insert(a);
  }
  // The closest (unread coeff, missing name) pair: reading stopped early, so later real fields
  // are unread too and must not be blamed.
  const XmlCoeff* worst = nullptr;
  std::string worst_near;
  std::size_t worst_d = std::string::npos;
  for (const auto& c : s.coeffs)
    if (!c.used && !is_documentation(c.name)) {
      const std::string near = nearest_name(c.name, missing);
      if (near.empty()) continue;
      const std::size_t d = text::edit_distance(lower(c.name), lower(near));
      if (d < worst_d) {
        worst_d = d;
        worst = &c;
        worst_near = near;
      }
    }
  if (worst)
    throw InputError(s.where(*worst), "unknown field '" + worst->name + "' in <" + s.tag +
                                          "> (did you mean '" + worst_near + "'?)");
  for (const auto& sub : s.sections) misspellings(sub);
}
}  // namespace

void check_misspellings(const XmlSection& root) { misspellings(root); }

void check_consumed(const XmlSection& root) {
  root.used = true;
  check_section(root);
}

void expect_root(const XmlSection& root, const std::vector<std::string>& tags) {
  for (const auto& t : tags)
    if (iequal(root.tag, t)) return;
  std::string want;
  for (const auto& t : tags) want += (want.empty() ? "<" : " or <") + t + ">";
  std::set<std::string> cand(tags.begin(), tags.end());
  throw InputError(root.where(), "wrong root element <" + root.tag + ">: expected " + want +
                                     suggestion(root.tag, cand));
}

namespace {
/// The size limits of an ftsim XML file (docs/bad_inputs.md, "Nesting and size limits"), checked
/// on pugixml's tree (its parser and its tree walk here are iterative) before anything recursive
/// (Builder::build, check_consumed, the XML writer) sees the tree: those recurse once per nesting
/// level, so the depth limit bounds their stack.
void check_tree_limits(const pugi::xml_node& root, const std::string& name,
                       const LineIndex& lines) {
  std::size_t elements = 0;
  int depth = 1;
  pugi::xml_node n = root;
  while (n) {
    if (n.type() == pugi::node_element) {
      if (++elements > kXmlMaxElements)
        throw InputError({name, lines.line(n.offset_debug()), "<" + std::string(n.name()) + ">"},
                         "the file has more than " + std::to_string(kXmlMaxElements) +
                             " elements: beyond what an ftsim XML file holds (element count "
                             "limit)");
      if (depth > kXmlMaxDepth)
        throw InputError({name, lines.line(n.offset_debug()), "<" + std::string(n.name()) + ">"},
                         "elements nested more than " + std::to_string(kXmlMaxDepth) +
                             " deep (element depth limit; ftsim's files nest a few levels)");
    }
    // Depth-first, without recursion: first child, else next sibling, else up.
    if (n.type() == pugi::node_element && n.first_child()) {
      n = n.first_child();
      ++depth;
      continue;
    }
    while (n && n != root && !n.next_sibling()) {
      n = n.parent();
      --depth;
    }
    if (!n || n == root) break;
    n = n.next_sibling();
  }
}
}  // namespace

XmlSection parse_xml(const std::string& text, const std::string& name) {
  if (text.size() > kXmlMaxBytes)
    throw InputError({name, 0, ""}, "the file is " + std::to_string(text.size()) +
                                        " bytes: more than the " + std::to_string(kXmlMaxBytes) +
                                        " bytes an ftsim XML file may have (file size limit)");
  pugi::xml_document doc;
  auto res = doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_auto);
  LineIndex lines(text);
  if (!res)
    throw InputError({name, lines.line(res.offset), ""},
                     std::string("malformed XML: ") + res.description());
  pugi::xml_node root = doc.document_element();
  if (!root) throw InputError({name, 0, ""}, "no root element");
  check_tree_limits(root, name, lines);
  XmlSection sec;
  Builder b{name, lines};
  b.build(root, sec);
  return sec;
}

XmlSection load_xml(const std::string& path) {
  return parse_xml(paths::read_input_file(path, kXmlMaxBytes), path);
}

}  // namespace ftsim::io
