// What a parser's error says, for the tests that check that bad input is named by file and
// line: the what() of the E that `f` throws, or `none` when it throws nothing; and the check
// that it names each of what it must (the key, the file:line, the bad value). One copy for
// every parser's tests (scenario, game script, URDF, options, configs).
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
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

// Each of `parts` stands in the error text `error` (a failure names the part and shows the text).
inline void expectMentions(const std::string& error, std::initializer_list<std::string> parts) {
  for (const std::string& part : parts)
    EXPECT_NE(error.find(part), std::string::npos) << "'" << part << "' not in: " << error;
}

}  // namespace testsupport
