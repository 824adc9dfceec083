option(KLEG_WITH_IPM "Build kleg's own structure-exploiting interior point solver" ON)
if(KLEG_WITH_IPM)
  kleg_add_solver(NAME kleg-ipm CLASS IpmSolver HEADER ipm_solver.h SOURCES ipm_solver.cpp interior_point.cpp
    filter.cpp ipm_options.cpp derivatives.cpp newton_system.cpp bounds.cpp staged_kkt.cpp kkt_cache.cpp
    front_layout.cpp jacobian_order.cpp diagonal_columns.cpp stage_analysis.cpp condensed_fronts.cpp split_fronts.cpp
    restoration.cpp centrality_correctors.cpp)
endif()
