#include "ftsim/autopilot/io/track.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "ftsim/core/input_file.hpp"
#include "ftsim/core/text.hpp"
#include "ftsim/io/xml_dialect.hpp"

namespace ftsim::autopilot {

namespace {

using text::lower;
using text::trim;
using text::upper;
std::string slurp(const std::string& path) { return paths::read_input_file(path); }

/// "x [m]" -> name "x", unit "m".
std::pair<std::string, std::string> split_header(const std::string& cell) {
  const std::string c = trim(cell);
  const auto b = c.find('[');
  if (b == std::string::npos) return {lower(c), ""};
  const auto e = c.find(']', b);
  return {lower(trim(c.substr(0, b))),
          trim(c.substr(b + 1, e == std::string::npos ? e : e - b - 1))};
}

}  // namespace

double Track::length() const {
  double s = 0;
  for (std::size_t i = 1; i < points.size(); ++i)
    s += std::hypot(points[i].x - points[i - 1].x, points[i].y - points[i - 1].y);
  return s;
}

void validate_track(const Track& t) {
  if (t.points.size() < 2)
    throw InputError(
        {t.file, t.points.empty() ? 0 : t.points[0].line, "track"},
        "a track needs at least 2 waypoints, found " + std::to_string(t.points.size()));
  for (std::size_t i = 0; i < t.points.size(); ++i) {
    const auto& p = t.points[i];
    const SourceLocation w{t.file, p.line, "waypoint " + std::to_string(i + 1)};
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.radius))
      throw InputError(w, "coordinates must be finite numbers");
    if (p.radius < 0) throw InputError(w, "bend radius must be >= 0");
    // Beyond 1e7 m (10,000 km) from the local origin no waterway exists, and squared segment
    // lengths of far larger numbers overflow the guidance's arithmetic.
    if (std::abs(p.x) > 1e7 || std::abs(p.y) > 1e7 || p.radius > 1e7)
      throw InputError(w, "waypoint beyond any waterway (|x|, |y|, radius <= 1e7 m)");
    if (i > 0) {
      const auto& q = t.points[i - 1];
      const double seg = std::hypot(p.x - q.x, p.y - q.y);
      const double scale = std::max({1.0, std::abs(p.x), std::abs(p.y)});
      if (seg <= 1e-9 * scale)
        throw InputError(w, "repeats the previous waypoint (zero-length segment)");
    }
  }
}

Track parse_track_xml(const std::string& text, const std::string& name) {
  const io::XmlSection root = io::parse_xml(text, name);
  io::expect_root(root, {"track"});
  Track t;
  t.file = name;
  t.name = root.attribute("name").value_or(root.tag);
  const io::XmlTable* tab = root.find_table("waypoints");
  if (!tab) tab = root.find_table("x");
  if (!tab) throw InputError(root.where(), "missing waypoint table (columns x; y; radius)");
  if (!tab->find_col("x") || !tab->find_col("y"))
    throw InputError(tab->where(), "waypoint table needs columns 'x' and 'y'");
  const bool has_r = tab->find_col("radius").has_value();
  for (std::size_t r = 0; r < tab->rows(); ++r) {
    Waypoint p;
    p.x = tab->number(r, "x", "m", "m");
    p.y = tab->number(r, "y", "m", "m");
    p.radius = has_r ? tab->number(r, "radius", "m", "m") : 0.0;
    p.line = tab->row_lines[r];
    t.points.push_back(p);
  }
  validate_track(t);
  io::check_consumed(root);
  return t;
}

