# Localisation tools (chapter 5): loc_bench times the filters and measures their error on a
# synthetic tour of constructed observations (tests/localisation/Synth.hpp).
add_executable(loc_bench bench.cpp)
target_include_directories(loc_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests/localisation)
target_link_libraries(loc_bench PRIVATE rs_localisation rs_utils runswift_warnings)

# loc_eval: the logged estimates (localisation.logfile) against the simulator's ground truth.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs imgproc)
add_executable(loc_eval eval.cpp)
target_include_directories(loc_eval SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(loc_eval PRIVATE sim_world rs_types rs_utils ${OpenCV_LIBS} runswift_warnings)
