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
