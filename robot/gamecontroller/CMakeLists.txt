# The GameController (§3.4.1): the protocol codecs (pure, fuzzed), the game logic and the
# receiver thread's module.

# What it publishes (GameInfo.hpp, Rejection.hpp, Parsed.hpp): header-only, for the blackboard;
# the name() functions GameInfo.hpp declares are in rs_gamecontroller_codec.
add_library(rs_gamecontroller_types INTERFACE)
target_include_directories(rs_gamecontroller_types INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)

add_library(rs_gamecontroller_codec STATIC
  GameControlV7.cpp
  GameControlV18.cpp
  GameInfo.cpp
  GameInterpreter.cpp)
target_include_directories(rs_gamecontroller_codec PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rs_gamecontroller_codec PUBLIC rs_gamecontroller_types PRIVATE runswift_warnings)

add_library(rs_gamecontroller STATIC
  GameControllerConfig.cpp
  GameControllerCore.cpp
  GameControllerReceiver.cpp)
target_include_directories(rs_gamecontroller PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rs_gamecontroller
  PUBLIC rs_gamecontroller_codec rs_udp rs_types rs_utils rs_section Boost::program_options
  PRIVATE runswift_warnings)
