# Team communication, sending side (§3.4.2), and the boost::asio UDP endpoint every network
# thread uses.
add_library(rs_udp STATIC UdpSocket.cpp)
target_include_directories(rs_udp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rs_udp PUBLIC rs_utils Boost::boost Threads::Threads PRIVATE runswift_warnings)

add_library(rs_teampacket STATIC TeamPacket.cpp)
target_include_directories(rs_teampacket PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rs_teampacket PUBLIC rs_types PRIVATE runswift_warnings)

add_library(rs_transmitter STATIC TeamCommConfig.cpp TeamTransmitter.cpp)
target_include_directories(rs_transmitter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rs_transmitter
  PUBLIC rs_teampacket rs_udp rs_types rs_utils rs_section Boost::program_options
  PRIVATE runswift_warnings)

# The Off-Nao transmitter (§3.4.3, issue 18): the TCP stream to the desktop tool and its commands.
# The protocol is its own library so the fuzz target and the tools use the parser alone.
find_package(nlohmann_json 3 REQUIRED)
add_library(rs_offnao_protocol STATIC OffNaoProtocol.cpp)
target_include_directories(rs_offnao_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rs_offnao_protocol PUBLIC rs_recording nlohmann_json::nlohmann_json PRIVATE runswift_warnings)
add_library(rs_offnao STATIC OffNaoConfig.cpp OffNaoTransmitter.cpp)
target_include_directories(rs_offnao PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rs_offnao PUBLIC rs_offnao_protocol rs_camera_calibration rs_recording rs_udp rs_blackboard rs_gamecontroller_codec rs_thread rs_utils
                      Boost::boost Boost::program_options Threads::Threads PRIVATE runswift_warnings)
