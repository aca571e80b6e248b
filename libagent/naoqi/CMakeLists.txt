# The NaoQi 1.x glue (§3.1.1): makes libagent.so a NaoQi module. Compiled only when a NaoQi SDK
# is given (-DNAOQI_SDK=/path/to/naoqi-sdk-1.x: include/alcommon/..., lib/libalcommon.so, ...).
# The SDK is not available on the project's build machines: these sources have never been
# compiled (libagent/README.md says what has been).
if(NOT NAOQI_SDK)
  message(STATUS "libagent: NaoQi glue not compiled (no -DNAOQI_SDK); libagent.so is the core "
                 "behind its C entry point, which the DCM test host and the simulator load")
  return()
endif()

find_path(NAOQI_INCLUDE_DIR alcommon/almodule.h PATHS ${NAOQI_SDK}/include NO_DEFAULT_PATH REQUIRED)
set(NAOQI_LIBS "")
foreach(lib alcommon alproxies almemoryfastaccess alvalue alerror altools)
  find_library(NAOQI_${lib}_LIBRARY ${lib} PATHS ${NAOQI_SDK}/lib NO_DEFAULT_PATH REQUIRED)
  list(APPEND NAOQI_LIBS ${NAOQI_${lib}_LIBRARY})
endforeach()
message(STATUS "libagent: compiling the NaoQi glue against ${NAOQI_SDK}")

target_sources(agent PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/AgentModule.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ModuleEntry.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/NaoqiDcm.cpp)
target_include_directories(agent SYSTEM PRIVATE ${NAOQI_INCLUDE_DIR})
target_link_libraries(agent PRIVATE ${NAOQI_LIBS})
