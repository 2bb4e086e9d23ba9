// The module order of docs/architecture.md holds: no file includes a module above its own.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

struct Layers {
  std::map<std::string, int> rank;                          // module -> position in the order
  std::map<std::string, std::string> assigned;              // "module/header.hpp" -> module
  std::set<std::pair<std::string, std::string>> known;      // ("io/csv.hpp", "sim") exceptions
  std::set<std::pair<std::string, std::string>> forbidden;  // ("sim", "io"): never included
};

Layers read_layers(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot open " << path;
  Layers l;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("order:", 0) == 0) {
      std::stringstream ss(line.substr(6));
      std::string tok;
      int k = 0;
      while (ss >> tok)
        if (tok != "<") l.rank[tok] = k++;
    } else if (line.rfind("known:", 0) == 0) {
      std::smatch m;
      const std::string rest = line.substr(6);
      if (std::regex_search(rest, m, std::regex(R"(([\w/.]+)\s*->\s*(\w+))")))
        l.known.insert({m[1], m[2]});
    } else if (line.rfind("forbid:", 0) == 0) {
      std::smatch m;
      const std::string rest = line.substr(7);
      if (std::regex_search(rest, m, std::regex(R"((\w+)\s*->\s*(\w+))")))
        l.forbidden.insert({m[1], m[2]});
    } else if (line.rfind("assign:", 0) == 0) {
      std::smatch m;
      const std::string rest = line.substr(7);
      if (std::regex_search(rest, m, std::regex(R"(([\w/.]+)\s*=\s*(\w+))")))
        l.assigned[m[1]] = m[2];
    }
  }
  return l;
}

/// The module a file belongs to: src/<m>/... or include/ftsim/<m>/..., or an assigned header.
std::string module_of(const fs::path& rel, const Layers& l) {
  const std::string s = rel.generic_string();
  std::smatch m;
  if (std::regex_match(s, m, std::regex(R"((?:src|include/ftsim)/((\w+)/.*))"))) {
    if (l.assigned.count(m[1])) return l.assigned.at(m[1]);
    return m[2];
  }
  return "";
}

}  // namespace

TEST(Layering, NoModuleIncludesOneAboveIt) {
  const Layers l = read_layers("docs/architecture.md");
  ASSERT_GE(l.rank.size(), 10u) << "docs/architecture.md has no 'order:' line";
  std::vector<std::string> problems;
  int files = 0, includes = 0;
  for (const char* root : {"src", "include/ftsim"}) {
    for (const auto& e : fs::recursive_directory_iterator(root)) {
      if (!e.is_regular_file()) continue;
      const auto ext = e.path().extension();
      if (ext != ".cpp" && ext != ".hpp") continue;
      const std::string mod = module_of(e.path(), l);
      if (!l.rank.count(mod)) {
        problems.push_back(e.path().string() + ": module '" + mod +
                           "' is not in the order of docs/architecture.md");
        continue;
      }
      ++files;
      std::ifstream in(e.path());
      std::string line;
      int n = 0;
      const std::regex inc(R"(^\s*#\s*include\s*"ftsim/((\w+)/[^"]+)\")");
      while (std::getline(in, line)) {
        ++n;
        std::smatch m;
        if (!std::regex_search(line, m, inc)) continue;
        ++includes;
        const std::string target = l.assigned.count(m[1]) ? l.assigned.at(m[1]) : m[2].str();
        if (!l.rank.count(target)) {
          problems.push_back(e.path().string() + ":" + std::to_string(n) + ": includes module '" +
                             target + "' that is not in the order");
        } else if (l.forbidden.count({mod, target})) {
          problems.push_back(e.path().string() + ":" + std::to_string(n) + ": " + mod +
                             " includes " + m[1].str() + ": " + mod + " reads no " + target +
                             " format (a forbid: line of docs/architecture.md)");
        } else if (l.rank.at(target) > l.rank.at(mod) &&
                   !l.known.count({fs::relative(e.path(), root).generic_string(), target})) {
          problems.push_back(e.path().string() + ":" + std::to_string(n) + ": " + mod +
                             " includes " + m[1].str() + " from the higher module " + target);
        }
      }
    }
  }
  EXPECT_FALSE(l.forbidden.empty()) << "docs/architecture.md has no 'forbid:' line";
  EXPECT_GT(files, 50);
  EXPECT_GT(includes, 100);
  std::string all;
  for (const auto& p : problems) all += p + "\n";
  EXPECT_TRUE(problems.empty()) << all;
}
