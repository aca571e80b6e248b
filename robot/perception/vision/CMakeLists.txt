# Vision (§4.8-4.16): colour table, saliency scan, field edge, regions, robots, ball, goal
# posts, field lines, and the Camera seam. No OpenCV and no Eigen here: the hot loops run on
# plain arrays with no allocation per frame.

# What vision publishes (VisionTypes.hpp, Colour.hpp): header-only, for the blackboard.
add_library(rs_vision_types INTERFACE)
target_include_directories(rs_vision_types INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(rs_vision_types INTERFACE rs_kinematics_types rs_types)

add_library(rs_vision STATIC
  ColourTable.cpp
  ColourKernel.cpp
  Saliency.cpp
  FieldEdge.cpp
  RegionBuilder.cpp
  RobotDetector.cpp
  BallDetector.cpp
  GoalDetector.cpp
  FieldLineDetector.cpp
  Vision.cpp
  VisionConfig.cpp
  camera/CameraSettings.cpp
  camera/NaoCamera.cpp
  camera/SimCamera.cpp
  camera/SimCameraControls.cpp)
target_include_directories(rs_vision PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(rs_vision PUBLIC rs_vision_types rs_kinematics rs_types PRIVATE Boost::program_options runswift_warnings)
