#include "ftsim/core/nearest_name.hpp"

#include <algorithm>
#include <vector>

#include "ftsim/core/text.hpp"

namespace ftsim::text {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string nearest_name(const std::string& name, const std::set<std::string>& candidates) {
  const std::string n = lower(name);
  std::string best;
  std::size_t best_d = std::string::npos;
  bool best_prefix = false;
  for (const auto& c : candidates) {
    const std::string lc = lower(c);
    const std::size_t d = edit_distance(n, lc);
    // Ties go to a name that extends or shortens the other (Xvrr for Xvr, not Xrr).
    const bool prefix = lc.rfind(n, 0) == 0 || n.rfind(lc, 0) == 0;
    if (d < best_d || (d == best_d && prefix && !best_prefix)) {
      best_d = d;
      best = c;
      best_prefix = prefix;
    }
  }
  // Plausible misspellings only: one edit for short names, a third of the letters for long ones,
  // and never a whole name replaced ('y' is no misspelling of 'x').
  const std::size_t limit = n.size() < 4 ? 1 : std::max<std::size_t>(2, n.size() / 3);
  if (best.empty() || best_d == 0 || best_d > limit || best_d >= n.size()) return "";
  return best;
}

std::string did_you_mean(const std::string& name, const std::set<std::string>& candidates) {
  const std::string n = nearest_name(name, candidates);
  return n.empty() ? std::string() : " (did you mean '" + n + "'?)";
}

}  // namespace ftsim::text
