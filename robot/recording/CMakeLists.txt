# Recordings and offline replay (issue 18): the format, the recorder, the replay source.
find_package(nlohmann_json 3 REQUIRED)
add_library(rs_recording STATIC RecordCodec.cpp RecordingFile.cpp Recorder.cpp RecordingConfig.cpp
            ReplaySource.cpp)
target_include_directories(rs_recording PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rs_recording PUBLIC rs_types rs_utils rs_blackboard nlohmann_json::nlohmann_json
                      Boost::program_options Threads::Threads PRIVATE runswift_warnings)

add_executable(recording_dump recording_dump.cpp)
target_link_libraries(recording_dump PRIVATE rs_recording runswift_warnings)
