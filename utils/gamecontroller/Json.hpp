// A minimal JSON line writer for the GameController tools: one object per line, keys in the
// order they are added, strings escaped. Enough for the listener's and sender's output.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>

namespace json {

inline std::string quote(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

class Object {
 public:
  Object& raw(std::string_view key, std::string_view rawJson) {
    sep();
    out_ += quote(key);
    out_ += ':';
    out_ += rawJson;
    return *this;
  }
  Object& str(std::string_view key, std::string_view value) { return raw(key, quote(value)); }
  Object& boolean(std::string_view key, bool v) { return raw(key, v ? "true" : "false"); }
  template <typename T, typename = std::enable_if_t<std::is_arithmetic_v<T>>>
  Object& num(std::string_view key, T v) {
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(v)) return raw(key, "null");
      std::ostringstream s;
      s.precision(7);
      s << v;
      return raw(key, s.str());
    } else if constexpr (sizeof(T) == 1) {
      return raw(key, std::to_string(static_cast<int>(v)));
    } else {
      return raw(key, std::to_string(v));
    }
  }
  std::string str() const { return out_ + "}"; }

 private:
  void sep() {
    if (out_.size() > 1) out_ += ',';
  }
  std::string out_ = "{";
};

class Array {
 public:
  Array& raw(std::string_view rawJson) {
    if (out_.size() > 1) out_ += ',';
    out_ += rawJson;
    return *this;
  }
  template <typename T>
  Array& num(T v) {
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(v)) return raw("null");
      std::ostringstream s;
      s.precision(7);
      s << v;
      return raw(s.str());
    } else {
      return raw(std::to_string(static_cast<long long>(v)));
    }
  }
  std::string str() const { return out_ + "]"; }

 private:
  std::string out_ = "[";
};

}  // namespace json
