# The simulator's world, sensors and cameras (issue 4), ctest LABEL simulator.
# Unit tests of the pieces, then the physics and camera tests that run a SimWorld.
runswift_add_test(NAME test_sim_units LABEL simulator
  SOURCES SimConfigTest.cpp UrdfTest.cpp MotorModelTest.cpp FootSensorsTest.cpp YuvFrameTest.cpp
          GroundTruthTest.cpp
  LIBS sim_world)
runswift_add_test(NAME test_sim_physics LABEL simulator TIMEOUT 300
  SOURCES StandTest.cpp SensorsTest.cpp BallTest.cpp DeterminismTest.cpp
  LIBS sim_world)
runswift_add_test(NAME test_sim_camera LABEL simulator TIMEOUT 300
  SOURCES CameraTest.cpp CameraEffectsTest.cpp
  LIBS sim_world)
