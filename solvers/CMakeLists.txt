target_sources(kleg PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/solver.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/solver_registry.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/progress.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/backends.cpp)

# One option per backend; each links PRIVATE so no public header names it,
# and KLEG_WITH_<NAME> tells backends.cpp to register it.
function(kleg_backend option source target)
  if(${option} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${source})
    target_sources(kleg PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${source})
    target_link_libraries(kleg PRIVATE ${target})
    target_compile_definitions(kleg PRIVATE ${option})
  endif()
endfunction()

if(KLEG_WITH_IPOPT)
  pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
endif()
if(KLEG_WITH_NLOPT)
  find_package(NLopt REQUIRED)
endif()
if(KLEG_WITH_CERES)
  find_package(Ceres REQUIRED)
endif()
kleg_backend(KLEG_WITH_IPOPT ipopt/ipopt_solver.cpp PkgConfig::IPOPT)
kleg_backend(KLEG_WITH_NLOPT nlopt/nlopt_slsqp_solver.cpp NLopt::nlopt)
kleg_backend(KLEG_WITH_CERES ceres/ceres_solver.cpp Ceres::ceres)
