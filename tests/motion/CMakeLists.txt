# Motion: generators, the generator tree and the Motion adapter.
runswift_add_test(NAME motion_generators_test LABEL motion SOURCES GeneratorsTest.cpp
                  LIBS rs_motion
                  DEFINES "RUNSWIFT_POS_DIR=\"${PROJECT_SOURCE_DIR}/config/pos\"")
runswift_add_test(NAME motion_fallguard_kick_test LABEL motion SOURCES FallguardKickTest.cpp
                  LIBS rs_motion rs_walk)
# In the simulator (MuJoCo, the Nao model from RUNSWIFT_SHARED_DIR): robust facts only.
runswift_add_test(NAME motion_sim_test LABEL motion SOURCES SimMotionTest.cpp
                  LIBS rs_motion_sim TIMEOUT 120)
# SlowWalk (§6.7) and its kicks (§6.10): the CoM over the support foot, the WALK wiring, and
# in the simulator upright, forward and kicking.
runswift_add_test(NAME motion_slowwalk_test LABEL motion SOURCES SlowWalkTest.cpp
                  LIBS rs_motion_sim TIMEOUT 120)
# Get-ups (§6.11) in the simulator: pushed over, the fall guard's script stands the robot up.
runswift_add_test(NAME motion_getup_sim_test LABEL motion SOURCES GetupSimTest.cpp
                  LIBS rs_motion_sim TIMEOUT 300)
# Issue 16: the realistic simulator profile, nominal robot: the walk's defaults and the get-ups.
runswift_add_test(NAME motion_realistic_test LABEL motion SOURCES RealisticMotionTest.cpp
                  LIBS rs_motion_sim TIMEOUT 120)
