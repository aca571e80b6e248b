# The simulator's world, sensors and cameras (issue 4), ctest LABEL simulator.
# Unit tests of the pieces, then the physics and camera tests that run a SimWorld.
runswift_add_test(NAME test_sim_units LABEL simulator
  SOURCES SimConfigTest.cpp UrdfTest.cpp MotorModelTest.cpp FootSensorsTest.cpp YuvFrameTest.cpp
          GroundTruthTest.cpp
  LIBS sim_world)
runswift_add_test(NAME test_sim_physics LABEL simulator TIMEOUT 300
  SOURCES StandTest.cpp SensorsTest.cpp BallTest.cpp DeterminismTest.cpp PhysicsStepTest.cpp SonarRaysTest.cpp
  LIBS sim_world)
runswift_add_test(NAME test_sim_referee LABEL simulator
  SOURCES RefereeTest.cpp
  LIBS sim_dcm)
runswift_add_test(NAME test_sim_camera LABEL simulator TIMEOUT 300
  SOURCES CameraTest.cpp CameraEffectsTest.cpp VenueTest.cpp
  LIBS sim_world)

# The whole loop: the real runswift and libagent.so in the simulator (SimDcm, scenarios,
# SimCamera); each test well under a minute on a loaded 2-core machine.
set(_sim_loop_defs LIBAGENT_PATH="$<TARGET_FILE:agent>" RUNSWIFT_PATH="$<TARGET_FILE:runswift>"
    SOURCE_DIR="${PROJECT_SOURCE_DIR}")
runswift_add_test(NAME test_sim_scenario LABEL simulator
  SOURCES ScenarioTest.cpp SimCameraTest.cpp
  LIBS sim_dcm rs_vision DEFINES ${_sim_loop_defs})
add_dependencies(test_sim_scenario agent)
# sim_loop_test(<name> <timeout s> <source>): one of those with runswift in the loop.
function(sim_loop_test name timeout source)
  runswift_add_test(NAME ${name} LABEL simulator TIMEOUT ${timeout}
    SOURCES ${source}
    LIBS sim_dcm DEFINES ${_sim_loop_defs})
  add_dependencies(${name} agent runswift)
endfunction()
sim_loop_test(test_sim_loop 180 SimLoopTest.cpp)
sim_loop_test(test_sim_clock 120 SimClockTest.cpp)
sim_loop_test(test_sim_walk 120 SimWalkTest.cpp)
sim_loop_test(test_sim_match 240 SimMatchTest.cpp)

# Issue 16: the simulator a robot would recognise: latencies, real motors and sensors,
# robot-to-robot variation, the realistic profile.
runswift_add_test(NAME test_sim_realism LABEL simulator TIMEOUT 120
  SOURCES RealismUnitsTest.cpp RealismTest.cpp
  LIBS sim_dcm)
# Issue 16: the realistic profile through utils/motion's rig (its options, its walk).
runswift_add_test(NAME test_sim_realistic_walk LABEL simulator TIMEOUT 120
  SOURCES RealisticWalkTest.cpp
  LIBS rs_motion_sim)
