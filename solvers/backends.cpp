#include "kleg/solvers/backends.h"

#include "kleg/solvers/solver_registry.h"
#ifdef KLEG_WITH_IPOPT
#include "kleg/solvers/ipopt/ipopt_solver.h"
#endif
#ifdef KLEG_WITH_NLOPT
#include "kleg/solvers/nlopt/nlopt_slsqp_solver.h"
#endif
#ifdef KLEG_WITH_CERES
#include "kleg/solvers/ceres/ceres_solver.h"
#endif

namespace kleg {

void registerBuiltinSolvers(SolverRegistry& registry) {
#ifdef KLEG_WITH_IPOPT
  registry.add("ipopt", [] { return std::make_unique<IpoptSolver>(); });
#endif
#ifdef KLEG_WITH_NLOPT
  registry.add("nlopt-slsqp", [] { return std::make_unique<NloptSlsqpSolver>(); });
#endif
#ifdef KLEG_WITH_CERES
  registry.add("ceres", [] { return std::make_unique<CeresSoftConstraintSolver>(); });
#endif
  (void)registry;
}

}  // namespace kleg
