#include "kleg/solvers/ipm/front_layout.h"

#include <algorithm>

namespace kleg {

int FrontLayout::widestFront() const {
  int widest = 0;
  for (const FrontVariables& f : fronts) widest = std::max(widest, f.size());
  return widest;
}

int FrontLayout::widestHanded() const {
  int widest = 0;
  for (const FrontVariables& f : fronts) widest = std::max(widest, f.handed);
  return widest;
}

int FrontLayout::widestRow() const {
  int widest = 0;
  for (std::size_t r = 0; r + 1 < row_start.size(); ++r) widest = std::max(widest, rowEntries(static_cast<int>(r)));
  return widest;
}

void FrontLayout::loadFront(int s, const Eigen::VectorXd& b, const double* handed, Eigen::VectorXd& t) const {
  const FrontVariables& f = fronts[s];
  for (int i = 0; i < f.pivots; ++i) t[i] = b[f.variables[i]];
  t.tail(f.handed).setZero();
  if (s == 0) return;
  const FrontVariables& before = fronts[s - 1];
  for (int i = 0; i < before.handed; ++i) t[before.next[i]] += handed[i];
}

double frontSolveCost(double pivots, double handed) { return pivots * pivots + 2.0 * pivots * handed; }

double frontCost(double pivots, double handed) {
  return pivots * pivots * pivots / 6.0 + handed * pivots * pivots / 2.0 + handed * handed * pivots / 2.0;
}

}  // namespace kleg
