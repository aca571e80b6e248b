#include "Stream.hpp"

#include <algorithm>

#include "recording/RecordingFile.hpp"
#include "recording/RecordingFormat.hpp"
#include "transmitter/OffNaoProtocol.hpp"

namespace offnao::tool {

using recording::json;

std::optional<recording::CameraRecord> RobotState::lastFrame() const {
  const auto& t = frame[0];
  const auto& b = frame[1];
  if (t && (!b || t->timestampUs >= b->timestampUs)) return t;
  return b;
}

bool apply(RobotState& state, StreamCounts& counts, json&& message) {
  ++counts.messages;
  try {
    if (!message.is_object()) throw recording::FieldError("the message is not a map");
    const auto type = message.find("type");
    if (type == message.end() || !type->is_string()) throw recording::FieldError("no \"type\" text");
    const std::string t = type->get<std::string>();
    if (t == "camera") {
      recording::CameraRecord c = recording::decodeCamera(std::move(message));
      const std::size_t i = c.which == kinematics::Camera::Top ? 0 : 1;
      state.frame[i] = std::move(c);
      ++counts.frames;
    } else if (t == "perception") {
      state.perception = recording::decodePerception(message);
      ++counts.perception;
    } else if (t == "sensors") {
      state.sensors = recording::decodeSensors(message);
      ++counts.sensors;
    } else if (t == "hello" || t == "header") {
      state.robot = message.value("robot", std::string());
    } else if (t == "reply") {
      ++counts.replies;
      if (message.value("to", std::string()) == "command") ++counts.commandReplies;
      const bool ok = message.value("ok", false);
      const std::string reason = message.value("reason", std::string());
      state.lastReply = message.value("to", std::string()) + ": " + (ok ? "ok" : "refused") +
                        (reason.empty() ? "" : ": " + reason);
    } else {
      ++counts.unknown;
      return false;
    }
  } catch (const std::exception& e) {  // FieldError, or nlohmann's type_error from value()
    ++counts.damaged;
    counts.lastError = e.what();
    return false;
  }
  return true;
}

bool applyPayload(RobotState& state, StreamCounts& counts, const std::vector<std::uint8_t>& payload) {
  counts.bytes += 4 + payload.size();
  // The recording library's check first: one well-formed item, nested at most 32 deep (nlohmann's
  // reader recurses), then nlohmann, which still throws for some bad input with exceptions off
  // (an array length beyond its max_size: fuzz_offnao_stream found it).
  json j = json::value_t::discarded;
  if (recording::cborShapeOk(payload.data(), payload.size())) {
    try {
      j = json::from_cbor(payload, true, false);
    } catch (const json::exception&) {
      j = json::value_t::discarded;
    }
  }
  if (j.is_discarded()) {
    ++counts.messages;
    ++counts.damaged;
    counts.lastError = "a message that is not well-formed CBOR (" + std::to_string(payload.size()) + " bytes)";
    return false;
  }
  return apply(state, counts, std::move(j));
}

std::vector<std::uint8_t> subscribeMessage(const std::vector<std::string>& parts, double rateHz) {
  return offnao::frame(json{{"type", "subscribe"}, {"parts", parts}, {"rateHz", rateHz}});
}

std::vector<std::uint8_t> commandMessage(const std::string& secret, const std::string& command, const json& args) {
  return offnao::frame(json{{"type", "command"}, {"secret", secret}, {"command", command}, {"args", args}});
}

RecordingModel::RecordingModel(const std::string& path) {
  recording::RecordingReader reader(path);
  robot_ = reader.header().value("robot", std::string());
  try {
    while (auto r = reader.next()) {
      if (r->type == "camera") {
        cameras_.push_back(recording::decodeCamera(std::move(r->body)));
      } else if (r->type == "perception") {
        perceptions_.push_back(recording::decodePerception(r->body));
        perceptionUs_.push_back(perceptions_.back().timestampUs);
      } else if (r->type == "sensors") {
        sensors_.push_back(recording::decodeSensors(r->body));
        sensorUs_.push_back(sensors_.back().timestamp);
      }
    }
  } catch (const recording::RecordingError& e) {
    damage_ = e.what();  // the records before the damage stay (as replay does)
  } catch (const recording::FieldError& e) {
    damage_ = reader.name() + ": at byte " + std::to_string(reader.offset()) + ": " + e.what();
  }
}

namespace {
// Index of the newest stamp <= us in a sorted list, or -1.
std::ptrdiff_t newestAtOrBefore(const std::vector<std::int64_t>& stamps, std::int64_t us) {
  const auto it = std::upper_bound(stamps.begin(), stamps.end(), us);
  return (it - stamps.begin()) - 1;
}
}  // namespace

RobotState RecordingModel::at(std::size_t i) const {
  RobotState s;
  s.robot = robot_;
  if (cameras_.empty()) return s;
  i = std::min(i, cameras_.size() - 1);
  const recording::CameraRecord& c = cameras_[i];
  s.frame[c.which == kinematics::Camera::Top ? 0 : 1] = c;
  for (std::size_t k = i; k-- > 0;) {
    if (cameras_[k].which != c.which) {
      s.frame[cameras_[k].which == kinematics::Camera::Top ? 0 : 1] = cameras_[k];
      break;
    }
  }
  // The perception cycle that ran on this frame, else the newest before it.
  for (std::size_t k = 0; k < perceptions_.size(); ++k)
    if (perceptions_[k].newFrame && perceptions_[k].frameUs == c.timestampUs) s.perception = perceptions_[k];
  if (!s.perception) {
    const auto p = newestAtOrBefore(perceptionUs_, c.timestampUs);
    if (p >= 0) s.perception = perceptions_[static_cast<std::size_t>(p)];
    else if (!perceptions_.empty()) s.perception = perceptions_.front();
  }
  const auto q = newestAtOrBefore(sensorUs_, c.timestampUs);
  if (q >= 0) s.sensors = sensors_[static_cast<std::size_t>(q)];
  return s;
}

}  // namespace offnao::tool
