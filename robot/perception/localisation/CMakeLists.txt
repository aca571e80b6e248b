# Localisation (chapter 5): the pose Kalman filter and the particle filter, the ball and the
# obstacle filters. Depends only on Eigen, the project's types and vision's detection types.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# What it publishes (LocalisationTypes.hpp): header-only, for the blackboard.
add_library(rs_localisation_types INTERFACE)
target_include_directories(rs_localisation_types INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(rs_localisation_types INTERFACE rs_types)

add_library(rs_localisation STATIC
  LocalisationConfig.cpp
  FieldModel.cpp
  FieldLineMap.cpp
  Observations.cpp
  PoseFilter.cpp
  Fixes.cpp
  ParticleFilter.cpp
  BallFilter.cpp
  ObstacleFilter.cpp
  Localiser.cpp
  LocalisationLog.cpp)
target_include_directories(rs_localisation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(rs_localisation PUBLIC rs_localisation_types rs_types rs_vision Eigen3::Eigen
                      PRIVATE Boost::program_options runswift_warnings)
