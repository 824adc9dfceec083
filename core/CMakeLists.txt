# The problem and everything it is made of; it knows no phase type and no
# solver library. Each folder is one concern (see docs/architecture.md).
file(GLOB_RECURSE KLEG_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kleg_core SHARED ${KLEG_CORE_SOURCES})
add_library(kleg::core ALIAS kleg_core)
kleg_layer(kleg_core core)
target_link_libraries(kleg_core PUBLIC Eigen3::Eigen PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
# The terrain pass owns OMPL; no public header includes it (planner_catalogue.h
# forward-declares the two types makePlanner takes and returns).
target_link_libraries(kleg_core PRIVATE ${OMPL_LIBRARIES})
target_include_directories(kleg_core SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
# SHA-256 (core/input/sha256.h) is OpenSSL's libcrypto.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
target_link_libraries(kleg_core PRIVATE OpenSSL::Crypto)
