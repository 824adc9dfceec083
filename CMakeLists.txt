cmake_minimum_required(VERSION 3.16)
project(kleg VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(KLEG_WITH_IPOPT "Build the Ipopt solver adapter" ON)
option(KLEG_WITH_NLOPT "Build the NLopt SLSQP solver adapter" ON)
option(KLEG_WITH_CERES "Build the Ceres soft-constraint solver adapter" ON)
option(KLEG_BUILD_TESTS "Build the unit tests" ON)
option(KLEG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KLEG_FUZZ "Build the libFuzzer target for the scenario loader (needs clang)" OFF)

if(KLEG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ompl REQUIRED)
find_package(PkgConfig REQUIRED)

# Sources are written "kleg/core/...": the build tree sees the source root as kleg/.
set(KLEG_INCLUDE_ROOT ${PROJECT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${KLEG_INCLUDE_ROOT})
file(CREATE_LINK ${PROJECT_SOURCE_DIR} ${KLEG_INCLUDE_ROOT}/kleg SYMBOLIC)

add_library(kleg SHARED)
add_library(kleg::kleg ALIAS kleg)
set_target_properties(kleg PROPERTIES EXPORT_NAME kleg VERSION ${PROJECT_VERSION} SOVERSION 0)
target_compile_options(kleg PRIVATE -Wall -Wextra)
target_include_directories(kleg PUBLIC
  $<BUILD_INTERFACE:${KLEG_INCLUDE_ROOT}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(kleg PUBLIC Eigen3::Eigen PRIVATE yaml-cpp nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})

add_subdirectory(core)
add_subdirectory(phases)
add_subdirectory(solvers)
add_subdirectory(tools)

if(KLEG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Installation: headers, the library and a CMake package (find_package(kleg)).
include(CMakePackageConfigHelpers)
foreach(dir core core/terrains phases solvers)
  install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kleg/${dir} FILES_MATCHING PATTERN "*.h")
endforeach()
install(TARGETS kleg EXPORT klegTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT klegTargets NAMESPACE kleg:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kleg)
configure_package_config_file(tools/cmake/klegConfig.cmake.in ${PROJECT_BINARY_DIR}/klegConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kleg)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/klegConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/klegConfig.cmake ${PROJECT_BINARY_DIR}/klegConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kleg)
