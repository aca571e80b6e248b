# Team communication, receiving side (§3.4.2).

# What the team threads publish (receiver/TeamData.hpp, transmitter/TeamPacket.hpp and
# OwnState.hpp): header-only, for the blackboard; TeamPacket's codec is in rs_teampacket.
add_library(rs_teamcomm_types INTERFACE)
target_include_directories(rs_teamcomm_types INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rs_teamcomm_types INTERFACE rs_gamecontroller_types rs_types)

add_library(rs_receiver STATIC TeammateTracker.cpp TeamReceiver.cpp)
target_include_directories(rs_receiver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rs_receiver PUBLIC rs_transmitter rs_udp rs_section rs_utils
                      PRIVATE runswift_warnings)

# Both halves under one name, for main.
add_library(rs_teamcomm INTERFACE)
target_link_libraries(rs_teamcomm INTERFACE rs_transmitter rs_receiver)
