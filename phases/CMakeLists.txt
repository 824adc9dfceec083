# Phase types, their registry, gait patterns, plugin loading and the
# scenario loader that builds a gait: descriptions -> Phase objects.
file(GLOB KLEG_PHASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kleg_phases SHARED ${KLEG_PHASE_SOURCES})
add_library(kleg::phases ALIAS kleg_phases)
kleg_layer(kleg_phases phases)
target_link_libraries(kleg_phases PUBLIC kleg_core PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(kleg_phases kleg_ompl)  # opened by the terrain pass (core/CMakeLists.txt)
add_subdirectory(plugins)
