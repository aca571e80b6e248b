# The Perception thread (§3.1.2). Its stages live in the sub-folders (kinematics, vision, ...),
# each its own library; this folder holds the stages' wrappers (PerceptionStages) and the
# adapter that runs them in order.
# What Perception publishes (PerceptionBlackboard.hpp): header-only, for the blackboard.
add_library(rs_perception_types INTERFACE)
target_include_directories(rs_perception_types INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rs_perception_types INTERFACE rs_kinematics_types rs_vision_types)

add_library(rs_perception STATIC PerceptionAdapter.cpp PerceptionStages.cpp)
target_include_directories(rs_perception PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rs_perception PUBLIC rs_types rs_utils rs_blackboard rs_thread rs_kinematics rs_camera_calibration rs_vision
                      rs_localisation rs_behaviour
                      PRIVATE runswift_warnings)
