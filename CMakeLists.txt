# runswift: the rUNSWift 2010 system for the Aldebaran Nao, rebuilt.
# Two binaries (report §3.1): libagent.so (the DCM bridge NaoQi loads) and the
# runswift executable, plus the workstation tools (simulator, Off-Nao, ...).
cmake_minimum_required(VERSION 3.22)
project(runswift VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)   # libagent.so links the core libraries
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ProjectOptions)    # ccache, warnings, sanitizers
include(Dependencies)      # Debian packages only

# Where ../shared (real camera frames, the Nao model) lives; tests read it from here.
set(RUNSWIFT_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH
    "The project's shared data folder (data/bhuman2009, models/nao_v32.urdf)")

enable_testing()
include(RunswiftTest)      # runswift_add_test(): gtest + ctest LABEL per subsystem
include(Subdirectories)    # runswift_add_subdirectories(): tests/ and utils/ pick up their folders

# The robot build (cmake/toolchain-nao-v3.cmake): runswift, libagent.so and their unit tests only.
if(RUNSWIFT_ROBOT)
  include(RobotBuild)
  return()
endif()

add_subdirectory(robot)
add_subdirectory(libagent)
include(BuildInfo)         # the commit in runswift --version and libagent's build info
add_subdirectory(utils)
add_subdirectory(tests)
