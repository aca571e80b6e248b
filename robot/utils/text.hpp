// Small text helpers shared by the project's own file parsers (options INI, scenarios, ...).
#pragma once

#include <string>

namespace text {

// `s` without leading and trailing blanks (space, tab, CR: files written on Windows too).
inline std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

}  // namespace text
