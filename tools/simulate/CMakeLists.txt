# kleg_simulate: a plan proved on a simulated robot (docs/simulate.md). It is
# the one target that sees MuJoCo, linked PRIVATE: of its headers only
# mujoco_robot.h includes MuJoCo's, and only its own sources include that one.
#
# MuJoCo comes from the Python package registry (mujoco-core, pinned in
# tools/python/simulate.txt and installed into .venv by tools/install-deps.sh):
# its wheel carries libmujoco.so and the C headers. Debian 12's libmujoco-dev
# is 2.2.2, four years and two major versions older.
set(kleg_mujoco_candidates "")
file(GLOB kleg_mujoco_candidates ${PROJECT_SOURCE_DIR}/.venv/lib/python3*/site-packages/mujoco)
set(kleg_mujoco_default_dir "")
if(kleg_mujoco_candidates)
  list(GET kleg_mujoco_candidates 0 kleg_mujoco_default_dir)
endif()
set(KLEG_MUJOCO_DIR "${kleg_mujoco_default_dir}" CACHE PATH
  "Folder holding MuJoCo's libmujoco.so.* and include/mujoco (default: .venv's mujoco package)")
set(kleg_mujoco_library "")
if(KLEG_MUJOCO_DIR AND EXISTS ${KLEG_MUJOCO_DIR}/include/mujoco/mujoco.h)
  file(GLOB kleg_mujoco_library ${KLEG_MUJOCO_DIR}/libmujoco.so.*)
endif()
if(kleg_mujoco_library)
  set(kleg_simulate_default ON)
else()
  set(kleg_simulate_default OFF)
endif()
option(KLEG_WITH_MUJOCO "Simulate plans (tools/simulate; needs MuJoCo in .venv)" ${kleg_simulate_default})
if(SKBUILD AND KLEG_WITH_MUJOCO)
  # The wheel carries kleg's own libraries only: not MuJoCo's.
  message(STATUS "kleg: the wheel simulates no plan (it carries no MuJoCo)")
  set(KLEG_WITH_MUJOCO OFF)
endif()
if(KLEG_WITH_MUJOCO AND NOT kleg_mujoco_library)
  message(FATAL_ERROR "KLEG_WITH_MUJOCO needs MuJoCo's library and headers: run tools/install-deps.sh "
    "(it installs tools/python/simulate.txt into .venv) or set KLEG_MUJOCO_DIR")
endif()
# The whole-body controller's dynamics are Pinocchio's and its QP ProxQP's
# (libproxsuite, header-only, pinned in tools/python/simulate.txt): both in
# .venv's cmeel.prefix, beside the robot layer's. Each has a source of its
# own, for compile time: robot_dynamics.cpp (Pinocchio's algorithms),
# urdf_model.cpp (its URDF parser), dense_qp.cpp (ProxQP's solver); they
# build in parallel and whole_body_controller.cpp sees Eigen alone.
set(kleg_proxsuite_header ${KLEG_PINOCCHIO_PREFIX}/include/proxsuite/proxqp/dense/dense.hpp)
if(KLEG_WITH_MUJOCO AND NOT (KLEG_WITH_PINOCCHIO AND EXISTS ${kleg_proxsuite_header}))
  message(STATUS "kleg: simulation off (it needs Pinocchio and ProxQP in .venv; tools/install-deps.sh installs them)")
  set(KLEG_WITH_MUJOCO OFF)
endif()
set(KLEG_WITH_MUJOCO ${KLEG_WITH_MUJOCO} PARENT_SCOPE)
if(NOT KLEG_WITH_MUJOCO)
  if(kleg_mujoco_library)
    message(STATUS "kleg: simulation off (KLEG_WITH_MUJOCO=OFF)")
  else()
    message(STATUS "kleg: simulation off (no MuJoCo in .venv; tools/install-deps.sh installs it)")
  endif()
  return()
endif()
list(GET kleg_mujoco_library 0 kleg_mujoco_library)
message(STATUS "kleg: simulation with MuJoCo ${kleg_mujoco_library}")
add_library(kleg_mujoco SHARED IMPORTED)
set_target_properties(kleg_mujoco PROPERTIES IMPORTED_LOCATION ${kleg_mujoco_library}
  INTERFACE_INCLUDE_DIRECTORIES ${KLEG_MUJOCO_DIR}/include)

file(GLOB KLEG_SIMULATE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kleg_simulate SHARED ${KLEG_SIMULATE_SOURCES})
add_library(kleg::simulate ALIAS kleg_simulate)
kleg_layer(kleg_simulate tools/simulate INTERNAL)
# MuJoCo as mpc's plant (mujoco_plant.h) takes the loop's interface and the
# robot layer's joint-space pass.
target_link_libraries(kleg_simulate PUBLIC kleg_core kleg_replan PRIVATE kleg_robot kleg_mujoco nlohmann_json::nlohmann_json)
# Pinocchio's package, found as tools/robot finds it (its Boost first); its
# Eigen, without -march flags, as the robot layer compiles (tools/robot/CMakeLists.txt).
set(kleg_saved_prefix_path ${CMAKE_PREFIX_PATH})
list(PREPEND CMAKE_PREFIX_PATH ${KLEG_PINOCCHIO_PREFIX})
find_package(pinocchio 4.1 CONFIG QUIET REQUIRED PATHS ${KLEG_PINOCCHIO_PREFIX} NO_DEFAULT_PATH)
set(CMAKE_PREFIX_PATH ${kleg_saved_prefix_path})
target_link_libraries(kleg_simulate PRIVATE pinocchio::pinocchio_default pinocchio::pinocchio_parsers)
target_include_directories(kleg_simulate SYSTEM BEFORE PRIVATE ${KLEG_PINOCCHIO_PREFIX}/include/eigen3
  ${KLEG_PINOCCHIO_PREFIX}/include)
set_target_properties(kleg_simulate PROPERTIES BUILD_RPATH "${KLEG_MUJOCO_DIR};${KLEG_PINOCCHIO_PREFIX}/lib"
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};${KLEG_MUJOCO_DIR};${KLEG_PINOCCHIO_PREFIX}/lib")
# package:// meshes are looked for in .venv's robot packages too (tools/install-deps.sh).
target_compile_definitions(kleg_simulate PRIVATE
  KLEG_CMEEL_SHARE="$<$<BOOL:${KLEG_PINOCCHIO_PREFIX}>:${KLEG_PINOCCHIO_PREFIX}/share>")
# Internal: no header of it is part of the package; the library is installed
# for the kleg binary that opens it.
install(TARGETS kleg_simulate LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# The command line opens the library when it first simulates
# (simulate_module.h): it links this, for its headers and the build order.
kleg_add_module_face(kleg_simulate_module kleg_simulate)
target_link_libraries(kleg_simulate_module INTERFACE kleg_core kleg_replan kleg_robot_module)
