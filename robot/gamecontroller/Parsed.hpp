// The result of a parser: the decoded value or the reason the input was rejected. Parsers are
// pure functions over a byte span and never throw on bad input (hostile networks, issue 8).
#pragma once

#include <optional>
#include <stdexcept>
#include <utility>

template <typename T, typename Reason>
class Parsed {
 public:
  Parsed(T value) : value_(std::move(value)) {}  // NOLINT: implicit by design
  Parsed(Reason reason) : reason_(reason) {}     // NOLINT

  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }

  const T& value() const {
    if (!value_) throw std::logic_error("Parsed::value() on a rejected input");
    return *value_;
  }
  const T* operator->() const { return &value(); }
  const T& operator*() const { return value(); }
  // Meaningful only when !ok().
  Reason rejection() const { return reason_; }

 private:
  std::optional<T> value_;
  Reason reason_{};
};
