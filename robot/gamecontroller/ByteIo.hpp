// Explicit little-endian reading and writing of wire formats (GameController packets, team
// packets, capture files). Every field is assembled byte by byte, so a layout never depends on
// the compiler's struct padding or the host's byte order (issue 8: "no struct memcpy").
// Header-only and free of the rest of runswift so the libFuzzer targets can build it with clang.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <type_traits>
#include <vector>

namespace bytes {

// Reads fields in order from a byte span. A read past the end yields zero and clears ok();
// parsers check the length first, so this is a second line of defence, never the first.
class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> data) : data_(data) {}

  std::size_t position() const { return pos_; }
  std::size_t remaining() const { return data_.size() - pos_; }
  bool ok() const { return ok_; }

  std::uint8_t u8() {
    if (!need(1)) return 0;
    return data_[pos_++];
  }
  std::uint16_t u16() {
    if (!need(2)) return 0;
    const std::uint16_t v = static_cast<std::uint16_t>(data_[pos_] | (data_[pos_ + 1] << 8));
    pos_ += 2;
    return v;
  }
  std::uint32_t u32() {
    if (!need(4)) return 0;
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | data_[pos_ + static_cast<std::size_t>(i)];
    pos_ += 4;
    return v;
  }
  std::int16_t i16() { return static_cast<std::int16_t>(u16()); }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  // IEEE 754 binary32, little-endian: the representation every SPL platform uses on the wire.
  float f32() { return std::bit_cast<float>(u32()); }
  // The same, into a field: with Writer's u8(v) ... f32(v), one list of a packet's fields
  // (a template on the Reader or the Writer) serves both directions.
  void u8(std::uint8_t& v) { v = u8(); }
  void u16(std::uint16_t& v) { v = u16(); }
  void u32(std::uint32_t& v) { v = u32(); }
  void i16(std::int16_t& v) { v = i16(); }
  void i32(std::int32_t& v) { v = i32(); }
  void f32(float& v) { v = f32(); }

  template <std::size_t N>
  std::array<std::uint8_t, N> raw() {
    std::array<std::uint8_t, N> out{};
    if (!need(N)) return out;
    for (std::size_t i = 0; i < N; ++i) out[i] = data_[pos_ + i];
    pos_ += N;
    return out;
  }
  void skip(std::size_t n) {
    if (need(n)) pos_ += n;
  }

 private:
  bool need(std::size_t n) {
    if (!ok_ || remaining() < n) {
      ok_ = false;
      pos_ = data_.size();
      return false;
    }
    return true;
  }

  std::span<const std::uint8_t> data_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

// Appends fields in order to a byte vector.
class Writer {
 public:
  explicit Writer(std::size_t reserve = 0) { out_.reserve(reserve); }

  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) {
    out_.push_back(static_cast<std::uint8_t>(v & 0xFF));
    out_.push_back(static_cast<std::uint8_t>(v >> 8));
  }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out_.push_back(static_cast<std::uint8_t>((v >> (8 * i)) & 0xFF));
  }
  void i16(std::int16_t v) { u16(static_cast<std::uint16_t>(v)); }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  template <std::size_t N>
  void raw(const std::array<std::uint8_t, N>& a) {
    out_.insert(out_.end(), a.begin(), a.end());
  }
  void zeros(std::size_t n) { out_.insert(out_.end(), n, std::uint8_t{0}); }

  std::size_t size() const { return out_.size(); }
  std::vector<std::uint8_t> take() { return std::move(out_); }

 private:
  std::vector<std::uint8_t> out_;
};

// The start every fixed-size packet here is checked by, in this order: enough bytes for the tag
// and the version, the tag, the version (a u8 or a u32, as V), then exactly `size` bytes. Tag and
// version first, so that a packet of another version is named as such rather than as too long
// or too short (a GameController of another version on the field is the likely cause). R is the
// caller's rejection type (TooShort, WrongVersion and TooLong by those names; `wrongTag` for the
// tag); nullopt when the packet may be read on from `r`.
template <typename R, typename V>
std::optional<R> checkStart(Reader& r, const std::array<std::uint8_t, 4>& tag, R wrongTag, V version,
                            std::size_t size) {
  static_assert(std::is_same_v<V, std::uint8_t> || std::is_same_v<V, std::uint32_t>);
  const std::size_t n = r.remaining();
  if (n < 4 + sizeof(V)) return R::TooShort;
  if (r.raw<4>() != tag) return wrongTag;
  V v{};
  if constexpr (sizeof(V) == 1)
    v = r.u8();
  else
    v = r.u32();
  if (v != version) return R::WrongVersion;
  if (n < size) return R::TooShort;
  if (n > size) return R::TooLong;
  return std::nullopt;
}

// A fixed-size packet: the tag, the version (a u8 or a u32, as V), then what `fields` writes.
template <typename V, typename F>
std::vector<std::uint8_t> writePacket(const std::array<std::uint8_t, 4>& tag, V version, std::size_t size,
                                      F&& fields) {
  static_assert(std::is_same_v<V, std::uint8_t> || std::is_same_v<V, std::uint32_t>);
  Writer w(size);
  w.raw(tag);
  if constexpr (sizeof(V) == 1)
    w.u8(version);
  else
    w.u32(version);
  fields(w);
  return w.take();
}

// A 4-character tag such as "RGme" as the bytes it is on the wire.
constexpr std::array<std::uint8_t, 4> tag(const char (&s)[5]) {
  return {static_cast<std::uint8_t>(s[0]), static_cast<std::uint8_t>(s[1]),
          static_cast<std::uint8_t>(s[2]), static_cast<std::uint8_t>(s[3])};
}

}  // namespace bytes
