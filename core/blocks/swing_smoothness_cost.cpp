#include "kleg/core/blocks/swing_smoothness_cost.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace kleg {

QuadraticCost swingSmoothnessCost(const Layout& layout, double weight) {
  // ½ (2 w_P) Σ r² with r = (P_{j+1} − 2 P_j + P_{j−1}) / Δt² per axis.
  QuadraticCost cost{"swing smoothness", CostTerm::kSwing, 2.0 * weight, {}, {}};
  const double scale = 1.0 / (layout.dt * layout.dt);
  for (const AirRun& run : layout.air_runs) {
    const int a = run.first, end = run.last + 1;
    std::vector<int> at;  // P_j for j = a..b+1
    for (int j = a; j <= end; ++j) at.push_back(layout.airFootIndex(run, j));
    if (std::find(at.begin(), at.end(), -1) != at.end()) continue;
    const auto position = [&](int j) { return at[static_cast<std::size_t>(std::clamp(j, a, end) - a)]; };
    for (int j = a; j <= end; ++j) {
      // A ghost knot folds into its end knot: their coefficients add up, one entry per variable.
      std::vector<std::pair<int, double>> terms;
      for (const auto& [knot_of_term, c] : {std::pair{j + 1, 1.0}, std::pair{j, -2.0}, std::pair{j - 1, 1.0}}) {
        const int knot = knot_of_term;  // a lambda may not capture a structured binding in C++17
        const auto same = std::find_if(terms.begin(), terms.end(), [&](const auto& t) { return t.first == position(knot); });
        if (same == terms.end())
          terms.emplace_back(position(knot), c);
        else
          same->second += c;
      }
      for (int axis = 0; axis < 3; ++axis) {
        const int r = cost.residualCount();
        for (const auto& [index, c] : terms)
          if (c != 0.0) cost.coefficients.push_back({r, index + axis, c * scale});
        cost.targets.push_back(0.0);
      }
    }
  }
  return cost;
}

}  // namespace kleg
