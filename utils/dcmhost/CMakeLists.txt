# The DCM test host (libagent issue): loads libagent.so as NaoQi would and plays a scripted DCM.
# Library `dcmhost` for tests and the simulator; `dcmhost` the command line; and the latency
# benchmark `libagent_latency_bench`.
add_library(dcmhost_lib STATIC DcmHost.cpp LoadedAgent.cpp ScriptedDcm.cpp SensorScript.cpp)
target_include_directories(dcmhost_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Only headers of agent_core (the entry point, Dcm, config) are needed: the Agent itself comes
# from the dlopen()ed libagent.so. agent_core is linked for its option helpers.
target_link_libraries(dcmhost_lib PUBLIC agent_core rs_types ${CMAKE_DL_LIBS} PRIVATE runswift_warnings)
add_dependencies(dcmhost_lib agent)

add_executable(dcmhost dcmhost_main.cpp)
target_link_libraries(dcmhost PRIVATE dcmhost_lib rs_utils Boost::program_options runswift_warnings)
target_compile_definitions(dcmhost PRIVATE DCMHOST_DEFAULT_AGENT="$<TARGET_FILE:agent>")

add_executable(libagent_latency_bench latency_bench.cpp)
target_link_libraries(libagent_latency_bench PRIVATE dcmhost_lib rs_motion_agent rs_utils Boost::program_options
                      runswift_warnings)
target_compile_definitions(libagent_latency_bench PRIVATE DCMHOST_DEFAULT_AGENT="$<TARGET_FILE:agent>")
