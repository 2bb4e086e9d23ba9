#include "ftsim/analysis/autopilot_edit.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <vector>

#include "ftsim/core/error.hpp"
#include "ftsim/core/text.hpp"

namespace ftsim::analysis {

std::string format_gain(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

namespace {
struct Attr {
  std::string name;
  std::size_t value_begin = 0, value_end = 0;  // the value text, without quotes
};

int line_of(const std::string& s, std::size_t pos) {
  int l = 1;
  for (std::size_t i = 0; i < pos && i < s.size(); ++i) l += s[i] == '\n';
  return l;
}

/// Attributes of the tag starting at `begin` (just after "<coeff"), up to its closing '>'.
std::vector<Attr> attributes(const std::string& s, std::size_t pos, std::size_t& tag_end) {
  std::vector<Attr> out;
  while (pos < s.size()) {
    while (pos < s.size() && std::isspace(static_cast<unsigned char>(s[pos]))) ++pos;
    if (pos >= s.size()) break;
    if (s[pos] == '>' || s[pos] == '/') {
      tag_end = s.find('>', pos);
      return out;
    }
    const std::size_t nb = pos;
    while (pos < s.size() && s[pos] != '=' && !std::isspace(static_cast<unsigned char>(s[pos])) &&
           s[pos] != '>')
      ++pos;
    Attr a;
    a.name = text::lower(s.substr(nb, pos - nb));
    while (pos < s.size() && std::isspace(static_cast<unsigned char>(s[pos]))) ++pos;
    if (pos >= s.size() || s[pos] != '=') break;
    ++pos;
    while (pos < s.size() && std::isspace(static_cast<unsigned char>(s[pos]))) ++pos;
    if (pos >= s.size() || (s[pos] != '"' && s[pos] != '\'')) break;
    const char q = s[pos++];
    const std::size_t ve = s.find(q, pos);
    if (ve == std::string::npos) break;
    a.value_begin = pos;
    a.value_end = ve;
    out.push_back(a);
    pos = ve + 1;
  }
  tag_end = std::string::npos;
  return out;
}
}  // namespace

std::string set_coeff_values(const std::string& xml,
                             const std::map<std::string, std::string>& values,
                             const std::string& file) {
  struct Edit {
    std::size_t begin, end;
    std::string text;
  };
  std::map<std::string, std::string> wanted;
  for (const auto& [k, v] : values) wanted[text::lower(k)] = v;
  std::map<std::string, int> found_line;
  std::vector<Edit> edits;
  const std::string lx = text::lower(xml);
  std::size_t pos = 0;
  while (true) {
    const std::size_t c = lx.find("<!--", pos), t = lx.find("<coeff", pos);
    if (t == std::string::npos) break;
    if (c != std::string::npos && c < t) {  // skip a comment
      const std::size_t e = lx.find("-->", c + 4);
      if (e == std::string::npos) break;
      pos = e + 3;
      continue;
    }
    std::size_t tag_end = std::string::npos;
    const auto attrs = attributes(xml, t + 6, tag_end);
    if (tag_end == std::string::npos)
      throw InputError({file, line_of(xml, t), "<coeff>"}, "unterminated <coeff> element");
    pos = tag_end + 1;
    const Attr* name = nullptr;
    const Attr* value = nullptr;
    for (const auto& a : attrs) {
      if (a.name == "name") name = &a;
      if (a.name == "value") value = &a;
    }
    if (!name) continue;
    const std::string nm =
        text::lower(xml.substr(name->value_begin, name->value_end - name->value_begin));
    auto it = wanted.find(nm);
    if (it == wanted.end()) continue;
    if (found_line.count(nm))
      throw InputError({file, line_of(xml, t), "coeff '" + it->first + "'"},
                       "appears twice (first on line " + std::to_string(found_line[nm]) + ")");
    found_line[nm] = line_of(xml, t);
    if (!value)
      throw InputError({file, line_of(xml, t), "coeff '" + it->first + "'"},
                       "has no value attribute");
    edits.push_back({value->value_begin, value->value_end, it->second});
  }
  for (const auto& [k, v] : wanted)
    if (!found_line.count(k))
      throw InputError(
          {file, 0, "coeff '" + k + "'"},
          "not in the autopilot file (only existing fields are updated; add it first)");
  std::string out = xml;
  std::sort(edits.begin(), edits.end(),
            [](const Edit& a, const Edit& b) { return a.begin > b.begin; });
  for (const auto& e : edits) out.replace(e.begin, e.end - e.begin, e.text);
  return out;
}

}  // namespace ftsim::analysis
