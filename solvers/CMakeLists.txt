target_sources(kleg PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/solver.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/solver_registry.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/progress.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/backends.cpp)

# One option per backend; each links PRIVATE so no public header names it.
if(KLEG_WITH_IPOPT)
  pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
  target_sources(kleg PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/ipopt/ipopt_solver.cpp)
  target_link_libraries(kleg PRIVATE PkgConfig::IPOPT)
  target_compile_definitions(kleg PRIVATE KLEG_WITH_IPOPT)
endif()
if(KLEG_WITH_NLOPT AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/nlopt/nlopt_slsqp_solver.cpp)
  find_package(NLopt REQUIRED)
  target_sources(kleg PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/nlopt/nlopt_slsqp_solver.cpp)
  target_link_libraries(kleg PRIVATE NLopt::nlopt)
  target_compile_definitions(kleg PRIVATE KLEG_WITH_NLOPT)
endif()
if(KLEG_WITH_CERES AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ceres/ceres_solver.cpp)
  find_package(Ceres REQUIRED)
  target_sources(kleg PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/ceres/ceres_solver.cpp)
  target_link_libraries(kleg PRIVATE Ceres::ceres)
  target_compile_definitions(kleg PRIVATE KLEG_WITH_CERES)
endif()
