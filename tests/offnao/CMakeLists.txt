# Off-Nao (utils/offnao, issue 18), ctest LABEL offnao: the plain classes, the app under Xvfb on
# a recording, and the app against a live Off-Nao stream.
if(NOT TARGET offnao_core)
  return()
endif()
runswift_add_test(NAME test_offnao_core LABEL offnao
  SOURCES OffNaoCoreTest.cpp
  LIBS offnao_core
  DEFINES SOURCE_DIR="${PROJECT_SOURCE_DIR}")
