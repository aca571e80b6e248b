# The robot build (cmake/toolchain-nao-v3.cmake sets RUNSWIFT_ROBOT): what goes onto a Nao V3,
# runswift and libagent.so, and the unit tests of the subsystems they are made of, built for the
# Geode (32-bit x86, no SSE2) and run on this machine. Included by the top CMakeLists.txt in place
# of its usual folders; bin/setup --robot configures it in build-robot/.
#
# Left out, because Debian cannot co-install their i386 development packages with the amd64
# ones the workstation build uses: OpenCV (libopencv-dev has no Multi-Arch, so utils/vision's
# tools, utils/kinematics' overlays and utils/localisation's evaluator), and on purpose the
# simulator (MuJoCo, OSMesa: workstation only). A test that links or runs one of those is skipped
# here, by name, with the target it lacks: the list is printed at configure time and written to
# robot-skipped-tests.txt in the build folder.
message(STATUS "Robot build for the ${RUNSWIFT_ROBOT} (${CMAKE_CXX_FLAGS})")

add_subdirectory(robot)
add_subdirectory(libagent)
include(BuildInfo)         # the commit in runswift --version and libagent's build info
# Workstation tools the unit tests start (the DCM host, the GameController sender and listener);
# none needs OpenCV.
add_subdirectory(utils/dcmhost)
add_subdirectory(utils/gamecontroller)
# From utils/kinematics only what needs no OpenCV: the B-Human log reader the real-data test
# links and the `kinematics` command line its CLI test runs (the same sources as there).
set(_kin ${PROJECT_SOURCE_DIR}/utils/kinematics)
add_library(rs_kinematics_bhuman STATIC ${_kin}/BHumanLog.cpp)
target_include_directories(rs_kinematics_bhuman PUBLIC ${_kin})
target_link_libraries(rs_kinematics_bhuman PUBLIC rs_kinematics PRIVATE Boost::boost runswift_warnings)
# The one URDF reader (no MuJoCo), which the kinematics model test links: the simulator's source.
add_library(sim_urdf STATIC ${PROJECT_SOURCE_DIR}/utils/simulator/Urdf.cpp)
target_include_directories(sim_urdf PUBLIC ${PROJECT_SOURCE_DIR}/utils/simulator)
target_link_libraries(sim_urdf PUBLIC rs_types PRIVATE Boost::boost runswift_warnings)
add_executable(kinematics ${_kin}/kinematics_cli.cpp)
target_link_libraries(kinematics PRIVATE rs_kinematics Boost::program_options runswift_warnings)

# --- The tests, less those that need a target this build has not --------------------------
# The test folders are the workstation's own CMakeLists.txt. Their commands are wrapped here (a
# redefined command keeps the original as _name) so a test naming a missing target, in its LIBS,
# its DEFINES' $<TARGET_FILE:...> or its COMMAND, is recorded and skipped instead of failing the
# configure.
set_property(GLOBAL PROPERTY RUNSWIFT_ROBOT_SKIPPED "")

function(_robot_missing_targets out)
  set(missing "")
  foreach(a IN LISTS ARGN)
    string(REGEX MATCHALL "TARGET_FILE:[A-Za-z0-9_]+" refs "${a}")
    foreach(r IN LISTS refs)
      string(SUBSTRING "${r}" 12 -1 t)
      if(NOT TARGET ${t})
        list(APPEND missing ${t})
      endif()
    endforeach()
  endforeach()
  set(${out} ${missing} PARENT_SCOPE)
endfunction()

function(_robot_skip name missing)
  list(REMOVE_DUPLICATES missing)
  string(REPLACE ";" ", " missing "${missing}")
  set_property(GLOBAL APPEND PROPERTY RUNSWIFT_ROBOT_SKIPPED "${name}")
  set_property(GLOBAL APPEND PROPERTY RUNSWIFT_ROBOT_SKIPPED_WHY "${name}: needs ${missing}")
endfunction()

function(_robot_skipped name out)
  get_property(skipped GLOBAL PROPERTY RUNSWIFT_ROBOT_SKIPPED)
  if(name IN_LIST skipped)
    set(${out} TRUE PARENT_SCOPE)
  else()
    set(${out} FALSE PARENT_SCOPE)
  endif()
endfunction()

