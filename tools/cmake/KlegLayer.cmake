# kleg_layer(TARGET FOLDER [HEADERS h...]): gives a layer's library its own
# include root, <build>/include/<target>/kleg/<folder>, a link to the source
# folder (or, with HEADERS, to just those files: a layer whose subfolders are
# layers of their own), and installs those headers as include/kleg/<folder>.
# A target sees the headers of the layers it links and of no other.
function(kleg_layer target folder)
  cmake_parse_arguments(ARG "" "" "HEADERS" ${ARGN})
  set(root ${PROJECT_BINARY_DIR}/include/${target})
  get_filename_component(parent ${root}/kleg/${folder} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  if(ARG_HEADERS)
    file(MAKE_DIRECTORY ${root}/kleg/${folder})
    foreach(header ${ARG_HEADERS})
      get_filename_component(name ${header} NAME)
      file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder}/${name} ${root}/kleg/${folder}/${name} SYMBOLIC)
    endforeach()
    install(FILES ${ARG_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kleg/${folder})
  else()
    if(NOT EXISTS ${root}/kleg/${folder})
      file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${root}/kleg/${folder} SYMBOLIC)
    endif()
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kleg/${folder}
      FILES_MATCHING PATTERN "*.h")
  endif()
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${root}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  string(REGEX REPLACE "^kleg_" "" export_name ${target})
  set_target_properties(${target} PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0 EXPORT_NAME ${export_name})
  set_property(GLOBAL APPEND PROPERTY KLEG_EXPORTED_TARGETS ${target})
endfunction()
