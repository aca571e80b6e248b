// A text file's loader in one line: read it safely (ReadFile.hpp's rules) and parse it, a refused
// file reported as the parser's own error type, so a loader's caller catches one type. For the
// scenario, game-script and URDF loaders (each had the same try/catch).
#pragma once

#include <cstdint>
#include <string>
#include <utility>

#include "utils/ReadFile.hpp"

namespace rsfile {

// parse(text, path) on the file's text; a FileError (what the file is for, the path, the reason)
// is thrown again as E.
template <typename E, typename Parse>
auto loadAs(const std::string& path, std::uintmax_t maxBytes, const char* what, Parse&& parse) {
  std::string text;
  try {
    text = readFile(path, maxBytes, what);
  } catch (const FileError& e) {
    throw E(e.what());
  }
  return std::forward<Parse>(parse)(text, path);
}

}  // namespace rsfile
