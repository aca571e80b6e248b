# libagent's core (§3.1.1): the Agent against an abstract DCM, no NaoQi. agent_core is static
# so that tests and an in-process simulator can link it; libagent.so (target `agent`) wraps it
# behind the one C entry point of AgentEntry.hpp. naoqi/ adds the NaoQi glue to `agent` when a
# NaoQi SDK is given.
add_library(agent_core STATIC
  Agent.cpp
  AgentOptions.cpp
  AgentStatus.cpp
  AsyncLineSink.cpp
  ButtonGestures.cpp
  CommandGuard.cpp
  CommandRunner.cpp
  LedDisplay.cpp
  SafetySit.cpp
  SystemCommandRunner.cpp
  Warnings.cpp)
target_include_directories(agent_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(agent_core PUBLIC agent_block rs_types Boost::program_options Threads::Threads
                      PRIVATE runswift_warnings)

add_library(agent SHARED AgentEntry.cpp)
target_link_libraries(agent PRIVATE agent_core runswift_warnings)
set_target_properties(agent PROPERTIES
  OUTPUT_NAME agent            # libagent.so: NaoQi's autoload.ini loads module "agent"
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/libagent.map)
target_link_options(agent PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/libagent.map -Wl,--no-undefined)
if(NAOQI_SDK)
  set(_glue "with the NaoQi 1.x glue")
else()
  set(_glue "core only: NaoQi glue not compiled, no NAOQI_SDK")
endif()
set(LIBAGENT_BUILD_INFO "libagent ${PROJECT_VERSION} (${_glue})")
configure_file(AgentBuildInfo.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/AgentBuildInfo.hpp @ONLY)
target_include_directories(agent PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
