# Off-Nao (§3.2.2, issue 18): the desktop debugging tool. The logic (decoding, overlay geometry,
# the field view, entropy and the hill climb, plot buffers, remote keys, colour training) is a
# plain library without Qt, tested in tests/offnao; the Qt5 Widgets app only draws and wires.
# Without Qt5 (qtbase5-dev, bin/debian-packages.txt) the tool is skipped, not the build.
find_package(nlohmann_json 3 REQUIRED)
add_library(offnao_core STATIC Stream.cpp Overlay.cpp FieldView.cpp CameraTuning.cpp PlotBuffer.cpp
            RemoteControl.cpp Calibration.cpp)
target_include_directories(offnao_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(offnao_core PUBLIC rs_recording rs_offnao_protocol rs_vision rs_kinematics
                      nlohmann_json::nlohmann_json PRIVATE runswift_warnings)

find_package(Qt5 5.11 QUIET COMPONENTS Widgets Network)
if(NOT Qt5_FOUND)
  message(STATUS "utils/offnao: Qt5 Widgets/Network not found (Debian: qtbase5-dev): the offnao app is skipped")
  return()
endif()
# Three translation units; no Q_OBJECT anywhere (signals go to lambdas), so no moc either.
add_executable(offnao main.cpp MainWindow.cpp Widgets.cpp)
target_link_libraries(offnao PRIVATE offnao_core Qt5::Widgets Qt5::Network runswift_warnings)
