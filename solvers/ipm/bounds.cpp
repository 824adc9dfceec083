#include "kleg/solvers/ipm/bounds.h"

namespace kleg {

using Eigen::VectorXd;

namespace {

bool finite(double v) { return std::isfinite(v); }

}  // namespace

std::vector<char> fixedVariables(const VectorXd& xl, const VectorXd& xu) {
  std::vector<char> fixed(static_cast<std::size_t>(xl.size()));
  for (Eigen::Index j = 0; j < xl.size(); ++j) fixed[j] = xl[j] == xu[j];
  return fixed;
}

std::vector<RowKind> rowKinds(const VectorXd& gl, const VectorXd& gu) {
  std::vector<RowKind> kind(static_cast<std::size_t>(gl.size()), RowKind::kFree);
  for (Eigen::Index r = 0; r < gl.size(); ++r) {
    if (gl[r] == gu[r]) kind[r] = RowKind::kEquality;
    else if (finite(gl[r]) || finite(gu[r])) kind[r] = RowKind::kInequality;
  }
  return kind;
}

std::vector<int> boundedVariables(const VectorXd& xl, const VectorXd& xu, const std::vector<char>& fixed) {
  std::vector<int> bounded;
  for (int j = 0; j < static_cast<int>(xl.size()); ++j)
    if (!fixed[j] && (finite(xl[j]) || finite(xu[j]))) bounded.push_back(j);
  return bounded;
}

std::vector<int> inequalityRows(const std::vector<RowKind>& kind) {
  std::vector<int> rows;
  for (int r = 0; r < static_cast<int>(kind.size()); ++r)
    if (kind[r] == RowKind::kInequality) rows.push_back(r);
  return rows;
}

}  // namespace kleg
