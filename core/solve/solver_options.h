#pragma once
/// What a solve is asked to do: the scenario's `solver` section, and the one
/// options type every adapter takes.

#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

namespace kleg {

/// A number for one backend, written `solver.<section>.<key>` (kleg-ipm's
/// `solver.ipm.max_soc`, say). Carried as plain data: the adapter that reads
/// the section checks it (Solver::checkOptions), the others refuse it.
struct BackendSetting {
  std::string section;  ///< "ipm"
  std::string key;      ///< "max_soc"
  double value = 0.0;
  std::string file;     ///< where it was written: the scenario, or "--set ..."
  int line = 0;         ///< 1-based; 0 when unknown
};

struct SolverOptions {
  /// The tightest tolerance a solve may be asked for. A double carries about
  /// 16 significant digits and the rows' values are of order 10², so a row
  /// cannot be evaluated closer than about 10⁻¹⁴ to its bound and a stop
  /// tighter than this could never be verified.
  static constexpr double kMinTolerance = 1e-12;

  std::string name = "kleg-ipm";  ///< the adapter, by its registered name
  int max_iterations = 500;
  double tolerance = 1e-6;      ///< optimality and constraint violation; at least kMinTolerance
  double time_limit = std::numeric_limits<double>::infinity();  ///< wall seconds
  bool limited_memory = false;  ///< quasi-Newton Hessian instead of the exact one (Ipopt)
  bool verbose = true;          ///< one progress line per iteration on `log`
  /// "point_mass": the point-mass relaxation is solved first and its solution
  /// starts the scenario's model; "drawn": with robot.swing: optimized, the
  /// plan with drawn swings is solved first to a loose tolerance and its
  /// solution and multipliers start the optimized one; empty: the plain
  /// initial guess. The adapters ignore it: whoever drives the solves reads it.
  std::string warm_start;
  std::ostream* log = nullptr;  ///< defaults to std::cout
  /// The scenario's backend sections, in the order written.
  std::vector<BackendSetting> backend_settings;

  /// Empty when the options can be used; else the first bad field and why,
  /// as "tolerance: must be positive". Every adapter checks it before solving.
  std::string validate() const;
};

}  // namespace kleg
