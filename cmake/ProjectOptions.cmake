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
