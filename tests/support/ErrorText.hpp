// What a parser's error says, for the tests that check that bad input is named by file and
// line: the what() of the E that `f` throws, or `none` when it throws nothing. One copy for
// every parser's tests (scenario, game script, URDF, options).
#pragma once

#include <string>
#include <utility>

namespace testsupport {

template <typename E, typename F>
std::string errorText(F&& f, const std::string& none = "(no error)") {
  try {
    std::forward<F>(f)();
  } catch (const E& e) {
    return e.what();
  }
  return none;
}

}  // namespace testsupport
