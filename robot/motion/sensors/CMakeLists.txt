# Motion's sensor processing (§6.12-6.16, §7.4): centre of pressure from the FSRs, the
# filtered IMU, fall and pick-up detection, and the generator guard that acts on them.
add_library(rs_motion_sensors STATIC
  CentreOfPressure.cpp
  ImuFilter.cpp
  FallDetector.cpp)
target_include_directories(rs_motion_sensors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(rs_motion_sensors PUBLIC rs_types PRIVATE runswift_warnings)
