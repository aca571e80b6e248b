# Recordings, offline replay and the Off-Nao stream (issue 18), ctest LABEL recording.
runswift_add_test(NAME test_recording_format LABEL recording
  SOURCES RecordingFormatTest.cpp RecorderTest.cpp
  LIBS rs_recording)
runswift_add_test(NAME test_offnao LABEL recording
  SOURCES OffNaoTest.cpp OffNaoRunswiftTest.cpp CalibrationCommandTest.cpp
  LIBS rs_offnao
  DEFINES RUNSWIFT_PATH="$<TARGET_FILE:runswift>")
add_dependencies(test_offnao runswift)
# A run recorded in the simulator (the real runswift and libagent.so) and replayed by runswift.
runswift_add_test(NAME test_replay LABEL recording TIMEOUT 180
  SOURCES ReplayTest.cpp
  LIBS sim_dcm rs_recording
  DEFINES LIBAGENT_PATH="$<TARGET_FILE:agent>" RUNSWIFT_PATH="$<TARGET_FILE:runswift>"
          SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(test_replay PRIVATE ${PROJECT_SOURCE_DIR}/tests/simulator)
add_dependencies(test_replay agent runswift)
# A minimal Off-Nao client for the measurements (README: Perception with and without a client).
add_executable(offnao_probe offnao_probe.cpp)
target_link_libraries(offnao_probe PRIVATE rs_offnao_protocol runswift_warnings)
# Two simulated robots recording their team-mates and game, one recording replayed with them
# (TeamReplayTest.cpp). Its recording of robot 0 stays in the build tree for Off-Nao's field-view
# test (tests/offnao: the ctest fixture offnao_team_recording).
runswift_add_test(NAME test_team_replay LABEL recording TIMEOUT 180
  SOURCES TeamReplayTest.cpp
  LIBS sim_dcm rs_recording
  DEFINES LIBAGENT_PATH="$<TARGET_FILE:agent>" RUNSWIFT_PATH="$<TARGET_FILE:runswift>"
          SOURCE_DIR="${PROJECT_SOURCE_DIR}" TEAM_RECORDING="${CMAKE_BINARY_DIR}/tests/recording/team2.rsrec")
if(TARGET test_team_replay)
  target_include_directories(test_team_replay PRIVATE ${PROJECT_SOURCE_DIR}/tests/simulator)
  add_dependencies(test_team_replay agent runswift)
  # gtest_discover_tests names the tests only when ctest reads <target>_TESTS, so the fixture is
  # set from a file ctest includes after them (as cmake/RunswiftTest.cmake's sanitizer options).
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/test_team_replay_fixture.cmake"
    "if(DEFINED test_team_replay_TESTS)\n"
    "  set_tests_properties(\${test_team_replay_TESTS} PROPERTIES FIXTURES_SETUP offnao_team_recording)\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${CMAKE_CURRENT_BINARY_DIR}/test_team_replay_fixture.cmake")
endif()
