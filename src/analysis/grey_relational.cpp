#include "ftsim/analysis/grey_relational.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "ftsim/core/error.hpp"

namespace ftsim::analysis {

GreyRanking grey_relational_ranking(const std::vector<Alternative>& alts,
                                    const std::vector<double>& weights, double rho) {
  if (alts.empty()) throw InputError("grey relational ranking needs at least one alternative");
  const std::size_t m = alts.front().values.size();
  for (const auto& a : alts)
    if (a.values.size() != m)
      throw InputError("alternative '" + a.name + "' has " + std::to_string(a.values.size()) +
                       " indexes, expected " + std::to_string(m));
  std::vector<double> w = weights.empty() ? std::vector<double>(m, 1.0) : weights;
  if (w.size() != m)
    throw InputError("--weights: " + std::to_string(w.size()) + " weights for " +
                     std::to_string(m) + " indexes");
  for (double v : w)
    if (!(v >= 0) || !std::isfinite(v)) throw InputError("--weights must be finite and >= 0");
  double sum = 0;
  for (double v : w) sum += v;
  if (!(sum > 0))
    throw InputError(
        "--weights are all 0: no index would rank the alternatives (give at least "
        "one positive weight)");
  if (!(rho > 0 && rho <= 1)) throw InputError("rho must be in (0, 1]");
  const std::size_t n = alts.size();
  auto label = [&](std::size_t j) {
    return j < index_names().size() ? index_names()[j] : "index " + std::to_string(j + 1);
  };
  GreyRanking g;
  g.used.assign(m, false);
  std::vector<std::vector<double>> delta(n, std::vector<double>(m, 0.0));
  for (std::size_t j = 0; j < m; ++j) {
    std::size_t defined = 0;
    double best = std::numeric_limits<double>::infinity(), worst = 0;
    for (const auto& a : alts)
      if (a.values[j]) {
        const double v = *a.values[j];
        if (!std::isfinite(v) || v < 0)
          throw InputError("alternative '" + a.name + "': " + label(j) +
                           " must be finite and >= 0 (smaller is better)");
        ++defined;
        best = std::min(best, v);
        worst = std::max(worst, v);
      }
    if (defined == 0 || w[j] == 0 || worst == 0) continue;
    if (defined != n)
      throw InputError(label(j) +
                       " is defined for some alternatives only (e.g. course control "
                       "has no cross-track error); give it weight 0 to leave it out");
    if (best == 0)
      throw InputError(label(j) +
                       ": the best value is 0, so x / x0 (thesis 5.67) is undefined; "
                       "give it weight 0 to leave it out");
    g.used[j] = true;
    for (std::size_t i = 0; i < n; ++i) delta[i][j] = std::abs(1.0 - *alts[i].values[j] / best);
  }
  double dmin = std::numeric_limits<double>::infinity(), dmax = 0, wsum = 0;
  for (std::size_t j = 0; j < m; ++j)
    if (g.used[j]) {
      wsum += w[j];
      for (std::size_t i = 0; i < n; ++i) {
        dmin = std::min(dmin, delta[i][j]);
        dmax = std::max(dmax, delta[i][j]);
      }
    }
  g.coefficient.assign(n, std::vector<double>(m, std::numeric_limits<double>::quiet_NaN()));
  g.degree.assign(n, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (wsum == 0) continue;  // nothing to tell the alternatives apart: all equal
    double s = 0;
    for (std::size_t j = 0; j < m; ++j)
      if (g.used[j]) {
        // (5.71); all Deltas 0 (identical alternatives) gives xi = 1
        g.coefficient[i][j] = dmax > 0 ? (dmin + rho * dmax) / (delta[i][j] + rho * dmax) : 1.0;
        s += w[j] * g.coefficient[i][j];
      }
    g.degree[i] = s / wsum;  // (5.73)
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return g.degree[a] > g.degree[b]; });
  g.rank.assign(n, 0);
  for (std::size_t k = 0; k < n; ++k) g.rank[order[k]] = static_cast<int>(k + 1);
  return g;
}

}  // namespace ftsim::analysis
