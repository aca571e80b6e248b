# Kinematics tests (ctest -L kinematics). The URDF and the B-Human frames come from
# RUNSWIFT_SHARED_DIR, which runswift_add_test puts in the environment.
runswift_add_test(NAME kinematics_model_test LABEL kinematics
  SOURCES ModelTest.cpp UrdfModel.cpp
  LIBS rs_kinematics sim_urdf)
runswift_add_test(NAME kinematics_ik_test LABEL kinematics
  SOURCES LegIKTest.cpp
  LIBS rs_kinematics)
runswift_add_test(NAME kinematics_camera_test LABEL kinematics
  SOURCES CameraGeometryTest.cpp
  LIBS rs_kinematics)
runswift_add_test(NAME kinematics_body_test LABEL kinematics
  SOURCES BodyExclusionTest.cpp
  LIBS rs_kinematics)
runswift_add_test(NAME kinematics_config_test LABEL kinematics
  SOURCES KinematicsConfigTest.cpp
  LIBS rs_kinematics Boost::program_options)
runswift_add_test(NAME kinematics_realdata_test LABEL kinematics
  SOURCES RealDataTest.cpp
  LIBS rs_kinematics_bhuman)
runswift_add_test(NAME kinematics_realframes_test LABEL kinematics
  SOURCES RealFramesTest.cpp
  LIBS rs_kinematics_frames)
find_package(nlohmann_json 3 REQUIRED)
runswift_add_test(NAME kinematics_cli_test LABEL kinematics
  SOURCES CliTest.cpp
  LIBS rs_kinematics nlohmann_json::nlohmann_json)
target_include_directories(kinematics_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/utils/kinematics)
target_compile_definitions(kinematics_cli_test PRIVATE KINEMATICS_TOOL="$<TARGET_FILE:kinematics>")
add_dependencies(kinematics_cli_test kinematics)
runswift_add_test(NAME kinematics_joint_history_test LABEL kinematics
  SOURCES JointHistoryTest.cpp
  LIBS rs_perception)
runswift_add_test(NAME kinematics_torso_tilt_test LABEL kinematics
  SOURCES TorsoTiltTest.cpp
  LIBS rs_perception)
