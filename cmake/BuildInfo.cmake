# Build info (issue 19): which commit runswift and libagent.so were built from and whether the
# tree had uncommitted changes, so `runswift --version`, libagent's build info and nao_sync can
# say what is on a robot. Read at every build, not only at configure time: the custom target
# rewrites generated/BuildCommit.hpp only when the answer changes (configure_file), so an
# unchanged tree recompiles nothing.
set(RUNSWIFT_BUILD_INFO_DIR ${CMAKE_BINARY_DIR}/generated)
add_custom_target(rs_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${RUNSWIFT_BUILD_INFO_DIR}/BuildCommit.hpp
          -DTEMPLATE=${PROJECT_SOURCE_DIR}/cmake/BuildCommit.hpp.in
          -P ${PROJECT_SOURCE_DIR}/cmake/BuildCommit.cmake
  BYPRODUCTS ${RUNSWIFT_BUILD_INFO_DIR}/BuildCommit.hpp
  COMMENT "Build info: git commit"
  VERBATIM)

add_library(rs_build_info INTERFACE)
target_include_directories(rs_build_info INTERFACE ${RUNSWIFT_BUILD_INFO_DIR})
add_dependencies(rs_build_info rs_build_commit)

# The two binaries that go onto the robot say it (robot/main.cpp, libagent/core/AgentEntry.cpp
# through AgentBuildInfo.hpp).
foreach(t runswift agent)
  target_link_libraries(${t} PRIVATE rs_build_info)
  add_dependencies(${t} rs_build_commit)
endforeach()
