# The blackboard (architecture.md): typed sections, one writer each.
add_library(rs_blackboard INTERFACE)
target_include_directories(rs_blackboard INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rs_blackboard INTERFACE rs_types Threads::Threads)
