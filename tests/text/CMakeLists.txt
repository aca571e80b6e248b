# The shared text helpers of robot/utils (ctest -L text): the one line tokenizer the INI,
# .pos, scenario and game-script parsers use (issue 12).
runswift_add_test(NAME text_test LABEL text
  SOURCES LineTokenizerTest.cpp
  LIBS rs_types)
