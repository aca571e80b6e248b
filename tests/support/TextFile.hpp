// The whole of a text file the test or the program under test wrote (a log, a program's output,
// a saved config), as a string; "" if it does not exist (yet). One copy for the tests that each
// had their own slurp().
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace testsupport {

inline std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace testsupport
