#include "kleg/core/problem/swing_multipliers.h"

#include <cmath>
#include <limits>
#include <vector>

#include "kleg/core/terrain_pass/swing_guess.h"

namespace kleg {
namespace {

// A row within this of its bound at the guess is one the guess holds (it
// keeps them kSwingGuessMargin inside) [m].
constexpr double kHeldGap = 2.0 * kSwingGuessMargin;

}  // namespace

Eigen::VectorXd swingMultipliers(const Problem& problem, const Layout& layout) {
  const int m = problem.constraintCount();
  Eigen::VectorXd y = Eigen::VectorXd::Zero(m);
  std::vector<char> height(static_cast<std::size_t>(problem.variableCount()), 0);  // P^z of a swing foot
  bool any = false;
  for (const int p : layout.swing)
    if (p >= 0) height[static_cast<std::size_t>(p + 2)] = 1, any = true;
  if (!any) return y;

  const Eigen::VectorXd& x = problem.initialGuess();
  Eigen::VectorXd gradient(problem.variableCount()), g(m);
  const SparsityPattern& pattern = problem.jacobianPattern();
  std::vector<double> jacobian(static_cast<std::size_t>(pattern.nonZeros()));
  if (!problem.objectiveGradient(x.data(), gradient.data()).ok() || !problem.constraints(x.data(), g.data()).ok() ||
      !problem.jacobianValues(x.data(), jacobian.data()).ok())
    return y;

  // Per P^z, the row through it with the nearest bound on the side its
  // gradient presses against: a·(−∂f/∂P^z) < 0 lowers g_r towards g_L.
  const Eigen::VectorXd &lower = problem.constraintLower(), &upper = problem.constraintUpper();
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> nearest(height.size(), infinity);
  std::vector<int> row_of(height.size(), -1);
  std::vector<double> coefficient_of(height.size(), 0.0);
  for (int e = 0; e < pattern.nonZeros(); ++e) {
    const int j = pattern.cols[e], r = pattern.rows[e];
    const double a = jacobian[static_cast<std::size_t>(e)], d = gradient[j];
    if (!height[static_cast<std::size_t>(j)] || a == 0.0 || d == 0.0) continue;
    const bool towards_lower = a * d > 0.0;
    const double gap = towards_lower ? g[r] - lower[r] : upper[r] - g[r];
    if (!(gap <= kHeldGap) || gap >= nearest[static_cast<std::size_t>(j)]) continue;
    nearest[static_cast<std::size_t>(j)] = gap;
    row_of[static_cast<std::size_t>(j)] = r;
    coefficient_of[static_cast<std::size_t>(j)] = a;
  }
  for (std::size_t j = 0; j < height.size(); ++j)
    if (row_of[j] >= 0) y[row_of[j]] = -gradient[static_cast<Eigen::Index>(j)] / coefficient_of[j];
  return y;
}

}  // namespace kleg
