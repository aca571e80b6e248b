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
# Issue 16: variation_bench's kick options. One SlowWalk kick (SLOW with power, §6.10) on
# variation seed 1 under the realistic profile: it must not fall and roll the ball 1-2 m
# (utils/motion/README.md: 1.35-1.56 m on that robot); a misspelt action is refused by name.
add_test(NAME motion_variation_bench_slow_kick
         COMMAND variation_bench --robots 1 --profiles realistic --what kick --kick-tries 1
                 --kick-kinds forward --kick-actions slow)
set_tests_properties(motion_variation_bench_slow_kick PROPERTIES LABELS motion TIMEOUT 120
  PASS_REGULAR_EXPRESSION "robot  1:[^\n]* kick forward/slow 0/1 fell, median 1\\.[0-9][0-9] m")
add_test(NAME motion_variation_bench_bad_kick_action
         COMMAND variation_bench --robots 1 --what kick --kick-actions slowly)
set_tests_properties(motion_variation_bench_bad_kick_action PROPERTIES LABELS motion TIMEOUT 60
  PASS_REGULAR_EXPRESSION "--kick-actions: 'slowly': must be kick or slow")
runswift_sanitizer_environment(motion_variation_bench_slow_kick motion_variation_bench_bad_kick_action)
set_property(TEST motion_variation_bench_slow_kick motion_variation_bench_bad_kick_action APPEND PROPERTY
             ENVIRONMENT "RUNSWIFT_SHARED_DIR=${RUNSWIFT_SHARED_DIR}")
# --walk-config: config/motion/realistic-odometry.cfg's turn slips reach the walk (variation_bench
# prints the slips it ran with); a file with other keys is refused naming the file and line.
add_test(NAME motion_variation_bench_walk_config
         COMMAND variation_bench --robots 1 --first-seed 6 --profiles realistic --what odometry
                 --walk-config ${PROJECT_SOURCE_DIR}/config/motion/realistic-odometry.cfg)
set_tests_properties(motion_variation_bench_walk_config PROPERTIES LABELS motion TIMEOUT 120
  PASS_REGULAR_EXPRESSION "odometry \\(slips forward 0\\.940, backward 0\\.940, left 0\\.920, turn 0\\.877, on the spot 0\\.591\\)")
add_test(NAME motion_scenarios_bad_walk_config
         COMMAND motion_scenarios odometry --walk-config ${PROJECT_SOURCE_DIR}/config/runswift.cfg)
set_tests_properties(motion_scenarios_bad_walk_config PROPERTIES LABELS motion TIMEOUT 60
  PASS_REGULAR_EXPRESSION "runswift\\.cfg:[0-9]+: '[a-z_.]+' is not a walk or kick option")
runswift_sanitizer_environment(motion_variation_bench_walk_config motion_scenarios_bad_walk_config)
set_property(TEST motion_variation_bench_walk_config motion_scenarios_bad_walk_config APPEND PROPERTY
             ENVIRONMENT "RUNSWIFT_SHARED_DIR=${RUNSWIFT_SHARED_DIR}")
