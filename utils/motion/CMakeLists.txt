# Motion tools (issue 7): the in-process simulator rig, the scenario programs that print the
# walk/kick/get-up figures, the walk plots (§6.8.5) and the motion tick benchmark.
add_library(rs_motion_sim STATIC SimRig.cpp Recorder.cpp KickScenario.cpp KickTrial.cpp OdometryTrial.cpp GetupScenario.cpp GetupTrial.cpp)
target_include_directories(rs_motion_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(rs_motion_sim PRIVATE RUNSWIFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(rs_motion_sim PUBLIC sim_world rs_walk rs_motion rs_motion_sensors
                      Boost::program_options PRIVATE runswift_warnings)

add_executable(motion_scenarios motion_scenarios.cpp)
target_link_libraries(motion_scenarios PRIVATE rs_motion_sim Boost::program_options runswift_warnings)

# The Motion thread's compute per tick with FastWalk running (target p99 < 50 us).
add_executable(motion_bench motion_bench.cpp)
target_link_libraries(motion_bench PRIVATE rs_motion_sim Boost::program_options runswift_warnings)

# Designs and checks the get-up scripts (§6.11): static set-downs, per-keyframe play, search.
add_executable(getup_tool getup_tool.cpp)
target_link_libraries(getup_tool PRIVATE rs_motion_sim Boost::program_options runswift_warnings)

# Issue 16: walk, get-ups and kicks over a population of varied robots, ideal and realistic
# simulator profiles; prints median and worst.
add_executable(variation_bench variation_bench.cpp)
target_link_libraries(variation_bench PRIVATE rs_motion_sim Boost::program_options runswift_warnings)
