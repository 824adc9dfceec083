# Phase plugins built in the tree, outside the kleg libraries: loaded at run
# time with `--plugin PATH` or a scenario's `plugins:` list (see
# phases/plugin.h). Installed to <libdir>/kleg/plugins.
set(KLEG_PLUGIN_DIR ${PROJECT_BINARY_DIR}/plugins CACHE INTERNAL "Where the phase plugins are built")

# The example: the `jump` phase type. Its constraint block is a library of
# its own, so that the block tests (tests/support/block_factory.cpp) link it too.
add_library(kleg_jump_blocks OBJECT apex_height_constraint.cpp)
target_compile_options(kleg_jump_blocks PRIVATE -Wall -Wextra)
target_link_libraries(kleg_jump_blocks PUBLIC kleg_phases)
add_library(kleg_jump_phase MODULE jump_phase.cpp)
target_compile_options(kleg_jump_phase PRIVATE -Wall -Wextra)
target_link_libraries(kleg_jump_phase PRIVATE kleg_jump_blocks kleg_phases)
set_target_properties(kleg_jump_phase PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${KLEG_PLUGIN_DIR}
  INSTALL_RPATH "$ORIGIN/../..")
install(TARGETS kleg_jump_phase LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/kleg/plugins)
install(FILES jump_phase.cpp apex_height_constraint.h apex_height_constraint.cpp
  DESTINATION ${CMAKE_INSTALL_DATADIR}/kleg/plugin_example)
