#include "transmitter/OffNaoProtocol.hpp"

#include <cstring>

#include "recording/RecordingFormat.hpp"

namespace offnao {

using json = nlohmann::json;

std::string_view partName(Part p) {
  switch (p) {
    case kFrames: return "frames";
    case kSensors: return "sensors";
    case kPerception: return "perception";
  }
  return "?";
}

std::string_view name(Rejection r) {
  static constexpr std::array<std::string_view, kRejectionCount> names = {
      "too long", "bad CBOR", "no type", "unknown type", "bad field", "unknown part", "not allowed",
      "too many clients", "bad secret", "game on", "unknown command", "unsupported", "command failed"};
  const auto i = static_cast<std::size_t>(r);
  return i < names.size() ? names[i] : "?";
}

namespace {
Parsed refuse(Rejection r, std::string detail) {
  Parsed p;
  p.rejection = r;
  p.detail = std::move(detail);
  return p;
}
Parsed accept(Message m) {
  Parsed p;
  p.ok = true;
  p.message = std::move(m);
  return p;
}
}  // namespace

Parsed parseClientMessage(const std::uint8_t* data, std::size_t n) {
  if (n > kMaxClientMessage) return refuse(Rejection::TooLong, std::to_string(n) + " bytes");
  // Checked without recursion first: nlohmann's reader recurses per nesting level.
  if (!recording::cborShapeOk(data, n, 8)) return refuse(Rejection::BadCbor, "not well-formed CBOR (or nested deeper than 8)");
  const json j = json::from_cbor(data, data + n, true, false);
  if (j.is_discarded() || !j.is_object()) return refuse(Rejection::BadCbor, "not a CBOR map");
  const auto type = j.find("type");
  if (type == j.end() || !type->is_string()) return refuse(Rejection::NoType, "no \"type\" string");
  const std::string& t = type->get_ref<const std::string&>();
  if (t == "ping") return accept(Ping{});
  if (t == "subscribe") {
    Subscribe s;
    const auto parts = j.find("parts");
    if (parts != j.end()) {
      if (!parts->is_array()) return refuse(Rejection::BadField, "parts is not an array");
      for (const json& p : *parts) {
        if (!p.is_string()) return refuse(Rejection::BadField, "a part is not a string");
        const std::string& name = p.get_ref<const std::string&>();
        bool known = false;
        for (Part k : {kFrames, kSensors, kPerception})
          if (name == partName(k)) {
            s.parts |= k;
            known = true;
          }
        if (!known) return refuse(Rejection::UnknownPart, "no part \"" + name.substr(0, 32) + "\"");
      }
    }
    const auto rate = j.find("rateHz");
    if (rate != j.end()) {
      if (!rate->is_number()) return refuse(Rejection::BadField, "rateHz is not a number");
      s.rateHz = rate->get<double>();
      if (!(s.rateHz >= 0 && s.rateHz <= 30)) return refuse(Rejection::BadField, "rateHz outside 0..30");
    }
    return accept(s);
  }
  if (t == "command") {
    Command c;
    const auto secret = j.find("secret");
    const auto command = j.find("command");
    const auto args = j.find("args");
    if (secret != j.end() && !secret->is_string()) return refuse(Rejection::BadField, "secret is not a string");
    if (command == j.end() || !command->is_string()) return refuse(Rejection::BadField, "no command string");
    if (args != j.end() && !args->is_object()) return refuse(Rejection::BadField, "args is not a map");
    if (secret != j.end()) c.secret = secret->get<std::string>();
    c.command = command->get<std::string>();
    if (args != j.end()) c.args = *args;
    return accept(std::move(c));
  }
  return refuse(Rejection::UnknownType, "type \"" + t.substr(0, 32) + "\"");
}

void MessageSplitter::feed(const std::uint8_t* data, std::size_t n) {
  if (broken_) return;
  if (start_ > 0 && start_ == buffer_.size()) {
    buffer_.clear();
    start_ = 0;
  }
  buffer_.insert(buffer_.end(), data, data + n);
}

bool MessageSplitter::next(std::vector<std::uint8_t>& payload) {
  if (broken_ || buffer_.size() - start_ < 4) return false;
  const std::uint8_t* p = buffer_.data() + start_;
  const std::uint32_t length = static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
                               static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
  if (length > kMaxClientMessage) {
    broken_ = true;
    badLength_ = length;
    buffer_.clear();
    start_ = 0;
    return false;
  }
  if (buffer_.size() - start_ - 4 < length) return false;
  payload.assign(p + 4, p + 4 + length);
  start_ += 4 + length;
  if (start_ > 65536) {  // keep the buffer from growing with a long-lived connection
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start_));
    start_ = 0;
  }
  return true;
}

std::vector<std::uint8_t> frame(const std::vector<std::uint8_t>& payload) {
  std::vector<std::uint8_t> out(4 + payload.size());
  const auto n = static_cast<std::uint32_t>(payload.size());
  for (int i = 0; i < 4; ++i) out[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(n >> (8 * i));
  if (!payload.empty()) std::memcpy(out.data() + 4, payload.data(), payload.size());
  return out;
}

std::vector<std::uint8_t> frame(const json& message) { return frame(json::to_cbor(message)); }

bool secretEquals(std::string_view a, std::string_view b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  const std::size_t n = a.size() > b.size() ? a.size() : b.size();
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
    const unsigned char y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
    diff |= static_cast<unsigned char>(x ^ y);
  }
  return diff == 0;
}

}  // namespace offnao
