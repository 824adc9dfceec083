add_executable(kleg_bench bench_plan.cpp)
set_target_properties(kleg_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(kleg_bench PRIVATE kleg_phases kleg_solvers)
target_compile_definitions(kleg_bench PRIVATE KLEG_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
# `cmake --build build --target bench` prints the figures.
add_custom_target(bench COMMAND kleg_bench DEPENDS kleg_bench USES_TERMINAL)

# The model ladder: centroidal against rigid_body, the turn, and every
# example with and without the point-mass warm start.
add_executable(kleg_bench_models bench_models.cpp)
set_target_properties(kleg_bench_models PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(kleg_bench_models PRIVATE kleg_phases kleg_solvers)
target_compile_definitions(kleg_bench_models PRIVATE KLEG_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
                                                     KLEG_JUMP_PLUGIN="$<TARGET_FILE:kleg_jump_phase>")
add_dependencies(kleg_bench_models kleg_jump_phase)
add_custom_target(bench_models COMMAND kleg_bench_models DEPENDS kleg_bench_models USES_TERMINAL)

# The Python package: kleg.plan's overhead and a sweep on 2 workers (bench_python.py).
if(TARGET kleg_python)
  add_custom_target(bench_python
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python
            ${KLEG_PYTHON_INTERPRETER} ${CMAKE_CURRENT_SOURCE_DIR}/bench_python.py
    DEPENDS kleg_python USES_TERMINAL)
endif()
