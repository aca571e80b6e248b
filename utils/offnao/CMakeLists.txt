# Off-Nao (§3.2.2, issue 18): the desktop debugging tool. The logic (decoding, overlay geometry,
# the field view, entropy and the hill climb, plot buffers, remote keys, colour training) is a
# plain library without Qt, tested in tests/offnao; the Qt5 Widgets app only draws and wires.
# Without Qt5 (qtbase5-dev, bin/debian-packages.txt) the tool is skipped, not the build.
find_package(nlohmann_json 3 REQUIRED)
add_library(offnao_core STATIC Stream.cpp Overlay.cpp FieldView.cpp CameraTuning.cpp PlotBuffer.cpp
            RemoteControl.cpp Calibration.cpp)
target_include_directories(offnao_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(offnao_core PUBLIC rs_recording rs_offnao_protocol rs_gamecontroller_codec rs_vision rs_kinematics
                      nlohmann_json::nlohmann_json PRIVATE runswift_warnings)

# The tool's stream parser has a libFuzzer target too (architecture.md: every parser), built with
# clang++ from the sources as utils/fuzz builds its targets, and run by utils/fuzz/run_fuzz.sh.
find_program(RUNSWIFT_CLANGXX NAMES clang++ clang++-14)
if(RUNSWIFT_CLANGXX AND NOT CMAKE_CROSSCOMPILING)
  add_executable(make_offnao_stream_seeds make_offnao_stream_seeds.cpp)
  target_link_libraries(make_offnao_stream_seeds PRIVATE rs_offnao_protocol rs_recording runswift_warnings)
  set(seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds_stream)
  add_custom_command(OUTPUT ${seeds}/stamp
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${seeds}
    COMMAND make_offnao_stream_seeds ${seeds}
    COMMAND ${CMAKE_COMMAND} -E touch ${seeds}/stamp
    DEPENDS make_offnao_stream_seeds COMMENT "Fuzz seeds (Off-Nao stream)")
  set(robot ${PROJECT_SOURCE_DIR}/robot)
  set(fuzz_sources ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_offnao_stream.cpp ${CMAKE_CURRENT_SOURCE_DIR}/Stream.cpp
      ${robot}/recording/RecordCodec.cpp ${robot}/recording/RecordingFile.cpp ${robot}/transmitter/OffNaoProtocol.cpp)
  file(GLOB_RECURSE fuzz_headers ${robot}/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/fuzz_offnao_stream)
  add_custom_command(OUTPUT ${out}
    COMMAND ${RUNSWIFT_CLANGXX} -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -g -O1 -std=c++20
            -I${robot} -I${CMAKE_CURRENT_SOURCE_DIR} -I${PROJECT_SOURCE_DIR}/utils/fuzz ${fuzz_sources} -o ${out}
    DEPENDS ${fuzz_sources} ${fuzz_headers}
    COMMENT "libFuzzer target fuzz_offnao_stream (clang++)" VERBATIM)
  add_custom_target(offnao_fuzzer ALL DEPENDS ${out} ${seeds}/stamp)
  add_test(NAME fuzz_offnao_stream
           COMMAND ${PROJECT_SOURCE_DIR}/utils/fuzz/run_fuzz.sh ${out} ${seeds}
                   ${CMAKE_CURRENT_BINARY_DIR}/fuzz_work 20000 16384)
  set_tests_properties(fuzz_offnao_stream PROPERTIES LABELS offnao TIMEOUT 300)
endif()

find_package(Qt5 5.11 QUIET COMPONENTS Widgets Network)
if(NOT Qt5_FOUND)
  message(STATUS "utils/offnao: Qt5 Widgets/Network not found (Debian: qtbase5-dev): the offnao app is skipped")
  return()
endif()
# Three translation units; no Q_OBJECT anywhere (signals go to lambdas), so no moc either.
add_executable(offnao main.cpp MainWindow.cpp Widgets.cpp)
target_link_libraries(offnao PRIVATE offnao_core Qt5::Widgets Qt5::Network runswift_warnings)

