file(GLOB KLEG_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/terrains/*.cpp)
target_sources(kleg PRIVATE ${KLEG_CORE_SOURCES})
# The terrain pass owns OMPL; nothing in a public header names it.
target_link_libraries(kleg PRIVATE ${OMPL_LIBRARIES})
target_include_directories(kleg SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
