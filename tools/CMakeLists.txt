add_subdirectory(kleg)
