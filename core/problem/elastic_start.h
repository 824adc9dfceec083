#pragma once
/// The elastic first knot of a receding window. A window starts from a
/// measured state with the feet already down where they stand, so the reach
/// box of each such foot at the window's first interval is a function of the
/// window's data alone: after a push has pitched the body it can lie outside
/// its box, and then no iterate meets that row. Softened with an L1 slack,
///
///   min f + ρ (p + n)  s.t.  lower ≤ g − p + n ≤ upper,  p, n ≥ 0,
///
/// a row whose value the data fixes has p + n equal to its violation for
/// any ρ > 0, the rest of the problem untouched: the elastic window is the
/// window with that row's bounds moved past its value. This does that, with
/// no variable added (the fronts of the staged solve stay the shape's), and
/// reports the slack. Plans never use it; replanning windows do.

#include <cstddef>
#include <vector>

#include "kleg/core/problem/planning_problem.h"

namespace kleg {

/// How far beyond its value a softened row's bound is moved [m]: the row
/// stays inactive, so it has no multiplier and leaves the equality rows of
/// the data that fix it their own.
constexpr double kElasticMargin = 1e-3;

/// The slack a window's first interval needed.
struct StartSlack {
  double largest = 0.0;  ///< [m] the largest violation of a softened row (0: every row met)
  int rows = 0;          ///< the rows softened
};

class ElasticStart {
 public:
  /// Finds the reach rows of the first interval of `problem` (as assembled,
  /// its bounds the robot's boxes) for the feet of task.stance_feet.
  explicit ElasticStart(const PlanningProblem& problem);

  /// Gives the rows of `problem` (of the shape this was made for, its data
  /// updated to a window) their boxes again, moved past each value the
  /// window's start state and stance feet give that lies outside its box.
  StartSlack apply(PlanningProblem& problem);

  /// The rows it watches.
  int rowCount() const { return row_count_; }

 private:
  struct Row {
    int row;              ///< in its block
    double lower, upper;  ///< the box
  };
  struct BlockRows {
    std::size_t block;
    std::vector<Row> rows;
    bool widened = false;  ///< its bounds are not the boxes now
  };
  std::vector<BlockRows> blocks_;
  int row_count_ = 0;
  Eigen::VectorXd x_, g_, lower_, upper_;  // reused by apply()
};

}  // namespace kleg
