# Behaviour tests (ctest -L behaviour): the pytest suite of behaviours/ (pure Python, a fake
# world), the embedded runtime in-process (options, inotify, the one-interpreter guard, reload,
# the safe command) and, with the real runswift, a behaviour file edited while it runs.
add_test(NAME behaviour_pytest COMMAND /usr/bin/python3 -m pytest -q
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/behaviours)
# pytest's exit 5 is "no tests collected": reported as skipped, not passed.
set_tests_properties(behaviour_pytest PROPERTIES LABELS behaviour SKIP_RETURN_CODE 5 TIMEOUT 300)

runswift_add_test(NAME behaviour_test LABEL behaviour SOURCES BehaviourTest.cpp
                  LIBS rs_behaviour Boost::program_options
                  DEFINES "BEHAVIOURS_DIR=\"${PROJECT_SOURCE_DIR}/behaviours\"")

if(TARGET runswift)
  runswift_add_test(NAME behaviour_reload_test LABEL behaviour TIMEOUT 180 SOURCES ReloadTest.cpp
                    LIBS rs_utils
                    DEFINES "RUNSWIFT_BIN=\"$<TARGET_FILE:runswift>\""
                            "BEHAVIOURS_DIR=\"${PROJECT_SOURCE_DIR}/behaviours\"")
endif()

# Python's time per tick with the real behaviours (prints the figures; not a test).
add_executable(behaviour_bench behaviour_bench.cpp)
target_link_libraries(behaviour_bench PRIVATE rs_behaviour rs_utils runswift_warnings)
target_compile_definitions(behaviour_bench PRIVATE "BEHAVIOURS_DIR=\"${PROJECT_SOURCE_DIR}/behaviours\"")
