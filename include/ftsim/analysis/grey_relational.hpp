#pragma once
// Controller selection by grey relational analysis (thesis 5.10.3, (5.66)-(5.73)) over the five
// performance indexes of 5.10.2 (mTEI, MTE, mRI, mRTV, mHEI; smaller is better for all five):
//   reference x0(j) = the best (smallest) value of attribute j over the alternatives (5.66),
//   x_i'(j) = x_i(j) / x0(j) (5.67), Delta_i(j) = |x0'(j) - x_i'(j)| = x_i'(j) - 1 (5.69),
//   xi_i(j) = (min_i min_j Delta + rho max_i max_j Delta) / (Delta_i(j) + rho max max Delta)
//   (5.71, rho = 0.5), gamma_i = sum_j w_j xi_i(j) / sum_j w_j (5.73 with w_j = 1: the thesis
//   weighs the five criteria equally). The best alternative has the largest gamma_i.
#include <optional>
#include <string>
#include <vector>

namespace ftsim::analysis {

inline const std::vector<std::string>& index_names() {
  static const std::vector<std::string> n{"mTEI", "MTE", "mRI", "mRTV", "mHEI"};
  return n;
}

struct Alternative {
  std::string name;
  std::vector<std::optional<double>> values;  // one per attribute; nullopt = not defined
};

struct GreyRanking {
  std::vector<double> degree;                    // gamma_i per alternative
  std::vector<int> rank;                         // 1 = best
  std::vector<std::vector<double>> coefficient;  // xi_i(j); NaN for attributes left out
  std::vector<bool> used;                        // attributes that entered the degree
};

/// Rank the alternatives. weights: one per attribute (empty = all 1). An attribute left out of
/// the degree: weight 0, or undefined (nullopt) for every alternative, or 0 for every one.
/// InputError when an attribute is defined for some alternatives only, when its best value is 0
/// while others are not (x_i / x0 undefined), when a value is negative or not finite, or when
/// fewer than one alternative is given.
GreyRanking grey_relational_ranking(const std::vector<Alternative>& alts,
                                    const std::vector<double>& weights = {}, double rho = 0.5);

}  // namespace ftsim::analysis
