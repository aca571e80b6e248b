# Network tests (issue 8): GameController codecs and logic, team communication, the tools.
# Everything runs on loopback with ports the kernel hands out, so tests can run concurrently.
runswift_add_test(NAME test_gc_codec LABEL network
  SOURCES GcV7CodecTest.cpp GcV18CodecTest.cpp
  LIBS rs_gamecontroller_codec)
runswift_add_test(NAME test_gc_core LABEL network
  SOURCES GcCoreTest.cpp
  LIBS rs_gamecontroller)
runswift_add_test(NAME test_gc_loopback LABEL network
  SOURCES GcLoopbackTest.cpp
  LIBS rs_gamecontroller rs_gc_tools)
runswift_add_test(NAME test_team_packet LABEL network
  SOURCES TeamPacketTest.cpp TeammateTrackerTest.cpp
  LIBS rs_receiver rs_transmitter)
runswift_add_test(NAME test_team_loopback LABEL network
  SOURCES TeamLoopbackTest.cpp
  LIBS rs_receiver rs_transmitter)
runswift_add_test(NAME test_network_config LABEL network
  SOURCES NetworkConfigTest.cpp
  LIBS rs_gamecontroller rs_transmitter)
runswift_add_test(NAME test_gc_tools LABEL network
  SOURCES GameScriptTest.cpp PcapTest.cpp GcListenerTest.cpp
  LIBS rs_gc_tools Threads::Threads)
target_compile_definitions(test_gc_tools PRIVATE GC_LISTENER="$<TARGET_FILE:gc_listener>"
                                                 GC_SENDER="$<TARGET_FILE:gc_sender>")
add_dependencies(test_gc_tools gc_listener gc_sender)
# Two runswift processes and gc_sender on loopback: the network threads as main runs them.
runswift_add_test(NAME test_runswift_team LABEL network
  SOURCES RunswiftTeamTest.cpp
  LIBS rs_udp rs_utils
  DEFINES "RUNSWIFT_BIN=\"$<TARGET_FILE:runswift>\"" "GC_SENDER=\"$<TARGET_FILE:gc_sender>\"")
add_dependencies(test_runswift_team runswift gc_sender)
runswift_add_test(NAME test_gc_interop LABEL network
  SOURCES GcInteropTest.cpp
  LIBS rs_gamecontroller rs_gc_tools)
runswift_add_test(NAME test_loopback_only LABEL network
  SOURCES LoopbackOnlyTest.cpp
  LIBS rs_udp)
# Issue 22: the simulator with the real runswift and libagent (bin/play's scenario and two robots
# getting up), runswift as the README runs it by hand, and gc_sender, all under strace: every
# datagram and connection they make must go to loopback.
add_test(NAME no_packet_leaves_the_machine
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/no_packet_leaves.sh
          $<TARGET_FILE:simulator> $<TARGET_FILE:runswift> $<TARGET_FILE:gc_sender>
          ${PROJECT_SOURCE_DIR})
set_tests_properties(no_packet_leaves_the_machine PROPERTIES LABELS network TIMEOUT 300)
runswift_sanitizer_environment(no_packet_leaves_the_machine PTRACED)  # strace: no LeakSanitizer
