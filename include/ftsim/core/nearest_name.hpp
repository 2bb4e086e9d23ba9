#pragma once
// "Did you mean": the nearest of the names a reader or a registry knows, for a misspelt one.
#include <cstddef>
#include <set>
#include <string>

namespace ftsim::text {

/// Levenshtein distance (insertions, deletions, substitutions of one byte).
std::size_t edit_distance(const std::string& a, const std::string& b);

/// The candidate nearest to `name` (case-insensitive) if it is a plausible misspelling: one
/// edit for names shorter than 4 letters, a third of the letters for longer ones, never a whole
/// name replaced; "" otherwise. Ties go to a name that extends or shortens the other.
std::string nearest_name(const std::string& name, const std::set<std::string>& candidates);

/// " (did you mean 'x'?)" for nearest_name's answer, "" when there is none.
std::string did_you_mean(const std::string& name, const std::set<std::string>& candidates);

}  // namespace ftsim::text
