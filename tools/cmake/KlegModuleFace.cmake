# kleg_add_module_face(FACE LIBRARY): the INTERFACE target FACE, which the
# front ends link for LIBRARY's headers (its layer's include root) and the
# build order, without linking LIBRARY itself: they open it when first used
# (core/modules/module_library.h). Both FACE's users and LIBRARY see its
# file name, its SONAME, as <LIBRARY>_LIBRARY in capitals (KLEG_ROBOT_LIBRARY
# for kleg_robot). FACE's links are the caller's to add.
function(kleg_add_module_face face library)
  string(TOUPPER ${library}_LIBRARY name)
  set(definition ${name}="$<TARGET_SONAME_FILE_NAME:${library}>")
  add_library(${face} INTERFACE)
  target_include_directories(${face} INTERFACE ${PROJECT_BINARY_DIR}/include/${library})
  target_compile_definitions(${face} INTERFACE ${definition})
  target_compile_definitions(${library} PRIVATE ${definition})
  add_dependencies(${face} ${library})
endfunction()