Track parse_track_csv(const std::string& text, const std::string& name) {
  Track t;
  t.file = name;
  t.name = std::filesystem::path(name).stem().string();
  std::istringstream in(text);
  std::string line;
  int ln = 0;
  int ix = -1, iy = -1, ir = -1;
  double fx = 1, fy = 1, fr = 1;
  bool header = false;
  std::size_t ncols = 0;
  while (std::getline(in, line)) {
    ++ln;
    const std::string s = trim(line);
    if (s.empty() || s[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(s);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(trim(c));
    if (!header) {
      header = true;
      ncols = cells.size();
      for (std::size_t i = 0; i < cells.size(); ++i) {
        auto [n, u] = split_header(cells[i]);
        const SourceLocation w{name, ln, "column '" + n + "'"};
        const double f = io::to_si(1.0, u, "m", "m", w);
        if (n == "x")
          ix = static_cast<int>(i), fx = f;
        else if (n == "y")
          iy = static_cast<int>(i), fy = f;
        else if (n == "radius")
          ir = static_cast<int>(i), fr = f;
        else
          throw InputError(w, "unknown track column (expected x, y, radius)");
      }
      if (ix < 0 || iy < 0)
        throw InputError({name, ln, "header"}, "track CSV needs columns x and y");
      continue;
    }
    if (cells.size() != ncols)
      throw InputError({name, ln, "row"}, "row has " + std::to_string(cells.size()) +
                                              " cells, header has " + std::to_string(ncols));
    Waypoint p;
    p.line = ln;
    p.x = fx * io::parse_real(cells[static_cast<std::size_t>(ix)], {name, ln, "column 'x'"});
    p.y = fy * io::parse_real(cells[static_cast<std::size_t>(iy)], {name, ln, "column 'y'"});
    if (ir >= 0)
      p.radius =
          fr * io::parse_real(cells[static_cast<std::size_t>(ir)], {name, ln, "column 'radius'"});
    t.points.push_back(p);
  }
  if (!header) throw InputError({name, 0, "track"}, "empty track file");
  validate_track(t);
  return t;
}

Track read_track(const std::string& path) {
  const std::string text = slurp(path);
  const std::string s = trim(text);
  Track t = (!s.empty() && s[0] == '<') ? parse_track_xml(text, path) : parse_track_csv(text, path);
  return t;
}

InputList parse_input_list(const std::string& text, const std::string& name,
                           const std::string& base_dir) {
  InputList list;
  list.file = name;
  std::map<std::string, std::optional<InputList::Entry>*> tags = {
      {"EQP", &list.eqp}, {"LDC", &list.ldc}, {"BEW", &list.bew}, {"RMP", &list.rmp},
      {"CNT", &list.cnt}, {"BOD", &list.bod}, {"SNE", &list.sne}, {"INI", &list.ini},
      {"KAN", &list.kan}, {"OEV", &list.oev}, {"ALG", &list.alg}};
  // Section titles printed in Table 10.1; skipped.
  const std::vector<std::string> titles = {"ship files", "autopilot", "channel information",
                                           "environment", "initial configuration"};
  std::string dir = base_dir;
  if (dir.empty() && !name.empty() && name.front() != '<')
    dir = std::filesystem::path(name).parent_path().string();
  auto resolve = [&](std::string p) {
    for (char& c : p)
      if (c == '\\') c = '/';
    std::filesystem::path fp(p);
    // "C:/..." is absolute on Windows; keep it as given.
    const bool drive = p.size() > 1 && p[1] == ':';
    if (fp.is_relative() && !drive && !dir.empty()) fp = std::filesystem::path(dir) / fp;
    return fp.lexically_normal().string();
  };
  std::istringstream in(text);
  std::string line;
  int ln = 0;
  while (std::getline(in, line)) {
    ++ln;
    const std::string s = trim(line);
    if (s.empty() || s[0] == '#' || s == "..." || s == "\xE2\x80\xA6") continue;
    bool title = false;
    for (const auto& tt : titles)
      if (lower(s) == tt) title = true;
    if (title) continue;
    const auto comma = s.find(',');
    const std::string head = comma == std::string::npos ? "" : upper(trim(s.substr(0, comma)));
    const bool tagged = comma != std::string::npos && head.size() == 3 &&
                        std::all_of(head.begin(), head.end(), [](char c) {
                          return std::isalpha(static_cast<unsigned char>(c));
                        });
    const SourceLocation w{name, ln, tagged ? "tag " + head : "autopilot path"};
    if (!tagged) {
      // A bare path: the autopilot file (Table 10.1 prints it without a tag).
      if (list.autopilot)
        throw InputError(w, "second untagged line (only the autopilot path is untagged)");
      if (s.find(',') != std::string::npos)
        throw InputError(w, "expected 'TAG,path' with a 3-letter tag or a bare autopilot path");
      list.autopilot = InputList::Entry{resolve(s), ln};
      continue;
    }
    auto it = tags.find(head);
    if (it == tags.end())
      throw InputError(w, "unknown input-list tag '" + head +
                              "' (known: EQP, LDC, BEW, RMP, CNT, BOD, SNE, INI, KAN, OEV, ALG)");
    if (*it->second)
      throw InputError(w, "tag '" + head + "' given twice (first at line " +
                              std::to_string((*it->second)->line) + ")");
    const std::string p = trim(s.substr(comma + 1));
    if (p.empty()) throw InputError(w, "empty path");
    *it->second = InputList::Entry{resolve(p), ln};
  }
  return list;
}

InputList read_input_list(const std::string& path) { return parse_input_list(slurp(path), path); }

}  // namespace ftsim::autopilot
