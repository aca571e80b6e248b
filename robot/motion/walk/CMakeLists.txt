# The walks and kicks (§6.6-6.10): FastWalk, SlowWalk with its kicks, the omni-directional
# KickGenerator, the walk options, and the function that installs them in the generator tree.
add_library(rs_walk STATIC
  LegStance.cpp
  FastWalkGenerator.cpp
  SlowWalkGenerator.cpp
  KickGenerator.cpp
  WalkGenerators.cpp
  WalkConfig.cpp)
target_include_directories(rs_walk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(rs_walk PUBLIC rs_types rs_utils rs_kinematics rs_motion_sensors
                      PRIVATE Boost::program_options runswift_warnings)
