# kleg_robot: a robot read from its URDF (docs/robots.md). It derives the
# centroidal robot from the URDF's links, joints and limits, and gives a plan
# in joint space; rigid-body kinematics and dynamics are Pinocchio's. It is
# the one target that sees Pinocchio: no public header of it includes one of
# Pinocchio's, and it compiles against the Eigen Pinocchio's binaries were
# built with (cmeel-eigen 3.4.1, in .venv; Debian's is 3.4.0), without
# -march flags, so that the types both compile agree in layout.
#
# Pinocchio comes from the Python package registry (libpinocchio, pulled in
# by pin; tools/python/robots.txt): Debian 12 has none. Its CMake package
# lives in .venv's cmeel.prefix; its Boost (1.90) is not Debian's (1.74, which
# OMPL links), so its package is found with the prefix first and nothing of
# Boost's leaks into the other layers.
set(kleg_cmeel_prefix "")
file(GLOB kleg_cmeel_candidates ${PROJECT_SOURCE_DIR}/.venv/lib/python3*/site-packages/cmeel.prefix)
if(kleg_cmeel_candidates)
  list(GET kleg_cmeel_candidates 0 kleg_cmeel_prefix)
endif()
set(KLEG_PINOCCHIO_PREFIX "${kleg_cmeel_prefix}" CACHE PATH
  "Prefix holding Pinocchio's CMake package (default: .venv's cmeel.prefix)")
# Not looked for when the layer is turned off: its package pulls in OpenMP,
# which a compiler without an OpenMP runtime (clang, for the fuzzers) lacks.
if(KLEG_PINOCCHIO_PREFIX AND (NOT DEFINED KLEG_WITH_PINOCCHIO OR KLEG_WITH_PINOCCHIO))
  set(kleg_saved_prefix_path ${CMAKE_PREFIX_PATH})
  list(PREPEND CMAKE_PREFIX_PATH ${KLEG_PINOCCHIO_PREFIX})
  find_package(pinocchio 4.1 CONFIG QUIET PATHS ${KLEG_PINOCCHIO_PREFIX} NO_DEFAULT_PATH)
  set(CMAKE_PREFIX_PATH ${kleg_saved_prefix_path})
endif()
if(pinocchio_FOUND)
  set(kleg_robot_default ON)
else()
  set(kleg_robot_default OFF)
endif()
option(KLEG_WITH_PINOCCHIO "Read robots from their URDF (tools/robot; needs Pinocchio in .venv)" ${kleg_robot_default})
if(SKBUILD AND KLEG_WITH_PINOCCHIO)
  # The wheel carries kleg's own libraries only: not Pinocchio's, which the
  # robot layer would load from this machine's .venv.
  message(STATUS "kleg: the wheel reads no URDF (it carries no Pinocchio)")
  set(KLEG_WITH_PINOCCHIO OFF)
endif()
if(KLEG_WITH_PINOCCHIO AND NOT pinocchio_FOUND)
  message(FATAL_ERROR "KLEG_WITH_PINOCCHIO needs Pinocchio's CMake package: run tools/install-deps.sh "
    "(it installs tools/python/robots.txt into .venv) or set KLEG_PINOCCHIO_PREFIX")
endif()
set(KLEG_WITH_PINOCCHIO ${KLEG_WITH_PINOCCHIO} PARENT_SCOPE)
if(NOT KLEG_WITH_PINOCCHIO)
  message(STATUS "kleg: robots from URDF off (KLEG_WITH_PINOCCHIO=OFF, or no Pinocchio in .venv: tools/install-deps.sh installs it)")
  return()
endif()
message(STATUS "kleg: robots from URDF with Pinocchio ${pinocchio_VERSION} (${KLEG_PINOCCHIO_PREFIX})")

file(GLOB KLEG_ROBOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kleg_robot SHARED ${KLEG_ROBOT_SOURCES})
add_library(kleg::robot ALIAS kleg_robot)
kleg_layer(kleg_robot tools/robot)
target_link_libraries(kleg_robot PUBLIC kleg_core PRIVATE pinocchio::pinocchio_default pinocchio::pinocchio_parsers)
target_include_directories(kleg_robot SYSTEM BEFORE PRIVATE ${KLEG_PINOCCHIO_PREFIX}/include/eigen3)
set_target_properties(kleg_robot PROPERTIES BUILD_RPATH "${KLEG_PINOCCHIO_PREFIX}/lib"
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};${KLEG_PINOCCHIO_PREFIX}/lib")
# urdfdom says why a URDF is malformed through console_bridge, which the
# robot layer catches for its one-line error.
find_library(KLEG_CONSOLE_BRIDGE console_bridge PATHS ${KLEG_PINOCCHIO_PREFIX}/lib NO_DEFAULT_PATH REQUIRED)
target_link_libraries(kleg_robot PRIVATE ${KLEG_CONSOLE_BRIDGE} nlohmann_json::nlohmann_json)
target_compile_definitions(kleg_robot PRIVATE KLEG_ROBOT_PACKAGES="${KLEG_PINOCCHIO_PREFIX}/share")

# The front ends open the library when a scenario first reads a URDF
# (robot_module.h): they link this, for its headers and the build order.
kleg_add_module_face(kleg_robot_module kleg_robot)
target_link_libraries(kleg_robot_module INTERFACE kleg_core)

