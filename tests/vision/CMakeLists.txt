# Vision tests (ctest -L vision): calibration files, region builder, the pipeline on synthetic
# frames, the camera seam's error paths and options, and the real B-Human frames.
runswift_add_test(NAME test_vision_colour LABEL vision
  SOURCES ColourCalibrationTest.cpp LIBS rs_vision)
runswift_add_test(NAME test_vision_regions LABEL vision
  SOURCES RegionBuilderTest.cpp LIBS rs_vision)
runswift_add_test(NAME test_vision_pipeline LABEL vision
  SOURCES PipelineTest.cpp LIBS rs_vision)
runswift_add_test(NAME test_vision_camera LABEL vision
  SOURCES CameraTest.cpp LIBS rs_vision Boost::program_options)
runswift_add_test(NAME test_vision_real_frames LABEL vision TIMEOUT 60
  SOURCES RealFramesTest.cpp LIBS rs_vision_tools
  DEFINES RUNSWIFT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../..")
runswift_add_test(NAME test_vision_field_edge LABEL vision
  SOURCES FieldEdgeTest.cpp LIBS rs_vision)
runswift_add_test(NAME test_vision_field_edge_portable LABEL vision
  SOURCES FieldEdgeTest.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../../robot/perception/vision/FieldEdge.cpp
  LIBS rs_vision DEFINES RUNSWIFT_VISION_NO_SIMD)
runswift_add_test(NAME test_vision_saliency LABEL vision
  SOURCES SaliencyTest.cpp LIBS rs_vision)
# The same checks on the scan's portable path (no SSE2, as on the Nao's Geode): Saliency.cpp
# compiled into the test with the SIMD path switched off (its symbols take the library's place).
runswift_add_test(NAME test_vision_saliency_portable LABEL vision
  SOURCES SaliencyTest.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../../robot/perception/vision/Saliency.cpp
  LIBS rs_vision DEFINES RUNSWIFT_VISION_NO_SIMD)
runswift_add_test(NAME test_vision_sim_frames LABEL vision TIMEOUT 60
  SOURCES SimFramesTest.cpp LIBS rs_vision_sim
  DEFINES RUNSWIFT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../..")
runswift_add_test(NAME test_vision_robots LABEL vision
  SOURCES RobotDetectorTest.cpp LIBS rs_vision)
# The simulated camera's controls (issue 18: Off-Nao's Auto Tune against the simulator).
runswift_add_test(NAME test_vision_sim_camera_controls LABEL vision
  SOURCES SimCameraControlsTest.cpp LIBS rs_vision)
