# Phase plugins built in the tree, outside libkleg: loaded at run time with
# `--plugin PATH` or a scenario's `plugins:` list (see phases/plugin.h).
set(KLEG_PLUGIN_DIR ${PROJECT_BINARY_DIR}/plugins)

# The example: the `jump` phase type.
add_library(kleg_jump_phase MODULE jump_phase.cpp apex_height_constraint.cpp)
target_compile_options(kleg_jump_phase PRIVATE -Wall -Wextra)
target_link_libraries(kleg_jump_phase PRIVATE kleg)
set_target_properties(kleg_jump_phase PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${KLEG_PLUGIN_DIR})

# A library without the entry point, for the loader's error path in the tests.
add_library(kleg_not_a_plugin MODULE not_a_plugin.cpp)
set_target_properties(kleg_not_a_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${KLEG_PLUGIN_DIR})
