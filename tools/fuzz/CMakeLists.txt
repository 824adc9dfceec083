# The libFuzzer targets for the scenario loader and the other inputs
# (tools/ci/fuzz.sh runs them).
# Configure with -DKLEG_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++; on Debian 12:
# apt-get install clang libclang-rt-14-dev.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "KLEG_FUZZ needs clang for libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

# The loader, the terrains, the phases and the assembler, compiled again with
# coverage and sanitizers into a static library of their own; the shared
# kleg libraries and the solvers are not part of what is fuzzed.
set(KLEG_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
file(GLOB_RECURSE KLEG_FUZZ_CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/*.cpp)
file(GLOB KLEG_FUZZ_PHASE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/phases/*.cpp)
set(KLEG_FUZZ_LIBRARY_SOURCES ${KLEG_FUZZ_CORE_SOURCES} ${KLEG_FUZZ_PHASE_SOURCES})
add_library(kleg_fuzz_core STATIC ${KLEG_FUZZ_LIBRARY_SOURCES})
target_compile_options(kleg_fuzz_core PRIVATE ${KLEG_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
target_include_directories(kleg_fuzz_core PUBLIC ${PROJECT_BINARY_DIR}/include/kleg_core ${PROJECT_BINARY_DIR}/include/kleg_phases)
target_include_directories(kleg_fuzz_core SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_compile_definitions(kleg_fuzz_core PRIVATE KLEG_CRYPTO_LIBRARY="${KLEG_CRYPTO_LIBRARY}"
  KLEG_OMPL_LIBRARY="${KLEG_OMPL_LIBRARY}")
target_link_libraries(kleg_fuzz_core PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json ${OMPL_LIBRARIES}
  ${CMAKE_DL_LIBS})

# fuzz_scenario reads scenario files; fuzz_inputs heightmaps and --set items.
foreach(target fuzz_scenario fuzz_inputs)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE ${KLEG_FUZZ_FLAGS} -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE ${KLEG_FUZZ_FLAGS} -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE kleg_fuzz_core)
  target_compile_definitions(${target} PRIVATE KLEG_FUZZ_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/corpus/bad")
endforeach()
