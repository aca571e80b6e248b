# runswift (report §3.1.2): the libraries of each subsystem, then the executable.
# Include paths are rooted here: #include "types/body.hpp", "utils/llog.hpp", ...

add_library(rs_types STATIC types/body.cpp types/ActionCommand.cpp)
target_include_directories(rs_types PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rs_types PRIVATE runswift_warnings)

# One folder per subsystem, each with its own CMakeLists.txt, in dependency order.
set(RUNSWIFT_SUBSYSTEMS
  utils blackboard thread
  perception/kinematics perception/vision perception/localisation perception/behaviour
  perception
  motion/sensors motion/walk
  motion gamecontroller transmitter receiver offnao recording)
foreach(dir IN LISTS RUNSWIFT_SUBSYSTEMS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The runswift executable: main() wires the options, the blackboard and the threads.
add_library(rs_core_options STATIC CoreOptions.cpp)
target_include_directories(rs_core_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rs_core_options PUBLIC rs_types rs_utils PRIVATE runswift_warnings)

add_executable(runswift main.cpp)
target_link_libraries(runswift PRIVATE rs_core_options rs_perception rs_motion rs_motion_agent rs_recording rs_offnao rs_thread
                      rs_gamecontroller rs_teamcomm rs_utils rs_types runswift_warnings)
install(TARGETS runswift RUNTIME DESTINATION bin)
