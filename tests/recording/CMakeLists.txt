# Recordings, offline replay and the Off-Nao stream (issue 18), ctest LABEL recording.
runswift_add_test(NAME test_recording_format LABEL recording
  SOURCES RecordingFormatTest.cpp RecorderTest.cpp
  LIBS rs_recording)
runswift_add_test(NAME test_offnao LABEL recording
  SOURCES OffNaoTest.cpp
  LIBS rs_offnao)
