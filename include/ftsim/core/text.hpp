#pragma once
// Small text and path helpers shared by the file readers.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

namespace ftsim::text {

inline std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

inline std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

/// `s` without leading and trailing white space (std::isspace).
inline std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

/// A file name from an input file, relative to that file's folder `base` (absolute names and an
/// empty base are kept as they are).
inline std::string resolve(const std::string& base, const std::string& file) {
  const std::filesystem::path p(file);
  if (p.is_absolute() || base.empty()) return p.lexically_normal().string();
  return (std::filesystem::path(base) / p).lexically_normal().string();
}

}  // namespace ftsim::text
