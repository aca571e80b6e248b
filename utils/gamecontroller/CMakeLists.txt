# GameController tools (issue 8): gc_listener (a command-line GameControllerTester) and
# gc_sender (the project's own GameController for simulated matches and tests).
add_library(rs_gc_tools STATIC GcJson.cpp Pcap.cpp GameModel.cpp GameScript.cpp
            GameControllerSender.cpp)
target_include_directories(rs_gc_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(rs_gc_tools PUBLIC rs_gamecontroller_codec rs_udp nlohmann_json::nlohmann_json
                      PRIVATE runswift_warnings)

add_executable(gc_listener gc_listener.cpp)
target_link_libraries(gc_listener PRIVATE rs_gc_tools rs_utils Boost::program_options runswift_warnings)

add_executable(gc_sender gc_sender.cpp)
target_link_libraries(gc_sender PRIVATE rs_gc_tools rs_utils Boost::program_options runswift_warnings)
