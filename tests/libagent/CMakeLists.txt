# libagent tests (ctest -L libagent). fake_runswift is the runswift stand-in the process tests
# start and SIGKILL; the host tests load the built libagent.so through its C entry point.
add_executable(fake_runswift fake_runswift.cpp)
target_link_libraries(fake_runswift PRIVATE rs_motion_agent runswift_warnings)

set(_libagent_defs LIBAGENT_PATH="$<TARGET_FILE:agent>" FAKE_RUNSWIFT_PATH="$<TARGET_FILE:fake_runswift>")

runswift_add_test(NAME libagent_unit_test LABEL libagent
  SOURCES ButtonGesturesTest.cpp CommandGuardTest.cpp SafetySitTest.cpp WarningsLedsTest.cpp
          AsyncLineSinkTest.cpp
          TripleBufferTest.cpp BlockTest.cpp SensorScriptTest.cpp SystemCommandTest.cpp
          FilteredTouchTest.cpp
  LIBS agent_core dcmhost_lib rs_motion_agent)
target_compile_definitions(libagent_unit_test PRIVATE ${_libagent_defs})

runswift_add_test(NAME libagent_host_test LABEL libagent
  SOURCES AgentHostTest.cpp AgentButtonsTest.cpp
  LIBS agent_core dcmhost_lib rs_motion_agent)
target_compile_definitions(libagent_host_test PRIVATE ${_libagent_defs})
add_dependencies(libagent_host_test agent)

runswift_add_test(NAME libagent_process_test LABEL libagent TIMEOUT 300
  SOURCES RunswiftProcessTest.cpp
  LIBS agent_core dcmhost_lib rs_motion_agent)
target_compile_definitions(libagent_process_test PRIVATE ${_libagent_defs})
add_dependencies(libagent_process_test agent fake_runswift)

# Issue 20: the real runswift re-attaches after libagent restarts (unloaded, or its process killed).
runswift_add_test(NAME libagent_reattach_test LABEL libagent TIMEOUT 300
  SOURCES ReattachTest.cpp
  LIBS agent_core dcmhost_lib rs_motion_agent)
target_compile_definitions(libagent_reattach_test PRIVATE ${_libagent_defs}
  RUNSWIFT_PATH="$<TARGET_FILE:runswift>" DCMHOST_PATH="$<TARGET_FILE:dcmhost>" SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(libagent_reattach_test agent runswift dcmhost)
