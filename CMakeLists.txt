cmake_minimum_required(VERSION 3.16)
project(kleg VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(KLEG_BUILD_TESTS "Build the unit tests" ON)
option(KLEG_BUILD_BENCH "Build the benchmark programs (tools/bench)" ON)
option(KLEG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KLEG_FUZZ "Build the libFuzzer target for the scenario loader (needs clang)" OFF)
# The solver backends have one option each (KLEG_WITH_IPOPT, KLEG_WITH_NLOPT,
# KLEG_WITH_CERES), declared in their folders under solvers/.

# Through ccache when it is installed and no launcher is given: the wheel's
# build tree (build-wheel, pyproject.toml) then compiles from the objects of
# the first build. Paths are hashed relative to the source tree, so two build
# trees one level below it share their entries.
option(KLEG_CCACHE "Compile through ccache when it is installed" ON)
find_program(KLEG_CCACHE_PROGRAM ccache)
if(KLEG_CCACHE AND KLEG_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=true ${KLEG_CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CMAKE_CXX_COMPILER_LAUNCHER})
endif()

if(KLEG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# A program's start is mostly the dynamic loader's work. A shared library's
# calls to its own functions are bound when it is linked, not looked up at
# each start or first call (-Bsymbolic-functions; data and type identities
# stay shared between libraries), and its symbol tables are laid out for
# lookups (-O1).
set(kleg_shared_type $<TARGET_PROPERTY:TYPE>)
add_link_options(-Wl,-O1 "$<$<OR:$<STREQUAL:${kleg_shared_type},SHARED_LIBRARY>,$<STREQUAL:${kleg_shared_type},MODULE_LIBRARY>>:-Wl,-Bsymbolic-functions>")

include(GNUInstallDirs)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ompl REQUIRED)
find_package(PkgConfig REQUIRED)

# The layers, bottom to top: core <- phases <- the command line, and
# core <- solvers (the interface) <- one library per backend <- the registry
# <- replan (receding-horizon replanning) <- session (what the command
# line and the Python module share) <- the command line.
# Sources include "kleg/<layer>/...". Each layer's target sees an include root
# of its own that holds only its own folder, and gets the roots of the layers
# below by linking them, so an include of a layer above fails to compile.
include(tools/cmake/KlegLayer.cmake)
include(tools/cmake/KlegModuleFace.cmake)

add_subdirectory(core)
add_subdirectory(phases)
add_subdirectory(solvers)
add_subdirectory(replan)

# kleg::kleg: every layer, for programs that plan (find_package(kleg)).
add_library(kleg INTERFACE)
add_library(kleg::kleg ALIAS kleg)
target_link_libraries(kleg INTERFACE kleg_core kleg_phases kleg_solvers kleg_replan)
set_property(GLOBAL APPEND PROPERTY KLEG_EXPORTED_TARGETS kleg)

add_subdirectory(tools)

get_property(kleg_exported GLOBAL PROPERTY KLEG_EXPORTED_TARGETS)
# What is installed runs in the build tree with the run path it is
# installed with, since the tree lays programs and libraries out as the
# install does (bin/, lib/). With the build's own path instead, CMake pads
# it for the rewrite at install with empty entries, which the dynamic
# loader reads as the current folder: every start searched it for each
# system library, and loaded one it found there.
if(NOT SKBUILD AND CMAKE_INSTALL_LIBDIR STREQUAL "lib")
  foreach(target ${kleg_exported} kleg_ompl kleg_cli kleg_robot kleg_simulate)
    if(TARGET ${target})
      get_target_property(type ${target} TYPE)
      if(NOT type STREQUAL "INTERFACE_LIBRARY")
        set_target_properties(${target} PROPERTIES BUILD_WITH_INSTALL_RPATH ON)
      endif()
    endif()
  endforeach()
endif()

if(KLEG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Installation: the headers of what was built, the libraries, the example
# phase plugin and a CMake package (find_package(kleg)).
include(CMakePackageConfigHelpers)
get_property(kleg_exported GLOBAL PROPERTY KLEG_EXPORTED_TARGETS)
install(TARGETS ${kleg_exported} EXPORT klegTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT klegTargets NAMESPACE kleg:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kleg)
configure_package_config_file(tools/cmake/klegConfig.cmake.in ${PROJECT_BINARY_DIR}/klegConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kleg)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/klegConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/klegConfig.cmake ${PROJECT_BINARY_DIR}/klegConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kleg)
