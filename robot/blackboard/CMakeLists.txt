# The blackboard (architecture.md).
#  rs_section:    Section<T> (one writer, consistent snapshots), for any subsystem's own data.
#  rs_blackboard: the Blackboard that runswift's threads share. Its payloads are plain data in
#                 the subsystems' header-only type targets (rs_*_types, INTERFACE libraries), so
#                 linking it links no subsystem's code: a reader of the game section does not
#                 pull in the GameController, nor a reader of perception the vision code.
add_library(rs_section INTERFACE)
target_include_directories(rs_section INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rs_section INTERFACE rs_types Threads::Threads)

add_library(rs_blackboard INTERFACE)
target_link_libraries(rs_blackboard INTERFACE rs_section rs_types rs_perception_types rs_localisation_types
                      rs_gamecontroller_types rs_teamcomm_types)
