# runswift_add_test(NAME <name> LABEL <subsystem> SOURCES ... LIBS ... [DEFINES ...] [TIMEOUT s])
# One GoogleTest executable, registered with ctest under a LABEL that names its
# subsystem, so `ctest -L vision` runs one area alone.
include(GoogleTest)
function(runswift_add_test)
  cmake_parse_arguments(T "" "NAME;LABEL;TIMEOUT" "SOURCES;LIBS;DEFINES" ${ARGN})
  if(NOT T_LABEL)
    message(FATAL_ERROR "runswift_add_test(${T_NAME}): every test needs a LABEL")
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main
                        runswift_warnings)
  # Build-time facts a test needs (paths of other targets) go in as compile definitions.
  target_compile_definitions(${T_NAME} PRIVATE ${T_DEFINES})
  gtest_discover_tests(${T_NAME}
    PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT}
               ENVIRONMENT "RUNSWIFT_SHARED_DIR=${RUNSWIFT_SHARED_DIR}"
    DISCOVERY_TIMEOUT 30)
  # The sanitizer options (ProjectOptions.cmake) join the environment. gtest_discover_tests
  # splits a list-valued PROPERTIES entry into separate arguments (CMake 3.25), so a second
  # variable cannot go in above: this file, which ctest reads after the discovered tests (their
  # names are in <target>_TESTS), sets the whole list on them.
  if(RUNSWIFT_SANITIZER_ENV)
    set(env "RUNSWIFT_SHARED_DIR=${RUNSWIFT_SHARED_DIR}" ${RUNSWIFT_SANITIZER_ENV})
    set(file "${CMAKE_CURRENT_BINARY_DIR}/${T_NAME}_sanitizer_env.cmake")
    file(WRITE "${file}"
      "if(DEFINED ${T_NAME}_TESTS)\n"
      "  set_tests_properties(\${${T_NAME}_TESTS} PROPERTIES ENVIRONMENT [==[${env}]==])\n"
      "endif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${file}")
  endif()
endfunction()

# runswift_sanitizer_environment(<test>... [PTRACED])
# The sanitizer options for tests made with add_test() (runswift_add_test() sets them itself).
# PTRACED: the test runs its processes under strace or gdb, where LeakSanitizer cannot work (it
# stops the threads with ptrace itself and dies with "LeakSanitizer has encountered a fatal
# error"), so the leak check is off there; ASan's other checks stay on, and the other tests
# check the same binaries for leaks.
function(runswift_sanitizer_environment)
  cmake_parse_arguments(S "PTRACED" "" "" ${ARGN})
  if(RUNSWIFT_SANITIZER_ENV)
    set(env ${RUNSWIFT_SANITIZER_ENV})
    if(S_PTRACED AND RUNSWIFT_SANITIZE STREQUAL "address")
      list(APPEND env "ASAN_OPTIONS=detect_leaks=0")
    endif()
    set_property(TEST ${S_UNPARSED_ARGUMENTS} APPEND PROPERTY ENVIRONMENT ${env})
  endif()
endfunction()
