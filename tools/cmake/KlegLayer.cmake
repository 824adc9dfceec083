# kleg_layer(TARGET FOLDER [INTERNAL] [HEADERS h...] [PUBLIC h...]): gives a layer's
# library its own include root, <build>/include/<target>/kleg/<folder>, a link
# to the source folder (or, with HEADERS, to just those files: a layer whose
# subfolders are layers of their own), and installs its public headers as
# include/kleg/<folder>: those named by PUBLIC (file names in FOLDER), else
# every header the root holds. A target sees the headers of the layers it
# links and of no other; a program using the installed package sees only the
# public ones. An INTERNAL layer (the front ends' own) installs nothing and is
# not part of the package.
function(kleg_layer target folder)
  cmake_parse_arguments(ARG "INTERNAL" "" "HEADERS;PUBLIC" ${ARGN})
  set(root ${PROJECT_BINARY_DIR}/include/${target})
  get_filename_component(parent ${root}/kleg/${folder} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  if(ARG_HEADERS)
    file(MAKE_DIRECTORY ${root}/kleg/${folder})
    foreach(header ${ARG_HEADERS})
      get_filename_component(name ${header} NAME)
      file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder}/${name} ${root}/kleg/${folder}/${name} SYMBOLIC)
    endforeach()
  elseif(NOT EXISTS ${root}/kleg/${folder})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${root}/kleg/${folder} SYMBOLIC)
  endif()
  if(ARG_INTERNAL)
  elseif(ARG_PUBLIC)
    list(TRANSFORM ARG_PUBLIC PREPEND ${PROJECT_SOURCE_DIR}/${folder}/)
    install(FILES ${ARG_PUBLIC} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kleg/${folder})
  elseif(ARG_HEADERS)
    install(FILES ${ARG_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kleg/${folder})
  else()
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kleg/${folder}
      FILES_MATCHING PATTERN "*.h")
  endif()
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${root}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  string(REGEX REPLACE "^kleg_" "" export_name ${target})
  set_target_properties(${target} PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0 EXPORT_NAME ${export_name})
  if(NOT ARG_INTERNAL)
    set_property(GLOBAL APPEND PROPERTY KLEG_EXPORTED_TARGETS ${target})
  endif()
endfunction()
