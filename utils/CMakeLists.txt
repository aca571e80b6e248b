# Workstation tools: each folder is one tool with its own CMakeLists.txt.
runswift_add_subdirectories()
