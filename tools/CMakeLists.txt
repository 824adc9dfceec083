# The viewer's page template, built by tools/viewer and read by kleg view.
set(KLEG_VIEWER_TEMPLATE ${PROJECT_BINARY_DIR}/share/kleg/kleg_viewer.html)
add_subdirectory(viewer)
set(KLEG_VIEWER_NODE_MODULES ${KLEG_VIEWER_NODE_MODULES} PARENT_SCOPE)
add_subdirectory(kleg)
add_subdirectory(bench)
if(KLEG_FUZZ)
  add_subdirectory(fuzz)
endif()
