# Kinematics and camera geometry (§4.3-4.7, §6.6.1, Appendix B): forward kinematics, leg IK,
# centre of mass, the per-frame camera geometry vision uses (horizon, body exclusion,
# pixel <-> ground). Motion links it for the IK and the CoM.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# The types it publishes (RobotGeometry, CameraGeometry, CameraIntrinsics): header-only, for the
# blackboard; CameraGeometry's member functions are in rs_kinematics, which a caller links.
add_library(rs_kinematics_types INTERFACE)
target_include_directories(rs_kinematics_types INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(rs_kinematics_types INTERFACE rs_types)

add_library(rs_kinematics STATIC
  ForwardKinematics.cpp
  LegIK.cpp
  CameraGeometry.cpp
  BodyExclusion.cpp
  Kinematics.cpp
  KinematicsConfig.cpp)
target_include_directories(rs_kinematics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(rs_kinematics
  PUBLIC rs_kinematics_types rs_types Eigen3::Eigen
  PRIVATE Boost::program_options runswift_warnings)

# The offsets changed while runswift runs (Off-Nao's calibration command, issue 18): the hand-over
# to Perception and the saved file.
add_library(rs_camera_calibration STATIC CameraCalibration.cpp)
target_include_directories(rs_camera_calibration PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(rs_camera_calibration PUBLIC rs_kinematics PRIVATE rs_utils runswift_warnings)
