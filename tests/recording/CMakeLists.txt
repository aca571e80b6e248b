# Recordings, offline replay and the Off-Nao stream (issue 18), ctest LABEL recording.
runswift_add_test(NAME test_recording_format LABEL recording
  SOURCES RecordingFormatTest.cpp RecorderTest.cpp
  LIBS rs_recording)
runswift_add_test(NAME test_offnao LABEL recording
  SOURCES OffNaoTest.cpp OffNaoRunswiftTest.cpp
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
