# The viewer's page template, kleg_viewer.html: three.js from npm (pinned by
# package-lock.json) bundled with src/ by build.sh. It needs node and npm
# (tools/install-deps.sh); without them kleg view and plan.html say so.
find_program(KLEG_NODE node)
find_program(KLEG_NPM npm)
if(KLEG_NODE AND KLEG_NPM)
  file(GLOB viewer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*)
  add_custom_command(OUTPUT ${KLEG_VIEWER_TEMPLATE}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build.sh ${KLEG_VIEWER_TEMPLATE} ${CMAKE_CURRENT_BINARY_DIR}/npm
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/build.sh ${CMAKE_CURRENT_SOURCE_DIR}/package.json
            ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${viewer_sources}
    COMMENT "Bundling the viewer page (three.js) into kleg_viewer.html"
    VERBATIM)
  add_custom_target(kleg_viewer ALL DEPENDS ${KLEG_VIEWER_TEMPLATE})
  install(FILES ${KLEG_VIEWER_TEMPLATE} DESTINATION ${CMAKE_INSTALL_DATADIR}/kleg)
else()
  message(STATUS "viewer: node or npm not found, so no kleg_viewer.html (tools/install-deps.sh installs them)")
endif()
# Where the browser test finds playwright-core.
set(KLEG_VIEWER_NODE_MODULES ${CMAKE_CURRENT_BINARY_DIR}/npm/node_modules PARENT_SCOPE)
