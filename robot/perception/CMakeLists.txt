# The Perception thread (§3.1.2). Its stages live in the sub-folders (kinematics, vision, ...),
# each its own library; this folder holds the adapter that runs them in order.
add_library(rs_perception STATIC PerceptionAdapter.cpp)
target_include_directories(rs_perception PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rs_perception PUBLIC rs_types rs_utils rs_blackboard rs_thread rs_kinematics rs_vision
                      rs_localisation rs_behaviour
                      PRIVATE runswift_warnings)
