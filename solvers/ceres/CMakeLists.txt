option(KLEG_WITH_CERES "Build the Ceres soft-constraint solver adapter" ON)
if(KLEG_WITH_CERES)
  find_package(Ceres REQUIRED)
  kleg_add_solver(NAME ceres CLASS CeresSoftConstraintSolver HEADER ceres_solver.h SOURCES ceres_solver.cpp
    LIBRARIES Ceres::ceres)
endif()
