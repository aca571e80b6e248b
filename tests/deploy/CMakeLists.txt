# Deploy (issue 19, ctest -L deploy): the robot build's binaries, nao_sync against a stand-in
# robot (a local sshd), and the chest-button start in the simulator.

if(RUNSWIFT_ROBOT)
  # The robot build (cmake/RobotBuild.cmake): no SSE or SSE2 in what goes onto the Geode.
  add_test(NAME deploy_no_sse2
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/no_sse2.sh $<TARGET_FILE:runswift> $<TARGET_FILE:agent>)
  # ... and the check finds SSE2 where there is some.
  add_executable(deploy_sse2_probe sse2_probe.cpp)
  target_compile_options(deploy_sse2_probe PRIVATE -msse2)
  add_test(NAME deploy_no_sse2_finds_sse2
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/no_sse2.sh $<TARGET_FILE:deploy_sse2_probe>)
  set_tests_properties(deploy_no_sse2_finds_sse2 PROPERTIES WILL_FAIL TRUE)
  set_tests_properties(deploy_no_sse2 deploy_no_sse2_finds_sse2 PROPERTIES LABELS deploy TIMEOUT 120)
  return()
endif()

# nao_sync against a stand-in robot: Debian's sshd on a loopback port (deploy_test.sh). Each
# case starts its own sshd, so they may run side by side. Skipped (77) only without sshd.
foreach(case push reload image restart refuse)
  add_test(NAME deploy_nao_sync_${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deploy_test.sh ${case} ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  set_tests_properties(deploy_nao_sync_${case} PROPERTIES LABELS deploy TIMEOUT 180 SKIP_RETURN_CODE 77)
  runswift_sanitizer_environment(deploy_nao_sync_${case})
endforeach()

# The chest-button start in the simulator (runswift = button, chest_start.scn): three clicks,
# libagent's SystemCommandRunner, image/home/nao/bin/start-runswift, runswift in control.
add_test(NAME deploy_chest_start
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/chest_start.sh $<TARGET_FILE:simulator> ${PROJECT_SOURCE_DIR})
set_tests_properties(deploy_chest_start PROPERTIES LABELS deploy TIMEOUT 120)
runswift_sanitizer_environment(deploy_chest_start)
