#include "transmitter/OffNaoProtocol.hpp"

#include <linux/videodev2.h>

#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>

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

namespace {
// A number field: absent keeps *out; present must be a finite number within [lo, hi].
bool number(const json& args, const char* key, double lo, double hi, double* out, std::string* why) {
  const auto it = args.find(key);
  if (it == args.end()) return true;
  if (!it->is_number()) {
    *why = std::string(key) + " is not a number";
    return false;
  }
  const double v = it->get<double>();
  if (!(v >= lo && v <= hi)) {  // NaN fails too
    *why = std::string(key) + " outside " + std::to_string(lo).substr(0, 6) + ".." + std::to_string(hi).substr(0, 6);
    return false;
  }
  *out = v;
  return true;
}
}  // namespace

std::optional<RemoteArgs> parseRemoteArgs(const json& args, std::string* why) {
  RemoteArgs r;
  const auto body = args.find("body");
  if (body == args.end() || !body->is_string()) {
    *why = "remote needs body walk, stand, kick or release";
    return std::nullopt;
  }
  const std::string& b = body->get_ref<const std::string&>();
  if (b == "release") {
    r.release = true;
    return r;
  }
  if (b == "walk")
    r.body.actionType = ActionCommand::Body::WALK;
  else if (b == "stand")
    r.body.actionType = ActionCommand::Body::STAND;
  else if (b == "kick")
    r.body.actionType = ActionCommand::Body::KICK;
  else {
    *why = "remote body '" + b.substr(0, 16) + "' is not walk, stand, kick or release";
    return std::nullopt;
  }
  double forward = 0, left = 0, turn = 0, power = 1, hold = 500;
  if (!number(args, "forward", -kRemoteMaxMm, kRemoteMaxMm, &forward, why) ||
      !number(args, "left", -kRemoteMaxMm, kRemoteMaxMm, &left, why) ||
      !number(args, "turn", -kRemoteMaxTurn, kRemoteMaxTurn, &turn, why) || !number(args, "power", 0, 1, &power, why) ||
      !number(args, "timeoutMs", kRemoteMinHoldMs, kRemoteMaxHoldMs, &hold, why))
    return std::nullopt;
  r.body.forward = static_cast<std::int32_t>(forward);
  r.body.left = static_cast<std::int32_t>(left);
  r.body.turn = static_cast<float>(turn);
  r.body.power = static_cast<float>(power);
  r.holdMs = static_cast<std::int64_t>(hold);
  return r;
}

std::optional<CalibrationArgs> parseCalibrationArgs(const json& args, std::string* why) {
  CalibrationArgs c;
  if (!args.is_object()) {
    *why = "calibration args are not a map";
    return std::nullopt;
  }
  bool any = false;
  for (const auto& [key, value] : args.items()) {
    if (key == "save" || key == "relative") {
      if (!value.is_boolean()) {
        *why = "calibration " + key + " is not true or false";
        return std::nullopt;
      }
      (key == "save" ? c.save : c.relative) = value.get<bool>();
      continue;
    }
    std::size_t i = 0;
    while (i < CalibrationArgs::kKeys.size() && key != CalibrationArgs::kKeys[i]) ++i;
    if (i == CalibrationArgs::kKeys.size()) {
      *why = "calibration key '" + key.substr(0, 24) +
             "' is not one of cameraoffsetXtop, cameraoffsetYtop, cameraoffsetXbottom, cameraoffsetYbottom, relative, save";
      return std::nullopt;
    }
    const double v = value.is_number() ? value.get<double>() : std::nan("");
    if (!std::isfinite(v) || std::fabs(v) > kCalibrationMaxDeg) {
      *why = "calibration " + key + " is not an angle in degrees within +-45";
      return std::nullopt;
    }
    c.offsetDeg[i] = static_cast<float>(v);
    any = true;
  }
  if (!any) {
    *why = "calibration needs at least one of cameraoffsetXtop, cameraoffsetYtop, cameraoffsetXbottom, cameraoffsetYbottom";
    return std::nullopt;
  }
  return c;
}

std::optional<CameraArgs> parseCameraArgs(const json& args, std::string* why) {
  static constexpr std::pair<const char*, std::uint32_t> kNames[] = {
      {"autoexposure", V4L2_CID_EXPOSURE_AUTO}, {"autowhitebalance", V4L2_CID_AUTO_WHITE_BALANCE},
      {"exposure", V4L2_CID_EXPOSURE},          {"gain", V4L2_CID_GAIN},
      {"brightness", V4L2_CID_BRIGHTNESS},      {"contrast", V4L2_CID_CONTRAST},
      {"saturation", V4L2_CID_SATURATION},      {"hue", V4L2_CID_HUE},
      {"redbalance", V4L2_CID_RED_BALANCE},     {"bluebalance", V4L2_CID_BLUE_BALANCE}};
  CameraArgs c;
  const auto control = args.find("control");
  if (control == args.end()) {
    *why = "camera needs a control (a name or a number from V4L2_CID_BASE)";
    return std::nullopt;
  }
  if (control->is_string()) {
    const std::string& n = control->get_ref<const std::string&>();
    bool known = false;
    for (const auto& [name, id] : kNames)
      if (n == name) {
        c.id = id;
        known = true;
      }
    if (!known) {
      *why = "camera control '" + n.substr(0, 24) + "' is not one of autoexposure, autowhitebalance, exposure, gain, "
             "brightness, contrast, saturation, hue, redbalance, bluebalance (or a number)";
      return std::nullopt;
    }
    c.name = n;
  } else if (control->is_number_unsigned() && control->get<std::uint64_t>() <= 0xFFFF) {
    c.id = V4L2_CID_BASE + static_cast<std::uint32_t>(control->get<std::uint64_t>());
    c.name = std::to_string(control->get<std::uint64_t>());
  } else {
    *why = "camera control is not a name or a number 0..65535 (from V4L2_CID_BASE)";
    return std::nullopt;
  }
  const auto value = args.find("value");
  if (value == args.end() || !value->is_number_integer() || value->get<std::int64_t>() < INT32_MIN ||
      value->get<std::int64_t>() > INT32_MAX) {
    *why = "camera needs an integer value (32 bits)";
    return std::nullopt;
  }
  c.value = static_cast<std::int32_t>(value->get<std::int64_t>());
  const auto camera = args.find("camera");
  if (camera != args.end()) {
    if (!camera->is_string() || (*camera != "top" && *camera != "bottom")) {
      *why = "camera is not top or bottom";
      return std::nullopt;
    }
    c.bottom = *camera == "bottom";
  }
  return c;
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
  if (length > maxLength_) {
    broken_ = true;
    badLength_ = length;
    buffer_.clear();
    start_ = 0;
    return false;
  }
  if (buffer_.size() - start_ - 4 < length) return false;
  payload.assign(p + 4, p + 4 + length);
  start_ += 4 + length;
  // Keep the buffer from growing with a long-lived connection, or while the tail of a camera
  // frame waits; moving only once half is consumed keeps the copying linear in the bytes read.
  if (start_ > 65536 && start_ * 2 > buffer_.size()) {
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
