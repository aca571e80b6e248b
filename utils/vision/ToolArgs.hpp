// Command lines of the vision tools: "--key value" pairs from a fixed set of keys, and bare
// "--flag"s. Anything else is refused with a message naming the argument, so a mistyped option
// is never silently ignored.
#pragma once

#include <algorithm>
#include <initializer_list>
#include <map>
#include <set>
#include <string>

namespace vision::tools {

struct ToolArgs {
  std::map<std::string, std::string> values;  // "--key" -> value
  std::set<std::string> flags;                // the "--flag"s given

  bool has(const std::string& key) const { return values.count(key) != 0; }
  bool flag(const std::string& f) const { return flags.count(f) != 0; }
};

// False (with `error` saying why) for an unknown argument or a key without its value.
inline bool parseToolArgs(int argc, char** argv, std::initializer_list<const char*> keys,
                          std::initializer_list<const char*> flagNames, ToolArgs& out, std::string& error) {
  const auto in = [](std::initializer_list<const char*> set, const std::string& s) {
    return std::any_of(set.begin(), set.end(), [&](const char* k) { return s == k; });
  };
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (in(flagNames, k)) {
      out.flags.insert(k);
    } else if (in(keys, k)) {
      if (i + 1 >= argc) {
        error = k + " needs a value";
        return false;
      }
      out.values[k] = argv[++i];
    } else {
      error = "unknown option " + k;
      return false;
    }
  }
  return true;
}

}  // namespace vision::tools
