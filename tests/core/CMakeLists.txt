# Tests of runswift's core: options, llog, speech, blackboard, thread watcher, Null touch, main.
runswift_add_test(NAME core_options_test LABEL core SOURCES options_test.cpp LIBS rs_utils)
runswift_add_test(NAME core_llog_test LABEL core SOURCES llog_test.cpp LIBS rs_utils)
runswift_add_test(NAME core_speech_test LABEL core SOURCES speech_test.cpp LIBS rs_utils)
runswift_add_test(NAME core_blackboard_test LABEL core SOURCES blackboard_test.cpp
                  LIBS rs_section rs_utils)
runswift_add_test(NAME core_watcher_test LABEL core SOURCES watcher_test.cpp LIBS rs_thread)
runswift_add_test(NAME core_clock_test LABEL core SOURCES clock_test.cpp LIBS rs_thread)
runswift_add_test(NAME core_touch_test LABEL core SOURCES null_touch_test.cpp LIBS rs_motion)
runswift_add_test(NAME core_read_file_test LABEL core SOURCES read_file_test.cpp
                  LIBS rs_vision rs_motion rs_utils)
runswift_add_test(NAME core_runswift_test LABEL core SOURCES runswift_process_test.cpp LIBS rs_utils
                  DEFINES "RUNSWIFT_BIN=\"$<TARGET_FILE:runswift>\"")
# Issue 20: debug.crash breaks each module once in the real process; every one must recover.
runswift_add_test(NAME core_crash_recovery_test LABEL core TIMEOUT 300 SOURCES crash_recovery_test.cpp
                  LIBS rs_udp rs_utils
                  DEFINES "RUNSWIFT_BIN=\"$<TARGET_FILE:runswift>\"" "GC_SENDER=\"$<TARGET_FILE:gc_sender>\"")
add_dependencies(core_crash_recovery_test runswift gc_sender)

# runswift under valgrind: no invalid access and no definite leak over a short offline run.
find_program(VALGRIND valgrind)
if(VALGRIND AND NOT RUNSWIFT_SANITIZE)
  add_test(NAME core_runswift_valgrind
           COMMAND ${VALGRIND} --error-exitcode=3 --leak-check=full --errors-for-leak-kinds=definite
                   $<TARGET_FILE:runswift> --config-dir ${CMAKE_CURRENT_SOURCE_DIR}/no-config
                   --touch Null --effector Null --camera none --debug.shutdowntime 2
                   --debug.logpath - --speech.output log)
  set_tests_properties(core_runswift_valgrind PROPERTIES LABELS core TIMEOUT 120)
endif()

# Issue 20: a simulator's start removes the shared-memory blocks of simulators that are gone.
runswift_add_test(NAME core_stale_blocks_test LABEL simulator SOURCES stale_blocks_test.cpp
                  DEFINES "SIMULATOR_BIN=\"$<TARGET_FILE:simulator>\"")
add_dependencies(core_stale_blocks_test simulator)

# Issue 12: the include layering, enforced (tests/core/check_layering.py says the rules), and a
# second test that the check can fail (a temporary tree with one planted violation per rule).
add_test(NAME core_layering
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py ${PROJECT_SOURCE_DIR}
                 --rules robot,motion,types)
add_test(NAME core_layering_selftest
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layering_selftest.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py)
# libagent includes only itself and robot/types/ (its own clock, block/BlockClock.hpp; the NaoQi
# glue's own logger and speaker).
add_test(NAME core_layering_libagent
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py ${PROJECT_SOURCE_DIR}
                 --rules libagent)
set_tests_properties(core_layering core_layering_selftest core_layering_libagent PROPERTIES LABELS core TIMEOUT 60)

# Perception's stage switching (debug.perception.off): the real stages with some left out produce
# the outputs of the others and none of their own.
runswift_add_test(NAME core_perception_stages_test LABEL core SOURCES perception_stages_test.cpp
                  LIBS rs_perception)
