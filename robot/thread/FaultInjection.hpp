// debug.crash: which module to break, how and when (see FaultInjection below).
#pragma once

#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <map>
#include <stdexcept>
#include <string>

// debug.crash (issue 20): a fault injected into one module after it has ticked N times, so
// that recovery is tested in ctest, not by hand. Once per process (the rebuilt module is left
// alone, so the test sees whether it recovers). Exception: tick N throws. Signal: a SIGSEGV is
// delivered to the thread by a timer a few milliseconds into tick N, i.e. wherever the module
// is at that moment (a network module: inside Boost.Asio's wait), as a real crash would land;
// if the tick ended first, the next tick gets one.
struct FaultInjection {
  enum class Kind { None, Signal, Exception };
  Kind kind = Kind::None;
  std::uint64_t afterTicks = 0;
};

// "MODULE:KIND[:N][,MODULE:KIND[:N]...]", KIND signal or exception, N ticks (default 10), e.g.
// "gamecontroller:signal:20". Throws std::invalid_argument saying what is wrong; `modules` are
// the names that may be given.
inline std::map<std::string, FaultInjection> parseFaultInjections(const std::string& text,
                                                                  std::initializer_list<const char*> modules) {
  std::map<std::string, FaultInjection> out;
  std::size_t from = 0;
  while (from <= text.size() && !text.empty()) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    const std::string item = text.substr(from, comma - from);
    from = comma + 1;
    const std::size_t c1 = item.find(':');
    const std::size_t c2 = c1 == std::string::npos ? c1 : item.find(':', c1 + 1);
    const std::string module = item.substr(0, c1);
    const std::string kind = c1 == std::string::npos ? "" : item.substr(c1 + 1, c2 == std::string::npos ? c2 : c2 - c1 - 1);
    bool known = false;
    std::string list;
    for (const char* m : modules) {
      known |= module == m;
      list += std::string(list.empty() ? "" : ", ") + m;
    }
    if (!known) throw std::invalid_argument("'" + item + "': the module must be one of " + list);
    FaultInjection f;
    if (kind == "signal")
      f.kind = FaultInjection::Kind::Signal;
    else if (kind == "exception")
      f.kind = FaultInjection::Kind::Exception;
    else
      throw std::invalid_argument("'" + item + "': want MODULE:signal or MODULE:exception, then :N ticks");
    f.afterTicks = 10;
    if (c2 != std::string::npos) {
      const std::string n = item.substr(c2 + 1);
      std::size_t used = 0;
      unsigned long long v = 0;
      try {
        v = std::stoull(n, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (n.empty() || used != n.size() || n[0] == '-')
        throw std::invalid_argument("'" + item + "': '" + n + "' is not a number of ticks");
      f.afterTicks = v;
    }
    if (out.count(module)) throw std::invalid_argument("'" + item + "': " + module + " is given twice");
    out[module] = f;
  }
  return out;
}
