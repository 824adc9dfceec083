# A program outside the kleg tree that plans through the installed library:
#   cmake -S tools/example_consumer -B build-consumer -DCMAKE_PREFIX_PATH=<kleg prefix>
cmake_minimum_required(VERSION 3.16)
project(kleg_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(kleg REQUIRED)
add_executable(plan_scenario plan_scenario.cpp)
target_link_libraries(plan_scenario PRIVATE kleg::kleg)
