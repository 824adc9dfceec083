add_subdirectory(kleg)
add_subdirectory(bench)
