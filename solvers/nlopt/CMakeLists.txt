option(KLEG_WITH_NLOPT "Build the NLopt SLSQP solver adapter" ON)
if(KLEG_WITH_NLOPT)
  find_package(NLopt REQUIRED)
  kleg_add_solver(NAME nlopt-slsqp CLASS NloptSlsqpSolver HEADER nlopt_slsqp_solver.h SOURCES nlopt_slsqp_solver.cpp
    LIBRARIES NLopt::nlopt)
endif()
