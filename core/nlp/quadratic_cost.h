#pragma once
/// A least-squares cost block ½ w Σ_r (a_rᵀ x − b_r)² with constant sparse a_r.
/// Every term of the kleg objective has this form (momentum, force,
/// foothold and orientation tracking), which gives an exact constant Hessian w AᵀA and lets
/// least-squares solvers take the residuals directly.

#include <string>
#include <vector>

namespace kleg {

/// The objective_terms of solution.json.
enum class CostTerm { kLinearMomentum, kAngularMomentum, kForce, kFoothold, kOrientation, kSwing, kOther };

const char* costTermName(CostTerm term);

struct QuadraticCost {
  struct Coefficient {
    int row;     ///< residual index within the block
    int col;     ///< variable index
    double value;
  };

  std::string name;
  CostTerm term = CostTerm::kOther;
  double weight = 1.0;
  std::vector<Coefficient> coefficients;
  std::vector<double> targets;  ///< b_r, one per residual

  int residualCount() const { return static_cast<int>(targets.size()); }

  /// Adds residuals x[index + j] − target[j] for j = 0..n−1.
  void addTracking(int index, const double* target, int n);
};

}  // namespace kleg
