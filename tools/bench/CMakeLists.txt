add_executable(kleg_bench bench_plan.cpp)
set_target_properties(kleg_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(kleg_bench PRIVATE kleg_phases kleg_solvers)
target_compile_definitions(kleg_bench PRIVATE KLEG_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
# `cmake --build build --target bench` prints the figures.
add_custom_target(bench COMMAND kleg_bench DEPENDS kleg_bench USES_TERMINAL)
