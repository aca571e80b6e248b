# Motion: generators, the generator tree and the Motion adapter.
runswift_add_test(NAME motion_generators_test LABEL motion SOURCES generators_test.cpp
                  LIBS rs_motion
                  DEFINES "RUNSWIFT_POS_DIR=\"${PROJECT_SOURCE_DIR}/config/pos\"")
runswift_add_test(NAME motion_fallguard_kick_test LABEL motion SOURCES fallguard_kick_test.cpp
                  LIBS rs_motion rs_walk)
# In the simulator (MuJoCo, the Nao model from RUNSWIFT_SHARED_DIR): robust facts only.
runswift_add_test(NAME motion_sim_test LABEL motion SOURCES sim_motion_test.cpp
                  LIBS rs_motion_sim TIMEOUT 120)
