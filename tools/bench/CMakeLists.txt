# kleg_add_bench(<name> <sources>... [LIBRARIES <lib>...] [DEFINITIONS <def>...]
#                [DEPENDS <target>...]): the program <name> in <build>/bin, told
# where the examples are (KLEG_EXAMPLES_DIR), and a target that runs it and
# prints the figures, named as the program without its kleg_ prefix
# (`cmake --build build --target bench` runs kleg_bench).
find_package(CLI11 REQUIRED)

# The benchmarks' command line, CLI11 compiled once for all of them.
add_library(kleg_bench_command_line STATIC bench_command_line.cpp)
target_link_libraries(kleg_bench_command_line PRIVATE CLI11::CLI11)

function(kleg_add_bench name)
  cmake_parse_arguments(PARSE_ARGV 1 BENCH "" "" "LIBRARIES;DEFINITIONS;DEPENDS")
  add_executable(${name} ${BENCH_UNPARSED_ARGUMENTS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  target_link_libraries(${name} PRIVATE kleg_bench_command_line ${BENCH_LIBRARIES})
  target_compile_definitions(${name} PRIVATE KLEG_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples" ${BENCH_DEFINITIONS})
  if(BENCH_DEPENDS)
    add_dependencies(${name} ${BENCH_DEPENDS})
  endif()
  string(REGEX REPLACE "^kleg_" "" run ${name})
  add_custom_target(${run} COMMAND ${name} DEPENDS ${name} USES_TERMINAL)
endfunction()

# The solvers side by side as the grid is refined.
kleg_add_bench(kleg_bench bench_plan.cpp LIBRARIES kleg_phases kleg_solvers)

# kleg-ipm per iteration against another build's kleg_bench (an earlier
# commit's, say), interleaved, with Ipopt in the same run.
kleg_add_bench(kleg_bench_baseline bench_baseline.cpp
               DEFINITIONS KLEG_BENCH_BINARY="$<TARGET_FILE:kleg_bench>" DEPENDS kleg_bench)

# The pre-checks before assembly on the trot: each, and all of them, against 1 ms.
kleg_add_bench(kleg_bench_checks bench_checks.cpp LIBRARIES kleg_phases)

# The model ladder: centroidal against rigid_body, the turn, and every
# example with and without the point-mass warm start.
kleg_add_bench(kleg_bench_models bench_models.cpp LIBRARIES kleg_phases kleg_solvers
               DEFINITIONS KLEG_JUMP_PLUGIN="$<TARGET_FILE:kleg_jump_phase>" DEPENDS kleg_jump_phase)

# The whole `kleg plan` process over a gap, terrain pass included: gap_wide
# against gap.yaml, the baseline.
kleg_add_bench(kleg_bench_gap bench_gap.cpp LIBRARIES nlohmann_json::nlohmann_json
               DEFINITIONS KLEG_BINARY="$<TARGET_FILE:kleg_cli>" DEPENDS kleg_cli)

# kleg's start: the whole process of --version, check and plan --no-plots.
kleg_add_bench(kleg_bench_startup bench_startup.cpp LIBRARIES nlohmann_json::nlohmann_json
               DEFINITIONS KLEG_BINARY="$<TARGET_FILE:kleg_cli>" DEPENDS kleg_cli)

# The trot with optimized phase durations beside its written durations.
kleg_add_bench(kleg_bench_durations bench_durations.cpp LIBRARIES kleg_phases kleg_solvers)

# The trot with optimized swing feet beside its drawn ones, over the grid.
kleg_add_bench(kleg_bench_swing bench_swing.cpp LIBRARIES kleg_phases kleg_solvers)

# The closed loop of quadruped_mpc per solver: warm with multipliers, warm
# with x only, and cold.
kleg_add_bench(kleg_bench_mpc bench_mpc.cpp LIBRARIES kleg_phases kleg_replan)

# The Python package: kleg.plan's overhead and a sweep on 2 workers (bench_python.py).
if(TARGET kleg_python)
  add_custom_target(bench_python
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python
            ${KLEG_PYTHON_INTERPRETER} ${CMAKE_CURRENT_SOURCE_DIR}/bench_python.py
    DEPENDS kleg_python USES_TERMINAL)
endif()

# A URDF robot's derivation, cold and from the cache (Go2 by default).
if(TARGET kleg_robot)
  kleg_add_bench(kleg_bench_robot bench_robot.cpp LIBRARIES kleg_robot)
endif()

# kleg simulate's real-time factor on the Go2 trot (where MuJoCo and the
# robot layer, which plans it, are built).
if(TARGET kleg_simulate AND TARGET kleg_robot)
  kleg_add_bench(kleg_bench_simulate bench_simulate.cpp LIBRARIES kleg_simulate
                 DEFINITIONS KLEG_BINARY="$<TARGET_FILE:kleg_cli>" DEPENDS kleg_cli)
endif()

# The plan in joint space of a Go2 trot beside its solve (a robot from its
# URDF: where the robot layer is built). Its Go2 is derived with Pinocchio,
# found again here as tools/robot finds it.
if(TARGET kleg_robot)
  set(kleg_saved_prefix_path ${CMAKE_PREFIX_PATH})
  list(PREPEND CMAKE_PREFIX_PATH ${KLEG_PINOCCHIO_PREFIX})
  find_package(pinocchio 4.1 CONFIG REQUIRED PATHS ${KLEG_PINOCCHIO_PREFIX} NO_DEFAULT_PATH)
  set(CMAKE_PREFIX_PATH ${kleg_saved_prefix_path})
  kleg_add_bench(kleg_bench_joint_space bench_joint_space.cpp
                 LIBRARIES kleg_phases kleg_solvers kleg_robot pinocchio::pinocchio_default
                 DEFINITIONS KLEG_ROBOTS_DIR="${KLEG_PINOCCHIO_PREFIX}/share/example-robot-data/robots")
  target_include_directories(kleg_bench_joint_space SYSTEM BEFORE PRIVATE ${KLEG_PINOCCHIO_PREFIX}/include/eigen3)
  set_target_properties(kleg_bench_joint_space PROPERTIES BUILD_RPATH "${KLEG_PINOCCHIO_PREFIX}/lib")
endif()

# The stone search on stepping stones, 10, 100 and 1000 of them.
kleg_add_bench(kleg_bench_stones bench_stones.cpp LIBRARIES kleg_phases)
