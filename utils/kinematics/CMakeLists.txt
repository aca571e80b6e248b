# Kinematics tools: the `kinematics` command line (FK/IK as JSON), the real-data comparison
# with B-Human's camera poses, the field-line overlay on real frames, and the benchmark.

# Reading the B-Human 2009 frames' meta.json (no OpenCV: the tests link it too).
add_library(rs_kinematics_bhuman STATIC BHumanLog.cpp)
target_include_directories(rs_kinematics_bhuman PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(rs_kinematics_bhuman PUBLIC rs_kinematics PRIVATE nlohmann_json::nlohmann_json runswift_warnings)

add_executable(kinematics_realdata kinematics_realdata.cpp)
target_link_libraries(kinematics_realdata PRIVATE rs_kinematics_bhuman rs_utils runswift_warnings)

# Overlays of projected field lines on the real frames (OpenCV only here, not in rs_kinematics).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_library(rs_kinematics_frames STATIC FieldPoseFit.cpp YuyvFrame.cpp FrameAnalysis.cpp)
target_include_directories(rs_kinematics_frames PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(rs_kinematics_frames SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(rs_kinematics_frames PUBLIC rs_kinematics_bhuman ${OpenCV_LIBS} PRIVATE runswift_warnings)

add_executable(kinematics_overlay kinematics_overlay.cpp)
target_link_libraries(kinematics_overlay PRIVATE rs_kinematics_frames runswift_warnings)

# `kinematics fk|ik ...`: FK and IK from the command line as JSON.
add_executable(kinematics kinematics_cli.cpp)
target_link_libraries(kinematics PRIVATE rs_kinematics Boost::program_options nlohmann_json::nlohmann_json
                      runswift_warnings)

# Time per kinematics update and per IK call (prints figures; not a test).
add_executable(kinematics_benchmark kinematics_benchmark.cpp)
target_link_libraries(kinematics_benchmark PRIVATE rs_kinematics rs_perception rs_utils runswift_warnings)
