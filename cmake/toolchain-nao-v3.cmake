# The Nao V3's CPU (report §3.1.2: "uniprocessor, such as the AMD Geode found in the Nao"):
# a 500 MHz AMD Geode LX, 32-bit x86 with MMX and 3DNow! but no SSE2 (and no SSE for floats).
# Debian's own compilers build for it with -m32 -march=geode (gcc-multilib, g++-multilib); the
# libraries are Debian's i386 multiarch packages (Boost program_options, flite, Python 3, GTest),
# which bin/setup --robot installs. OpenCV and MuJoCo are workstation tools' and not needed.
#
#   bin/setup --robot          # installs the i386 packages, configures and builds build-robot/
#   cmake -S . -B build-robot -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/toolchain-nao-v3.cmake
#
# Not a cross build for CMake (CMAKE_SYSTEM_NAME is not set): i386 binaries run on an amd64
# kernel, so the unit tests built here run here, and gtest_discover_tests lists them natively.
set(CMAKE_C_COMPILER gcc)
set(CMAKE_CXX_COMPILER g++)
set(CMAKE_SYSTEM_PROCESSOR i686)

# -march=geode: the Geode's instruction set (i686 + MMX + 3DNow!), no SSE or SSE2, so __SSE2__ is
# not defined and vision compiles its portable paths (Saliency.cpp, FieldEdge.cpp); floats use
# the x87 FPU. -mtune=geode schedules for it.
set(_nao_flags "-m32 -march=geode -mtune=geode")
set(CMAKE_C_FLAGS_INIT "${_nao_flags}")
set(CMAKE_CXX_FLAGS_INIT "${_nao_flags}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-m32")
set(CMAKE_SHARED_LINKER_FLAGS_INIT "-m32")
set(CMAKE_MODULE_LINKER_FLAGS_INIT "-m32")

# Libraries, headers and CMake packages from Debian's i386 multiarch folders only: never the
# amd64 ones in /usr/lib/x86_64-linux-gnu.
set(CMAKE_LIBRARY_ARCHITECTURE i386-linux-gnu)
set(CMAKE_IGNORE_PATH /usr/lib/x86_64-linux-gnu /lib/x86_64-linux-gnu
    /usr/lib/x86_64-linux-gnu/cmake /usr/include/x86_64-linux-gnu)

# Python 3 for the embedded behaviours (§3.3): the i386 libpython (libpython3-dev:i386). The
# amd64 interpreter would report its own library, so the embed parts are named here.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "")
set(Python3_INCLUDE_DIR /usr/include/python3.11 CACHE PATH "")
set(Python3_LIBRARY /usr/lib/i386-linux-gnu/libpython3.11.so CACHE FILEPATH "")

# What the project's CMakeLists.txt checks to build the robot's targets only (cmake/RobotBuild.cmake).
set(RUNSWIFT_ROBOT nao-v3 CACHE STRING "Robot build: the robot's targets only (cmake/RobotBuild.cmake)")
