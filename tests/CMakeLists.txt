# Tests, one folder per subsystem (its ctest LABEL), each with its own CMakeLists.txt.
runswift_add_subdirectories()
