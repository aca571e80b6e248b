# The Motion thread (§6.3): Touch -> Generator -> Effector, one tick per DCM cycle.
add_library(rs_motion STATIC
  touch/NullTouch.cpp
  effector/NullEffector.cpp
  generator/Poses.cpp
  generator/PosFile.cpp
  generator/ActionGenerator.cpp
  generator/StandGenerator.cpp
  generator/HeadGenerator.cpp
  generator/ClippedGenerator.cpp
  generator/DistributedGenerator.cpp
  generator/FallGuardGenerator.cpp
  MotionAdapter.cpp)
target_include_directories(rs_motion PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rs_motion PUBLIC rs_types rs_utils rs_section rs_thread rs_motion_sensors rs_walk
                      PRIVATE runswift_warnings)

# --- The libagent seams: AgentTouch, AgentEffector, FilteredTouch (libagent issue) ---
add_library(rs_motion_agent STATIC
  touch/AgentTouch.cpp
  touch/FilteredTouch.cpp
  effector/AgentEffector.cpp)
target_include_directories(rs_motion_agent PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rs_motion_agent PUBLIC rs_types rs_utils agent_block
                        PRIVATE Boost::program_options runswift_warnings)
