# Build options shared by every target of the project.

option(RUNSWIFT_WERROR "Treat warnings as errors in the project's own code" ON)
set(RUNSWIFT_SANITIZE "" CACHE STRING
    "Sanitizers: empty, 'address' (ASan+UBSan) or 'thread' (TSan)")
set_property(CACHE RUNSWIFT_SANITIZE PROPERTY STRINGS "" address thread)

# ccache when present: rebuilds after a branch switch or a fresh build dir are cheap.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# An interface target that every project target links: warnings (and -Werror) apply
# to our code only, never to the third-party headers we include as SYSTEM.
add_library(runswift_warnings INTERFACE)
target_compile_options(runswift_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Wunused
  -Woverloaded-virtual -Wformat=2 -Wimplicit-fallthrough
  $<$<BOOL:${RUNSWIFT_WERROR}>:-Werror>)

if(RUNSWIFT_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(RUNSWIFT_SANITIZE STREQUAL "thread")
  # GCC warns (-Wtsan) wherever a fence is used: TSan does not model fences. Ours order data
  # shared between processes (the libagent block, SimCamera's frames), which TSan cannot see
  # anyway, and asio's; the threads of one process meet through Sections (mutexes) only.
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -Wno-tsan)
  add_link_options(-fsanitize=thread)
elseif(NOT RUNSWIFT_SANITIZE STREQUAL "")
  message(FATAL_ERROR "RUNSWIFT_SANITIZE must be empty, 'address' or 'thread', not '${RUNSWIFT_SANITIZE}'")
endif()

# The sanitizer runtime options every test runs with (and every process a test starts: the
# simulator, runswift, libagent's host inherit the environment): the suppression files of
# tests/sanitizers/, for third-party code only, each entry with its reason. Absolute paths, so a
# child started in another directory finds them. runswift_add_test() puts them in each test's
# ENVIRONMENT (a plain `ctest` in the build dir gets them) and bin/test exports them from
# sanitizer-env.sh for the tests not made by runswift_add_test().
set(RUNSWIFT_SANITIZER_ENV "")
if(RUNSWIFT_SANITIZE STREQUAL "address")
  set(RUNSWIFT_SANITIZER_ENV
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp:print_suppressions=0"
    "UBSAN_OPTIONS=print_stacktrace=1")
elseif(RUNSWIFT_SANITIZE STREQUAL "thread")
  set(RUNSWIFT_SANITIZER_ENV
    "TSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/tsan.supp:print_suppressions=0:second_deadlock_stack=1")
endif()
set(_env_sh "# Written by cmake/ProjectOptions.cmake: the sanitizer options of this build (bin/test sources it).\n")
foreach(_e IN LISTS RUNSWIFT_SANITIZER_ENV)
  string(REGEX MATCH "^[A-Z_]+" _k "${_e}")
  string(LENGTH "${_k}=" _n)
  string(SUBSTRING "${_e}" ${_n} -1 _v)
  string(APPEND _env_sh "export ${_k}='${_v}'\n")
endforeach()
file(WRITE ${CMAKE_BINARY_DIR}/sanitizer-env.sh "${_env_sh}")
