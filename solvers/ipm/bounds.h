#pragma once
/// One view over the four bound families of kleg-ipm: the lower and upper
/// bounds of the free variables with a finite bound, and of the slacks of
/// the inequality rows. Every loop over the bounds (fraction to the
/// boundary, complementarity, Σ, Mehrotra's terms, the optimality error)
/// visits them through it, in one order: variable by variable, lower before
/// upper, then row by row. Sums over the bounds depend on that order.

#include <Eigen/Core>
#include <cmath>
#include <utility>
#include <vector>

namespace kleg {

/// How the method sees a row of g: an equality, an inequality with a
/// slack, or a row free on both sides that it leaves out.
enum class RowKind { kEquality, kInequality, kFree };

enum class BoundFamily : unsigned char { kLowerX, kUpperX, kLowerS, kUpperS };

/// One finite bound at a point.
struct Bound {
  BoundFamily family;
  int index;    ///< the variable j or the row r
  double sign;  ///< +1 on a lower bound, −1 on an upper one: ∂gap/∂(x_j or s_r)
  double gap;   ///< x_j − x_L, x_U − x_j, s_r − g_L or g_U − s_r
  bool onSlack() const { return family == BoundFamily::kLowerS || family == BoundFamily::kUpperS; }
};

/// The entry of `b` among four per-family vectors (x's lower, x's upper, s's
/// lower, s's upper).
template <typename Vector>
auto& atBound(const Bound& b, Vector& lower_x, Vector& upper_x, Vector& lower_s, Vector& upper_s) {
  switch (b.family) {
    case BoundFamily::kLowerX: return lower_x[b.index];
    case BoundFamily::kUpperX: return upper_x[b.index];
    case BoundFamily::kLowerS: return lower_s[b.index];
    default: return upper_s[b.index];
  }
}

/// One value per bound, stored by family (zero where a side has no bound).
struct PerBound {
  Eigen::VectorXd lower_x, upper_x, lower_s, upper_s;
  void setZero(int n, int m) { lower_x.setZero(n), upper_x.setZero(n), lower_s.setZero(m), upper_s.setZero(m); }
  double& operator[](const Bound& b) { return atBound(b, lower_x, upper_x, lower_s, upper_s); }
  double operator[](const Bound& b) const { return atBound(b, lower_x, upper_x, lower_s, upper_s); }
};

/// Per variable: x_L = x_U, left out of the method.
std::vector<char> fixedVariables(const Eigen::VectorXd& xl, const Eigen::VectorXd& xu);
/// Per row: an equality (g_L = g_U), an inequality (a finite side) or free.
std::vector<RowKind> rowKinds(const Eigen::VectorXd& gl, const Eigen::VectorXd& gu);
/// The variables that are not fixed and have a finite bound.
std::vector<int> boundedVariables(const Eigen::VectorXd& xl, const Eigen::VectorXd& xu, const std::vector<char>& fixed);
/// The rows of kind kInequality.
std::vector<int> inequalityRows(const std::vector<RowKind>& kind);

class Bounds {
 public:
  /// The variables' bounds [xl, xu] and the rows' [gl, gu]; `bounded` the
  /// free variables with a finite bound, `inequalities` the rows with a slack.
  Bounds(const Eigen::VectorXd& xl, const Eigen::VectorXd& xu, const Eigen::VectorXd& gl, const Eigen::VectorXd& gu,
         std::vector<int> bounded, std::vector<int> inequalities)
      : xl_(xl), xu_(xu), gl_(gl), gu_(gu), bounded_(std::move(bounded)), inequalities_(std::move(inequalities)) {
    for (const int j : bounded_) {
      if (std::isfinite(xl_[j])) lower_x_.push_back(j);
      if (std::isfinite(xu_[j])) upper_x_.push_back(j);
    }
    for (const int r : inequalities_) {
      if (std::isfinite(gl_[r])) lower_s_.push_back(r);
      if (std::isfinite(gu_[r])) upper_s_.push_back(r);
    }
  }

  const std::vector<int>& bounded() const { return bounded_; }
  const std::vector<int>& inequalities() const { return inequalities_; }

  /// f(Bound) for each finite bound of variable j at x (none for a fixed one
  /// is the caller's to ensure), lower first.
  template <typename F>
  void ofVariable(int j, const Eigen::VectorXd& x, F&& f) const {
    if (std::isfinite(xl_[j])) f(Bound{BoundFamily::kLowerX, j, 1.0, x[j] - xl_[j]});
    if (std::isfinite(xu_[j])) f(Bound{BoundFamily::kUpperX, j, -1.0, xu_[j] - x[j]});
  }
  /// The same for the slack s_r of an inequality row.
  template <typename F>
  void ofRow(int r, const Eigen::VectorXd& s, F&& f) const {
    if (std::isfinite(gl_[r])) f(Bound{BoundFamily::kLowerS, r, 1.0, s[r] - gl_[r]});
    if (std::isfinite(gu_[r])) f(Bound{BoundFamily::kUpperS, r, -1.0, gu_[r] - s[r]});
  }
  /// f(Bound) for every bound at (x, s), in the view's order.
  template <typename F>
  void forEach(const Eigen::VectorXd& x, const Eigen::VectorXd& s, F&& f) const {
    for (const int j : bounded_) ofVariable(j, x, f);
    for (const int r : inequalities_) ofRow(r, s, f);
  }
  /// The same bounds family by family, each family's indices in one list:
  /// no test of which sides are finite, and a family known in each loop.
  /// Only for passes whose result does not depend on the order (minima,
  /// each bound's own update), never for sums.
  template <typename F>
  void forEachByFamily(const Eigen::VectorXd& x, const Eigen::VectorXd& s, F&& f) const {
    for (const int j : lower_x_) f(Bound{BoundFamily::kLowerX, j, 1.0, x[j] - xl_[j]});
    for (const int j : upper_x_) f(Bound{BoundFamily::kUpperX, j, -1.0, xu_[j] - x[j]});
    for (const int r : lower_s_) f(Bound{BoundFamily::kLowerS, r, 1.0, s[r] - gl_[r]});
    for (const int r : upper_s_) f(Bound{BoundFamily::kUpperS, r, -1.0, gu_[r] - s[r]});
  }

 private:
  const Eigen::VectorXd &xl_, &xu_, &gl_, &gu_;
  std::vector<int> bounded_, inequalities_;
  std::vector<int> lower_x_, upper_x_, lower_s_, upper_s_;  // the indices with a finite bound, per family
};

}  // namespace kleg
