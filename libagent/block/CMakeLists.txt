# The shared block between libagent and runswift (§3.1): layout, both endpoints. Used by
# libagent (agent_core) and by runswift's AgentTouch/AgentEffector (rs_motion_agent).
add_library(agent_block STATIC
  AgentClient.cpp
  AgentEndpoint.cpp
  BlockNames.cpp
  Futex.cpp
  LayoutCheck.cpp
  SharedFile.cpp)
target_include_directories(agent_block PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(agent_block PUBLIC rs_types Threads::Threads PRIVATE runswift_warnings)
