# Vision tools (§4.8-4.17): frame loading and drawing (OpenCV for PNG I/O, tools only),
# the `vision` runner, the evaluator, the colour trainer and the benchmark.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs imgproc)
find_package(nlohmann_json 3 REQUIRED)

add_library(rs_vision_tools STATIC FrameSet.cpp Overlay.cpp)
target_include_directories(rs_vision_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(rs_vision_tools SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(rs_vision_tools PUBLIC rs_vision rs_kinematics rs_utils ${OpenCV_LIBS}
                      nlohmann_json::nlohmann_json PRIVATE runswift_warnings)

add_executable(vision_yuv2png yuv2png.cpp)
target_link_libraries(vision_yuv2png PRIVATE rs_vision_tools runswift_warnings)

target_sources(rs_vision_tools PRIVATE Samples.cpp)

add_executable(vision_train train.cpp)
target_link_libraries(vision_train PRIVATE rs_vision_tools runswift_warnings)

target_sources(rs_vision_tools PRIVATE DetectionsJson.cpp)

add_executable(vision vision.cpp)
target_link_libraries(vision PRIVATE rs_vision_tools runswift_warnings)

add_executable(vision_label_ball label_ball.cpp)
target_link_libraries(vision_label_ball PRIVATE rs_vision_tools runswift_warnings)

target_sources(rs_vision_tools PRIVATE Evaluation.cpp)

add_executable(vision_eval eval.cpp)
target_link_libraries(vision_eval PRIVATE rs_vision_tools runswift_warnings)

add_executable(vision_bench bench.cpp)
target_link_libraries(vision_bench PRIVATE rs_vision_tools runswift_warnings)

# Simulated frames with ground-truth labels (SimWorld from utils/simulator, linked, not edited).
add_library(rs_vision_sim STATIC SimTruth.cpp)
target_link_libraries(rs_vision_sim PUBLIC rs_vision_tools sim_world PRIVATE runswift_warnings)
add_executable(vision_sim sim.cpp)
target_link_libraries(vision_sim PRIVATE rs_vision_sim runswift_warnings)
