# Motion: generators, the generator tree and the Motion adapter.
runswift_add_test(NAME motion_generators_test LABEL motion SOURCES generators_test.cpp
                  LIBS rs_motion
                  DEFINES "RUNSWIFT_POS_DIR=\"${PROJECT_SOURCE_DIR}/config/pos\"")
runswift_add_test(NAME motion_fallguard_kick_test LABEL motion SOURCES fallguard_kick_test.cpp
                  LIBS rs_motion rs_walk)
