# kleg_replan: receding-horizon replanning and its closed loop, above core and
# the solver registry (it drives a solver it makes by name).
add_library(kleg_replan SHARED plant.cpp replanner.cpp closed_loop.cpp freed_memory.cpp)
add_library(kleg::replan ALIAS kleg_replan)
kleg_layer(kleg_replan replan)
target_link_libraries(kleg_replan PUBLIC kleg_core kleg_solvers)
