#pragma once
/// The layout of a StagedKkt's fronts, which both of their forms (the
/// condensed and the split one) factor over: which variables each front
/// holds, and which rows and Hessian entries it assembles, at what
/// positions. Made by analyseStages (stage_analysis.h).

#include <Eigen/Core>
#include <array>
#include <vector>

namespace kleg {

/// One front: the p variables it pivots on, then the r it hands on.
struct FrontVariables {
  int pivots = 0;              ///< p: eliminated here
  int handed = 0;              ///< r: handed to the next front
  std::vector<int> variables;  ///< global index of each of the p + r positions
  std::vector<int> next;       ///< position in the next front of each handed position

  int size() const { return pivots + handed; }
};

struct FrontLayout {
  std::vector<FrontVariables> fronts;
  // Jacobian entries of row r, fixed columns left out, by rising position in
  // the row's front: row_entry[row_start[r] ...], that position row_position[e].
  std::vector<int> row_start, row_entry, row_position;
  // Rows and Hessian entries in the order of their fronts: front s holds
  // rows_by_front[front_rows[s] ...], hessian_by_front[front_hessian[s] ...].
  std::vector<int> rows_by_front, front_rows, hessian_by_front, front_hessian;
  /// Per e of hessian_by_front: the front positions of the entry's row and column.
  std::vector<std::array<int, 2>> hessian_positions;
  std::vector<int> pivot_front, pivot_position;  ///< per variable; −1: fixed
  int variable_count = 0;
  int coupling_count = 0;  ///< variables coupling several stages

  int rowEntries(int row) const { return row_start[row + 1] - row_start[row]; }
  int widestFront() const;
  int widestHanded() const;
  int widestRow() const;

  /// t = the pivots' part of b in front s, 0 at the handed positions, plus
  /// the r values front s − 1 hands on (`handed`) at their positions.
  void loadFront(int s, const Eigen::VectorXd& b, const double* handed, Eigen::VectorXd& t) const;
  /// b[j] = value(s, i) for the variable j at pivot i of front s, 0 when j is fixed.
  template <typename Value>
  void unload(Eigen::VectorXd& b, Value&& value) const {
    for (int j = 0; j < variable_count; ++j) b[j] = pivot_front[j] >= 0 ? value(pivot_front[j], pivot_position[j]) : 0.0;
  }
};

/// Multiply-adds of a dense Cholesky of `pivots` pivots and the Schur
/// complement it hands on to `handed` positions.
double frontCost(double pivots, double handed);
/// Multiply-adds of one solve (forward and backward) with such a front.
double frontSolveCost(double pivots, double handed);

}  // namespace kleg
