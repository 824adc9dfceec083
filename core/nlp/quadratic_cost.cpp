#include "kleg/core/nlp/quadratic_cost.h"

namespace kleg {

const char* costTermName(CostTerm term) {
  switch (term) {
    case CostTerm::kLinearMomentum: return "lin_mom";
    case CostTerm::kAngularMomentum: return "ang_mom";
    case CostTerm::kForce: return "force";
    case CostTerm::kFoothold: return "foothold";
    case CostTerm::kOrientation: return "orientation";
    case CostTerm::kSwing: return "swing";
    case CostTerm::kOther: return "other";
  }
  return "other";
}

void QuadraticCost::addTracking(int index, const double* target, int n) {
  for (int j = 0; j < n; ++j) {
    coefficients.push_back({residualCount(), index + j, 1.0});
    targets.push_back(target[j]);
  }
}

}  // namespace kleg
