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

# The whole `kleg plan` process over a gap, terrain pass included: gap_wide
# against gap.yaml, the baseline.
add_executable(kleg_bench_gap bench_gap.cpp)
set_target_properties(kleg_bench_gap PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(kleg_bench_gap PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(kleg_bench_gap PRIVATE KLEG_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
                                                  KLEG_BINARY="$<TARGET_FILE:kleg_cli>")
add_dependencies(kleg_bench_gap kleg_cli)
add_custom_target(bench_gap COMMAND kleg_bench_gap DEPENDS kleg_bench_gap USES_TERMINAL)

# The trot with optimized phase durations beside its written durations.
add_executable(kleg_bench_durations bench_durations.cpp)
set_target_properties(kleg_bench_durations PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(kleg_bench_durations PRIVATE kleg_phases kleg_solvers)
target_compile_definitions(kleg_bench_durations PRIVATE KLEG_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
add_custom_target(bench_durations COMMAND kleg_bench_durations DEPENDS kleg_bench_durations USES_TERMINAL)

# The closed loop of quadruped_mpc per solver: warm with multipliers, warm
# with x only, and cold.
add_executable(kleg_bench_mpc bench_mpc.cpp)
set_target_properties(kleg_bench_mpc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(kleg_bench_mpc PRIVATE kleg_phases kleg_replan)
target_compile_definitions(kleg_bench_mpc PRIVATE KLEG_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
add_custom_target(bench_mpc COMMAND kleg_bench_mpc DEPENDS kleg_bench_mpc USES_TERMINAL)

# The Python package: kleg.plan's overhead and a sweep on 2 workers (bench_python.py).
if(TARGET kleg_python)
  add_custom_target(bench_python
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python
            ${KLEG_PYTHON_INTERPRETER} ${CMAKE_CURRENT_SOURCE_DIR}/bench_python.py
    DEPENDS kleg_python USES_TERMINAL)
endif()
