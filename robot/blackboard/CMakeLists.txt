# The blackboard (architecture.md).
#  rs_section:    Section<T> (one writer, consistent snapshots), for any subsystem's own data.
#  rs_blackboard: the Blackboard that runswift's threads share; it holds every subsystem's
#                 published types, so it depends on them (they depend only on rs_section).
add_library(rs_section INTERFACE)
target_include_directories(rs_section INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rs_section INTERFACE rs_types Threads::Threads)

add_library(rs_blackboard INTERFACE)
target_link_libraries(rs_blackboard INTERFACE rs_section rs_kinematics rs_vision rs_gamecontroller
                      rs_teamcomm)
