// What Off-Nao knows about a robot, from its stream or a recording (§3.2.2, §3.4.3; issue 18).
// Both sources carry the same records (robot/recording/RecordCodec.hpp): the stream sends each
// record as `length (u32 LE) + CBOR map` (robot/transmitter/OffNaoProtocol.hpp), a recording
// file frames them with a checksum (RecordingFile.hpp). Neither class here knows about Qt, so
// the decoding is tested without a display.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "recording/RecordCodec.hpp"
#include "transmitter/OffNaoProtocol.hpp"

namespace offnao::tool {

// The robot -> client byte stream split into payloads: the robot's own splitter
// (robot/transmitter/OffNaoProtocol.hpp) with a larger cap. The robot caps its clients'
// messages at 4 KiB (they are small); this side carries camera frames (614 KB at 640x480), so
// its cap is a sane frame's worth.
class StreamSplitter : public offnao::MessageSplitter {
 public:
  static constexpr std::uint32_t kMaxMessage = 16u << 20;  // 16 MiB, as the recording reader
  StreamSplitter() : MessageSplitter(kMaxMessage) {}
};

// The newest of everything, as the tabs show it.
struct RobotState {
  std::array<std::optional<recording::CameraRecord>, 2> frame;  // by kinematics::Camera
  std::optional<recording::CameraRecord> lastFrame() const;     // the newer of the two
  std::optional<recording::PerceptionRecord> perception;
  std::optional<TouchFrame> sensors;
  std::string robot;      // from the stream's hello or the recording's header
  std::string lastReply;  // the robot's answer to the last command: "ok" or the reason
};

// Counts of what came in, for the status line and the throughput figures (README).
struct StreamCounts {
  std::uint64_t messages = 0, bytes = 0, frames = 0, perception = 0, sensors = 0, replies = 0;
  std::uint64_t commandReplies = 0;  // of the replies, those to commands (not to subscribe)
  std::uint64_t unknown = 0;   // types this tool does not show (skipped, as the format promises)
  std::uint64_t damaged = 0;   // payloads that were not CBOR or had a field of the wrong kind
  std::string lastError;
};

// Applies one record (a stream message or a recording's record) to `state`. Returns false and
// counts it when it is damaged (lastError says what) or of a type the tool does not show.
bool apply(RobotState& state, StreamCounts& counts, recording::json&& message);
// A payload as it came off the stream.
bool applyPayload(RobotState& state, StreamCounts& counts, const std::vector<std::uint8_t>& payload);

// Client -> robot messages, framed (OffNaoProtocol.hpp).
std::vector<std::uint8_t> subscribeMessage(const std::vector<std::string>& parts, double rateHz);
std::vector<std::uint8_t> commandMessage(const std::string& secret, const std::string& command,
                                         const recording::json& args);

// A recording in memory, for stepping through it: every camera frame, and the perception and
// sensor records around them. Throws recording::RecordingError naming the file; a damaged tail
// keeps the records before it (damage() says where it stopped).
class RecordingModel {
 public:
  explicit RecordingModel(const std::string& path);
  std::size_t frames() const { return cameras_.size(); }
  // The state at camera frame i: that frame, the other camera's newest before it, and the
  // newest perception and sensor records not later than it. i is clamped.
  RobotState at(std::size_t i) const;
  const std::vector<recording::CameraRecord>& cameras() const { return cameras_; }
  const std::vector<recording::PerceptionRecord>& perceptions() const { return perceptions_; }
  const std::vector<TouchFrame>& sensors() const { return sensors_; }
  const std::string& robot() const { return robot_; }
  const std::string& damage() const { return damage_; }

 private:
  std::vector<recording::CameraRecord> cameras_;
  std::vector<recording::PerceptionRecord> perceptions_;
  std::vector<TouchFrame> sensors_;
  std::vector<std::int64_t> perceptionUs_, sensorUs_;
  std::string robot_, damage_;
};

}  // namespace offnao::tool
