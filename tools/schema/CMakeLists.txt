# kleg_schema: the JSON Schemas of the outputs (docs/schema), built into the
# program so that kleg view needs no file beside it, and their check. The
# check is RapidJSON's SchemaValidator (draft-04): header-only, a Debian
# package, and the dialect Python's jsonschema reads too.
find_package(RapidJSON REQUIRED)
set(KLEG_SCHEMAS solution mpc sweep_row)
set(KLEG_SCHEMA_TEXTS "")
foreach(name ${KLEG_SCHEMAS})
  set(file ${PROJECT_SOURCE_DIR}/docs/schema/${name}.schema.json)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  file(READ ${file} text)
  string(APPEND KLEG_SCHEMA_TEXTS "    {\"${name}\", R\"kleg_schema(${text})kleg_schema\"},\n")
endforeach()
configure_file(schema_texts.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/schema_texts.cpp @ONLY)

add_library(kleg_schema STATIC schema_check.cpp ${CMAKE_CURRENT_BINARY_DIR}/schema_texts.cpp)
kleg_layer(kleg_schema tools/schema INTERNAL)
target_include_directories(kleg_schema SYSTEM PRIVATE ${RAPIDJSON_INCLUDE_DIRS})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/schema/ DESTINATION ${CMAKE_INSTALL_DATADIR}/kleg/schema
  FILES_MATCHING PATTERN "*.schema.json")
if(SKBUILD)
  # The plotting package looks for them in kleg_figures/schemas when it comes
  # from the wheel, which holds it in kleg/plot (tools/python/CMakeLists.txt).
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/schema/ DESTINATION kleg/plot/kleg_figures/schemas COMPONENT python
    FILES_MATCHING PATTERN "*.schema.json")
endif()
