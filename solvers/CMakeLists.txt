# kleg_solver: the Solver interface and what every adapter shares. Each
# backend is a folder with a CMakeLists.txt holding its option and one
# kleg_add_solver line; kleg_solvers, the registry, registers what was built.
file(GLOB KLEG_SOLVER_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(kleg_solver SHARED constraint_rows.cpp primal_start_solver.cpp progress.cpp result_tail.cpp)
add_library(kleg::solver ALIAS kleg_solver)
# Public: the interface, the registry, and the base class that the installed
# adapter headers derive from; the rest is what the adapters share inside.
kleg_layer(kleg_solver solvers HEADERS ${KLEG_SOLVER_HEADERS}
  PUBLIC solver.h solver_registry.h primal_start_solver.h)
target_link_libraries(kleg_solver PUBLIC kleg_core)

# kleg_add_solver(NAME name CLASS Class HEADER file.h SOURCES ... LIBRARIES ...)
# builds the adapter as kleg_solver_<name>, linking its backend PRIVATE, and
# registers `NAME` as `Class` (declared in HEADER of the calling folder, the
# one header of the backend that installs).
function(kleg_add_solver)
  cmake_parse_arguments(ARG "" "NAME;CLASS;HEADER" "SOURCES;LIBRARIES" ${ARGN})
  string(MAKE_C_IDENTIFIER ${ARG_NAME} id)
  set(target kleg_solver_${id})
  file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  add_library(${target} SHARED ${ARG_SOURCES})
  kleg_layer(${target} ${folder} PUBLIC ${ARG_HEADER})
  target_link_libraries(${target} PUBLIC kleg_solver PRIVATE ${ARG_LIBRARIES})
  set_property(GLOBAL APPEND PROPERTY KLEG_SOLVER_TARGETS ${target})
  set_property(GLOBAL APPEND PROPERTY KLEG_SOLVER_INCLUDES "#include \"kleg/${folder}/${ARG_HEADER}\"")
  set_property(GLOBAL APPEND PROPERTY KLEG_SOLVER_REGISTRATIONS
    "  registry.add(\"${ARG_NAME}\", [] { return std::make_unique<${ARG_CLASS}>()SEMICOLON })SEMICOLON")
endfunction()

file(GLOB backend_folders LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(folder ${backend_folders})
  if(IS_DIRECTORY ${folder} AND EXISTS ${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()

get_property(KLEG_SOLVER_TARGETS GLOBAL PROPERTY KLEG_SOLVER_TARGETS)
get_property(includes GLOBAL PROPERTY KLEG_SOLVER_INCLUDES)
get_property(registrations GLOBAL PROPERTY KLEG_SOLVER_REGISTRATIONS)
list(JOIN includes "\n" KLEG_SOLVER_INCLUDES)
list(JOIN registrations "\n" KLEG_SOLVER_REGISTRATIONS)
string(REPLACE "SEMICOLON" ";" KLEG_SOLVER_REGISTRATIONS "${KLEG_SOLVER_REGISTRATIONS}")
configure_file(builtin_solvers.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_solvers.cpp @ONLY)

add_library(kleg_solvers SHARED solver_registry.cpp ${CMAKE_CURRENT_BINARY_DIR}/builtin_solvers.cpp)
add_library(kleg::solvers ALIAS kleg_solvers)
target_include_directories(kleg_solvers PRIVATE ${PROJECT_BINARY_DIR}/include/kleg_solver)
target_compile_options(kleg_solvers PRIVATE -Wall -Wextra)
set_target_properties(kleg_solvers PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0 EXPORT_NAME solvers)
target_link_libraries(kleg_solvers PUBLIC kleg_solver PRIVATE ${KLEG_SOLVER_TARGETS})
set_property(GLOBAL APPEND PROPERTY KLEG_EXPORTED_TARGETS kleg_solvers)
