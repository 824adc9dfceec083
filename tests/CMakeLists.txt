find_package(GTest REQUIRED)
include(GoogleTest)

# Each GoogleTest test its own ctest test and process, unless KLEG_TEST_SHARDS
# is a number: then each test program runs as that many processes, each one
# shard of its tests (GoogleTest's GTEST_TOTAL_SHARDS), in turn in one
# process. The sanitizers' tree does so: an instrumented process takes a
# quarter of a second to start, which a thousand tests would pay each.
set(KLEG_TEST_SHARDS "" CACHE STRING "Run each test program as this many shards (empty: one process a test)")
function(kleg_add_gtests target)
  if(NOT KLEG_TEST_SHARDS)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
    return()
  endif()
  math(EXPR last "${KLEG_TEST_SHARDS} - 1")
  foreach(shard RANGE ${last})
    add_test(NAME ${target}_shard_${shard} COMMAND ${target} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(${target}_shard_${shard} PROPERTIES TIMEOUT 1200
      ENVIRONMENT "GTEST_TOTAL_SHARDS=${KLEG_TEST_SHARDS};GTEST_SHARD_INDEX=${shard}")
  endforeach()
endfunction()

# One executable for every C++ test under tests/<area>/.
file(GLOB KLEG_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
# The plan in joint space sees Pinocchio (and its Boost): a program of its own.
file(GLOB KLEG_JOINT_SPACE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/robot/test_joint_space*.cpp)
list(REMOVE_ITEM KLEG_TEST_SOURCES ${KLEG_JOINT_SPACE_TEST_SOURCES})
# A backend's own tests only where it is built.
foreach(backend ipopt:ipopt_solver nlopt_slsqp:nlopt_slsqp ceres:ceres_solver kleg_ipm:ipm_solver kleg_ipm:ipm_durations
        kleg_ipm:ipm_parts kleg_ipm:ipm_steps kleg_ipm:ipm_diagonal_columns kleg_ipm:ipm_options_cli kleg_ipm:ipm_swings)
  string(REPLACE ":" ";" pair ${backend})
  list(GET pair 0 name)
  list(GET pair 1 file)
  if(NOT TARGET kleg_solver_${name})
    list(REMOVE_ITEM KLEG_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/solvers/test_${file}.cpp)
  endif()
endforeach()
# The robot layer's tests (tests/robot) where it is built (Pinocchio).
if(NOT TARGET kleg_robot)
  list(FILTER KLEG_TEST_SOURCES EXCLUDE REGEX "/robot/[^/]*\\.cpp$")
endif()
add_executable(kleg_tests ${KLEG_TEST_SOURCES})
target_compile_options(kleg_tests PRIVATE -Wall -Wextra)
target_include_directories(kleg_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
get_property(KLEG_SOLVER_TARGETS GLOBAL PROPERTY KLEG_SOLVER_TARGETS)
# yaml-cpp too: the screened load's test compares its nodes with yaml-cpp's own.
target_link_libraries(kleg_tests PRIVATE kleg kleg_jump_blocks kleg_replan kleg_schema ${KLEG_SOLVER_TARGETS} yaml-cpp
  GTest::gtest GTest::gtest_main)
if(TARGET kleg_robot)
  target_link_libraries(kleg_tests PRIVATE kleg_robot)
  target_compile_definitions(kleg_tests PRIVATE KLEG_TEST_ROBOT_LAYER
    KLEG_ROBOTS_DIR="${KLEG_PINOCCHIO_PREFIX}/share/example-robot-data/robots")
endif()
# kleg simulate's tests run the binary; they know whether it has MuJoCo.
if(TARGET kleg_simulate)
  target_compile_definitions(kleg_tests PRIVATE KLEG_TEST_SIMULATE)
endif()
target_compile_definitions(kleg_tests PRIVATE
  KLEG_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  KLEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  KLEG_BINARY="$<TARGET_FILE:kleg_cli>"
  KLEG_VERSION="${PROJECT_VERSION}")
add_dependencies(kleg_tests kleg_cli kleg_jump_phase kleg_not_a_plugin)
# The command line has kleg's layers and kleg-ipm linked in, except under the
# sanitizers (tools/kleg/CMakeLists.txt).
if(NOT KLEG_SANITIZE AND TARGET kleg_solver_kleg_ipm)
  target_compile_definitions(kleg_tests PRIVATE KLEG_TEST_LINKED_LAYERS)
endif()

# A library without the plugin entry point, for the loader's error path.
add_library(kleg_not_a_plugin MODULE phases/not_a_plugin.cpp)
set_target_properties(kleg_not_a_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${KLEG_PLUGIN_DIR})
# Plugins that misbehave, for the errors that must name them.
foreach(plugin replacing throwing failing_registration faulting miswritten_derivative)
  add_library(kleg_test_${plugin}_plugin MODULE phases/plugins/${plugin}_plugin.cpp)
  target_link_libraries(kleg_test_${plugin}_plugin PRIVATE kleg_phases)
  set_target_properties(kleg_test_${plugin}_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${KLEG_PLUGIN_DIR})
  add_dependencies(kleg_tests kleg_test_${plugin}_plugin)
endforeach()
# Under the sanitizers the tests' own code is built without optimization:
# it is thin (it calls the libraries and the kleg binary, which keep -O1),
# and unoptimized it compiles in under half the time.
# Optimized builds compile it at -O1: the code it runs is the libraries',
# and at -O1 a test compiles in 0.6 of the time it takes at -O3.
if(KLEG_SANITIZE)
  target_compile_options(kleg_tests PRIVATE -O0)
elseif(CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
  target_compile_options(kleg_tests PRIVATE -O1)
endif()
kleg_add_gtests(kleg_tests)

if(TARGET kleg_robot)
  # Imported targets are seen only where they were found: found again, as
  # tools/robot finds them (the prefix first, for its Boost).
  set(kleg_saved_prefix_path ${CMAKE_PREFIX_PATH})
  list(PREPEND CMAKE_PREFIX_PATH ${KLEG_PINOCCHIO_PREFIX})
  find_package(pinocchio 4.1 CONFIG REQUIRED PATHS ${KLEG_PINOCCHIO_PREFIX} NO_DEFAULT_PATH)
  set(CMAKE_PREFIX_PATH ${kleg_saved_prefix_path})
  add_executable(kleg_joint_space_tests ${KLEG_JOINT_SPACE_TEST_SOURCES})
  target_compile_options(kleg_joint_space_tests PRIVATE -Wall -Wextra)
  target_link_libraries(kleg_joint_space_tests PRIVATE kleg_robot kleg_phases kleg_schema pinocchio::pinocchio_default
    GTest::gtest GTest::gtest_main)
  target_include_directories(kleg_joint_space_tests SYSTEM BEFORE PRIVATE ${KLEG_PINOCCHIO_PREFIX}/include/eigen3)
  target_compile_definitions(kleg_joint_space_tests PRIVATE KLEG_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
    KLEG_BINARY="$<TARGET_FILE:kleg_cli>"
    KLEG_ROBOTS_DIR="${KLEG_PINOCCHIO_PREFIX}/share/example-robot-data/robots")
  set_target_properties(kleg_joint_space_tests PROPERTIES BUILD_RPATH "${KLEG_PINOCCHIO_PREFIX}/lib")
  add_dependencies(kleg_joint_space_tests kleg_cli)
  kleg_add_gtests(kleg_joint_space_tests)
endif()

# The tests of the Python and JavaScript code carry the label `script`: the
# sanitizer run (tools/ci/sanitizers.sh) leaves them out, having no C++ of
# their own to check.
find_program(KLEG_TEST_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(KLEG_TEST_PYTHON)
  # tests/tools/test_csv_outputs.cpp reads kleg's CSV files back with it.
  target_compile_definitions(kleg_tests PRIVATE KLEG_TEST_PYTHON="${KLEG_TEST_PYTHON}")
  # Four shards of the figure tests' classes (tests/plot/shard.py), which
  # run side by side where one would take minutes alone.
  # The figure of kleg simulate is tested where kleg has MuJoCo.
  set(KLEG_PLOT_SIMULATE "")
  if(TARGET kleg_simulate)
    set(KLEG_PLOT_SIMULATE ";KLEG_SIMULATE=1")
  endif()
  foreach(shard RANGE 3)
    add_test(NAME plot_script_${shard} COMMAND ${KLEG_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/plot/shard.py ${shard} 4)
    # COST (seconds, about): the longest tests start first, beside the short
    # ones, instead of last and alone; ctest has no timings of its own on a
    # fresh build.
    set_tests_properties(plot_script_${shard} PROPERTIES LABELS script COST 40 ENVIRONMENT
      "KLEG_PLOT_SCRIPT=${PROJECT_SOURCE_DIR}/tools/plot/kleg_plot.py;KLEG_BINARY=$<TARGET_FILE:kleg_cli>${KLEG_PLOT_SIMULATE}")
  endforeach()
endif()

# The Python module (tests/python, pytest in .venv).
if(TARGET kleg_python)
  # In two parts that run side by side: the sweeps (their process pools and
  # Dask clusters take most of the time) and the rest.
  set(python_environment
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;KLEG_BINARY=$<TARGET_FILE:kleg_cli>;KLEG_JUMP_PLUGIN=$<TARGET_FILE:kleg_jump_phase>")
  file(GLOB python_sweep_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_sweep*.py)
  list(TRANSFORM python_sweep_tests PREPEND "--ignore=" OUTPUT_VARIABLE python_not_sweep)
  add_test(NAME python_module
    COMMAND ${KLEG_PYTHON_INTERPRETER} -m pytest -q -p no:cacheprovider ${python_not_sweep} ${CMAKE_CURRENT_SOURCE_DIR}/python)
  add_test(NAME python_module_sweep
    COMMAND ${KLEG_PYTHON_INTERPRETER} -m pytest -q -p no:cacheprovider ${python_sweep_tests})
  set_tests_properties(python_module PROPERTIES TIMEOUT 300 COST 20 ENVIRONMENT "${python_environment}")
  set_tests_properties(python_module_sweep PROPERTIES TIMEOUT 300 COST 35 ENVIRONMENT "${python_environment}")
  # The checked-in stubs are what nanobind's stubgen makes of the built module.
  add_test(NAME python_stubs
    COMMAND ${KLEG_PYTHON_INTERPRETER} ${PROJECT_SOURCE_DIR}/tools/python/stubs.py --check --build ${PROJECT_BINARY_DIR})
  set_tests_properties(python_stubs PROPERTIES LABELS script)
  # The wheel, built (its own build tree, build-wheel, kept between runs,
  # compiled through ccache from this build's objects), installed into a
  # fresh venv and its kleg command run there.
  add_test(NAME python_wheel COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/wheel_test.sh ${PROJECT_SOURCE_DIR}
    ${PROJECT_BINARY_DIR}/wheel-test)
  set_tests_properties(python_wheel PROPERTIES LABELS "script;slow" TIMEOUT 1800 COST 55)
endif()

# The viewer page in headless Chromium (tests/viewer). Without node, npm or
# Chromium it fails and says what to install: it is never skipped.
if(KLEG_NODE AND KLEG_NPM)
  set(viewer_environment
    "KLEG_BINARY=$<TARGET_FILE:kleg_cli>;KLEG_EXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples;KLEG_VIEWER_NODE_MODULES=${KLEG_VIEWER_NODE_MODULES};KLEG_ROBOT_PACKAGES=${KLEG_PINOCCHIO_PREFIX}/share")
  # The frame-rate test alone, so that its figure measures the page, not the
  # tests beside it; the others in two shards that run beside the rest.
  # 450 s: on a machine at a load of 18 the tests take 300 s and more.
  set(frame_rate "^a 960-interval plan")
  add_test(NAME viewer_browser_frame_rate COMMAND ${KLEG_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/test_viewer.mjs "${frame_rate}")
  set_tests_properties(viewer_browser_frame_rate PROPERTIES LABELS script TIMEOUT 450 RUN_SERIAL TRUE
    ENVIRONMENT "${viewer_environment}")
  foreach(shard RANGE 1)
    add_test(NAME viewer_browser_${shard} COMMAND ${KLEG_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/test_viewer.mjs
      "^(?!${frame_rate})" ${shard}/2)
    set_tests_properties(viewer_browser_${shard} PROPERTIES LABELS script TIMEOUT 450 COST 30
      ENVIRONMENT "${viewer_environment}")
  endforeach()
else()
  add_test(NAME viewer_browser COMMAND sh -c
    "echo 'viewer_browser: node and npm are missing, so the viewer was not built (tools/install-deps.sh installs nodejs, npm and chromium)' >&2; exit 1")
  set_tests_properties(viewer_browser PROPERTIES LABELS script)
endif()

# Includes run one way only (tools/ci/layers.sh): the build's include roots
# enforce it; this names the file and line.
add_test(NAME include_layers COMMAND bash ${PROJECT_SOURCE_DIR}/tools/ci/layers.sh)
