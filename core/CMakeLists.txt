# The problem and everything it is made of; it knows no phase type and no
# solver library. Each folder is one concern (see docs/architecture.md).
file(GLOB_RECURSE KLEG_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER KLEG_CORE_SOURCES EXCLUDE REGEX "/terrain_pass/ompl/")
add_library(kleg_core SHARED ${KLEG_CORE_SOURCES})
add_library(kleg::core ALIAS kleg_core)
kleg_layer(kleg_core core)
target_link_libraries(kleg_core PUBLIC Eigen3::Eigen PRIVATE yaml-cpp nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
# The terrain pass's OMPL search is a library of its own, libkleg_ompl, that
# core opens when a pass first plans a path (terrain_pass/waypoint_search.h):
# a process that plans none never maps OMPL. Everything that plans links
# phases, which has it built.
add_library(kleg_ompl SHARED terrain_pass/ompl/ompl_waypoint_search.cpp terrain_pass/ompl/planner_factories.cpp)
target_link_libraries(kleg_ompl PRIVATE kleg_core ${OMPL_LIBRARIES})
target_include_directories(kleg_ompl SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_compile_options(kleg_ompl PRIVATE -Wall -Wextra)
set_target_properties(kleg_ompl PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)
install(TARGETS kleg_ompl LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
set(KLEG_OMPL_LIBRARY "$<TARGET_SONAME_FILE_NAME:kleg_ompl>")
set(KLEG_OMPL_LIBRARY ${KLEG_OMPL_LIBRARY} PARENT_SCOPE)  # the fuzzers compile core again
target_compile_definitions(kleg_core PRIVATE KLEG_OMPL_LIBRARY="${KLEG_OMPL_LIBRARY}")
# SHA-256 (core/input/sha256.h) is OpenSSL's libcrypto, opened by the first
# hash (its SONAME follows OpenSSL's major version).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
string(REGEX MATCH "^[0-9]+" kleg_openssl_major "${OPENSSL_VERSION}")
target_include_directories(kleg_core SYSTEM PRIVATE ${OPENSSL_INCLUDE_DIR})
set(KLEG_CRYPTO_LIBRARY "libcrypto.so.${kleg_openssl_major}")
set(KLEG_CRYPTO_LIBRARY ${KLEG_CRYPTO_LIBRARY} PARENT_SCOPE)  # the fuzzers compile core again
target_compile_definitions(kleg_core PRIVATE KLEG_CRYPTO_LIBRARY="${KLEG_CRYPTO_LIBRARY}")