function(runswift_add_test)
  cmake_parse_arguments(T "" "NAME;LABEL;TIMEOUT" "SOURCES;LIBS;DEFINES" ${ARGN})
  _robot_missing_targets(missing ${T_DEFINES})
  foreach(lib IN LISTS T_LIBS)
    if(NOT TARGET ${lib} AND NOT IS_ABSOLUTE "${lib}")
      list(APPEND missing ${lib})
    endif()
  endforeach()
  if(missing)
    _robot_skip(${T_NAME} "${missing}")
    return()
  endif()
  _runswift_add_test(${ARGV})
endfunction()

# Under QEMU (binfmt_misc, see below) valgrind cannot run an i386 program: its x86 tool is
# itself an i386 program that QEMU, not the kernel, would run.
set(RUNSWIFT_ROBOT_EMULATED FALSE)
if(EXISTS /proc/sys/fs/binfmt_misc/qemu-i386)
  set(RUNSWIFT_ROBOT_EMULATED TRUE)
endif()

function(add_test)
  cmake_parse_arguments(T "" "NAME" "COMMAND" ${ARGN})
  list(GET T_COMMAND 0 program)
  if(RUNSWIFT_ROBOT_EMULATED AND program MATCHES "valgrind$")
    _robot_skip(${T_NAME} "valgrind on a kernel that runs i386 programs itself (here they run under QEMU)")
    return()
  endif()
  _robot_missing_targets(missing ${T_COMMAND})
  if(missing)
    _robot_skip(${T_NAME} "${missing}")
    return()
  endif()
  _add_test(${ARGV})
endfunction()

# A test kept above that later names a missing target is a mistake in its folder's
# CMakeLists.txt for this build: say which and where, rather than fail in the generator.
function(_robot_check_late target)
  _robot_missing_targets(missing ${ARGN})
  if(missing)
    message(FATAL_ERROR "${CMAKE_CURRENT_LIST_FILE}: '${target}' needs ${missing}, which the "
      "robot build has not (cmake/RobotBuild.cmake): name it in runswift_add_test's LIBS or "
      "DEFINES so that the robot build can skip the test")
  endif()
endfunction()

function(add_dependencies target)
  _robot_skipped(${target} skip)
  if(skip)
    return()
  endif()
  foreach(d IN LISTS ARGN)
    if(NOT TARGET ${d})
      _robot_check_late(${target} "$<TARGET_FILE:${d}>")
    endif()
  endforeach()
  _add_dependencies(${ARGV})
endfunction()

function(target_compile_definitions target)
  _robot_skipped(${target} skip)
  if(skip)
    return()
  endif()
  _robot_check_late(${target} ${ARGN})
  _target_compile_definitions(${ARGV})
endfunction()

function(set_tests_properties)
  set(tests "")
  foreach(a IN LISTS ARGN)
    if(a STREQUAL "PROPERTIES")
      break()
    endif()
    list(APPEND tests ${a})
  endforeach()
  foreach(t IN LISTS tests)
    _robot_skipped(${t} skip)
    if(skip)
      return()
    endif()
  endforeach()
  _set_tests_properties(${ARGV})
endfunction()

# Where this machine's kernel cannot run i386 programs itself (ia32 emulation off: "Exec format
# error"), bin/setup --robot has binfmt_misc run them with QEMU's user-mode emulator. Its CPU is
# then a Pentium II with 3DNow!, no SSE at all, like the Geode LX: an SSE or SSE2 instruction
# anywhere, in our code or a library's, stops the test with SIGILL. ctest sets it for the tests
# and the processes they start (a QEMU_CPU in ctest's own environment wins); a kernel that runs
# i386 natively ignores it.
set(_env ${CMAKE_BINARY_DIR}/robot-test-env.cmake)
file(WRITE ${_env} "# Written by cmake/RobotBuild.cmake: the emulated CPU of the robot tests.\n"
  "if(NOT DEFINED ENV{QEMU_CPU})\n  set(ENV{QEMU_CPU} \"pentium2,+3dnow,+3dnowext\")\nendif()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${_env})

# The unit tests of the subsystems on the robot (issue 19), and deploy's own checks of this
# build (no SSE2 in the binaries).
foreach(dir core libagent kinematics vision motion network deploy)
  if(EXISTS ${PROJECT_SOURCE_DIR}/tests/${dir}/CMakeLists.txt)
    add_subdirectory(tests/${dir})
  endif()
endforeach()

get_property(_why GLOBAL PROPERTY RUNSWIFT_ROBOT_SKIPPED_WHY)
string(REPLACE ";" "\n" _why "${_why}")
file(WRITE ${CMAKE_BINARY_DIR}/robot-skipped-tests.txt "${_why}\n")
message(STATUS "Robot build: tests not built here:\n${_why}")
