# The simulator (issue 4): a MuJoCo world of 1-6 Naos on a 2010 SPL field, their sensors at
# 100 Hz and their cameras rendered offscreen (OSMesa), as a library for the later DCM glue
# plus the standalone demo and benchmark programs.
find_package(mujoco REQUIRED)       # Debian's libmujoco-dev; its target is mujoco::mujoco
find_library(OSMESA_LIB OSMesa REQUIRED)   # libosmesa6-dev: offscreen GL without a display
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_package(PNG REQUIRED)         # libpng-dev: frame dumps for people to look at

# The one URDF reader (Urdf.hpp): no MuJoCo, so the kinematics tests (and the robot build) link it.
add_library(sim_urdf STATIC Urdf.cpp)
target_include_directories(sim_urdf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sim_urdf PUBLIC rs_types PRIVATE Boost::boost runswift_warnings)

add_library(sim_world STATIC
  SimConfig.cpp FieldXml.cpp VenueXml.cpp RobotXml.cpp WorldXml.cpp MotorModel.cpp FootSensors.cpp
  GroundTruth.cpp YuvFrame.cpp CameraRenderer.cpp SonarRays.cpp SimWorld.cpp WorldSetup.cpp Png.cpp)
target_include_directories(sim_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(sim_world SYSTEM PRIVATE ${OSMESA_INCLUDE_DIR})
target_compile_definitions(sim_world PRIVATE
  RUNSWIFT_SHARED_DIR_DEFAULT="${RUNSWIFT_SHARED_DIR}"
  RUNSWIFT_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}")
target_link_libraries(sim_world PUBLIC sim_urdf rs_types rs_utils mujoco::mujoco Boost::program_options
                      PRIVATE ${OSMESA_LIB} PNG::PNG runswift_warnings)

# The standalone demo: robots holding STAND, optional cameras, PNG and ground-truth dumps.
add_executable(simworld simworld_main.cpp)
target_link_libraries(simworld PRIVATE sim_world Boost::program_options runswift_warnings)

# The benchmark: simulated seconds per wall second, with and without cameras.
add_executable(simworld_bench simworld_bench.cpp)
target_link_libraries(simworld_bench PRIVATE sim_world Boost::program_options runswift_warnings)

# The DCM glue and the scenario runner: libagent.so (dlopen, via utils/dcmhost) over the world,
# the runswift processes, the cameras' shared memory (layout in SimCamera.hpp, the reader).
# Matches (issue 15): the referee and the GameController in the loop.
find_package(nlohmann_json 3 REQUIRED)
add_library(sim_dcm STATIC SimDcm.cpp Scenario.cpp RunswiftProcess.cpp CameraFeed.cpp Simulation.cpp
            Referee.cpp Match.cpp PerfectVision.cpp)
target_include_directories(sim_dcm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sim_dcm PUBLIC sim_world dcmhost_lib rs_gc_tools rs_udp rs_teampacket
                      PRIVATE nlohmann_json::nlohmann_json runswift_warnings)

# A program that starts this build's libagent.so and runswift (the simulator and its benchmarks):
# their paths and the source tree compiled in, and both built first.
function(sim_binaries target)
  target_compile_definitions(${target} PRIVATE SIM_DEFAULT_AGENT="$<TARGET_FILE:agent>"
                             SIM_DEFAULT_RUNSWIFT="$<TARGET_FILE:runswift>" SIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${target} agent runswift)
endfunction()

add_executable(simulator simulator_main.cpp)
target_link_libraries(simulator PRIVATE sim_dcm Boost::program_options runswift_warnings)
sim_binaries(simulator)

# The whole-loop benchmark: simulated seconds per wall second with libagent.so and runswift.
add_executable(simulator_loop_bench simulator_loop_bench.cpp)
target_link_libraries(simulator_loop_bench PRIVATE sim_dcm Boost::program_options runswift_warnings)
sim_binaries(simulator_loop_bench)

# Perfect perception's calibration (issue 15): the rendered pipeline (runswift's kinematics and
# vision on the simulator's frames) against ground truth; prints the fitted noise and dropout.
add_executable(vision_calibrate vision_calibrate.cpp)
target_link_libraries(vision_calibrate PRIVATE sim_dcm rs_vision rs_kinematics Boost::program_options runswift_warnings)
target_compile_definitions(vision_calibrate PRIVATE SIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The match benchmark (issue 15): a 3 v 3 match's simulated seconds per wall second with one
# rendered camera per robot and with perfect perception.
add_executable(match_bench match_bench.cpp)
target_link_libraries(match_bench PRIVATE sim_dcm Boost::program_options runswift_warnings)
sim_binaries(match_bench)
