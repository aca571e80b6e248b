# Off-Nao (utils/offnao, issue 18), ctest LABEL offnao: the plain classes, the app under Xvfb on
# a recording, and the app against a live Off-Nao stream.
if(NOT TARGET offnao_core)
  return()
endif()
runswift_add_test(NAME test_offnao_core LABEL offnao
  SOURCES OffNaoCoreTest.cpp
  LIBS offnao_core
  DEFINES SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The app itself, under Xvfb (with_xvfb.sh: a server on a free display), on a recording and live.
if(NOT TARGET offnao)
  return()
endif()
find_package(Qt5 5.11 QUIET COMPONENTS Gui)
runswift_add_test(NAME test_offnao_gui LABEL offnao TIMEOUT 60
  SOURCES OffNaoGuiTest.cpp
  LIBS offnao_core Qt5::Gui
  DEFINES SOURCE_DIR="${PROJECT_SOURCE_DIR}" OFFNAO_PATH="$<TARGET_FILE:offnao>")
add_dependencies(test_offnao_gui offnao)
runswift_add_test(NAME test_offnao_live LABEL offnao TIMEOUT 60
  SOURCES OffNaoLiveTest.cpp
  LIBS offnao_core rs_offnao Qt5::Gui
  DEFINES SOURCE_DIR="${PROJECT_SOURCE_DIR}" OFFNAO_PATH="$<TARGET_FILE:offnao>")
add_dependencies(test_offnao_live offnao)
# The field view's team-mates, on the recording test_team_replay makes (tests/recording).
runswift_add_test(NAME test_offnao_team LABEL offnao TIMEOUT 60
  SOURCES TeamFieldViewTest.cpp
  LIBS offnao_core Qt5::Gui
  DEFINES SOURCE_DIR="${PROJECT_SOURCE_DIR}" OFFNAO_PATH="$<TARGET_FILE:offnao>"
          TEAM_RECORDING="${CMAKE_BINARY_DIR}/tests/recording/team2.rsrec")
if(TARGET test_offnao_team)
  add_dependencies(test_offnao_team offnao)
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/test_offnao_team_fixture.cmake"
    "if(DEFINED test_offnao_team_TESTS)\n"
    "  set_tests_properties(\${test_offnao_team_TESTS} PROPERTIES FIXTURES_REQUIRED offnao_team_recording)\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${CMAKE_CURRENT_BINARY_DIR}/test_offnao_team_fixture.cmake")
endif()
# Auto Tune end to end against the simulator, in a network namespace of its own (the script says why).
if(TARGET simulator AND TARGET runswift AND TARGET agent)
  add_test(NAME offnao_autotune_in_simulator
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/autotune_in_simulator.sh $<TARGET_FILE:simulator> $<TARGET_FILE:offnao>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(offnao_autotune_in_simulator PROPERTIES LABELS offnao TIMEOUT 200 SKIP_RETURN_CODE 77)
endif()
