# Behaviour (§3.3, chapter 7): the embedded Python interpreter that runs the behaviours/ folder
# once per Perception cycle, reloaded through inotify while Motion keeps executing the last
# command. Its own library so that only what links it pays for libpython.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Embed)
find_package(pybind11 2.10 REQUIRED CONFIG)

# What needs no Python: the options and the folder watcher (the runswift options table and
# tests use them without starting an interpreter).
add_library(rs_behaviour_config STATIC BehaviourConfig.cpp FolderWatcher.cpp)
target_include_directories(rs_behaviour_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(rs_behaviour_config PUBLIC rs_utils Boost::program_options
                      PRIVATE runswift_warnings)

add_library(rs_behaviour STATIC PythonBehaviour.cpp Snapshot.cpp BehaviourStage.cpp)
target_include_directories(rs_behaviour PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(rs_behaviour
  PUBLIC rs_behaviour_config rs_types rs_utils rs_blackboard rs_gamecontroller_codec
  PRIVATE pybind11::embed runswift_warnings)
