// The Off-Nao stream's protocol (issue 18; report §3.4.3: the Off-Nao transmitter "streams
// data to the Off-Nao client" over TCP port 10125). Both ways a message is
//     length (u32, little-endian) payload (one CBOR map with a "type" string)
// in the recording format's serialisation (recording/RecordCodec.hpp), so a client decodes the
// stream with the same code as a recording file.
//
// Robot -> client: "hello" {major, minor, robot, parts}, then what the client subscribed to:
//   the recording's "camera", "sensors" and "perception" records, and "reply" {ok, to, reason}
//   to each command.
// Client -> robot (at most kMaxClientMessage bytes):
//   "subscribe" {parts: [names], rateHz}  what to stream and how often (0 stops it)
//   "command" {secret, command, args}     record, remote, camera, calibration: needs offnao.secret, refused while
//                                         the game is on (README.md in this folder has the args)
//   "ping"                                answered by a reply
// Anything else, a message longer than the limit, damaged CBOR or a field of the wrong kind is
// refused and counted (the Rejection below); a bad length also ends the connection (the stream
// cannot be re-synchronised).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "types/ActionCommand.hpp"

namespace offnao {

inline constexpr std::uint16_t kDefaultPort = 10125;  // as in 2010 (§3.4.3)
inline constexpr std::size_t kMaxClientMessage = 4096;

// Streamable parts (bits of a subscription).
enum Part : std::uint32_t {
  kFrames = 1u << 0,      // camera frames, raw YUV422 ("camera" records)
  kSensors = 1u << 1,     // Motion's newest sensor frame ("sensors")
  kPerception = 1u << 2,  // kinematics, detections, localisation, ActionCommand, game ("perception")
};
inline constexpr std::uint32_t kAllParts = kFrames | kSensors | kPerception;
std::string_view partName(Part p);

enum class Rejection : std::uint8_t {
  TooLong,         // a length beyond kMaxClientMessage (the connection is closed)
  BadCbor,         // not one well-formed CBOR map
  NoType,          // no "type" string
  UnknownType,     // a type this robot does not know
  BadField,        // a field of the wrong kind or out of range
  UnknownPart,     // a subscription to a part that does not exist
  NotAllowed,      // a connection from outside offnao.allow (closed)
  TooManyClients,  // beyond offnao.maxclients (closed)
  BadSecret,       // a command without the right secret
  GameOn,          // a command while the GameController says the game is on
  UnknownCommand,  // a command this robot does not know
  Unsupported,     // a command it knows but cannot carry out in this build
  CommandFailed,   // a command that was tried and failed (e.g. the recording file)
  kCount
};
inline constexpr std::size_t kRejectionCount = static_cast<std::size_t>(Rejection::kCount);
std::string_view name(Rejection r);

struct Subscribe {
  std::uint32_t parts = 0;
  double rateHz = 0;  // 0..30
};
struct Command {
  std::string secret;
  std::string command;  // "record", "remote", "camera"
  nlohmann::json args = nlohmann::json::object();
};
struct Ping {};

// A "remote" command's args (README.md in this folder): the body to drive with and how long it
// holds, or release (remote control off).
struct RemoteArgs {
  bool release = false;
  ActionCommand::Body body{};
  std::int64_t holdMs = 500;
};
inline constexpr std::int32_t kRemoteMaxMm = 300;
inline constexpr float kRemoteMaxTurn = 1.5f;
inline constexpr std::int64_t kRemoteMinHoldMs = 100, kRemoteMaxHoldMs = 2000;
// nullopt, with what is wrong in *why, for args that are not a valid remote command.
std::optional<RemoteArgs> parseRemoteArgs(const nlohmann::json& args, std::string* why);

// A "camera" command's args: one V4L2 control for one camera.
struct CameraArgs {
  bool bottom = false;      // "camera": "top" (default) or "bottom"
  std::uint32_t id = 0;     // the V4L2 control id (V4L2_CID_*)
  std::int32_t value = 0;
  std::string name;         // as the client gave it ("exposure", or the number)
};
std::optional<CameraArgs> parseCameraArgs(const nlohmann::json& args, std::string* why);

// A "calibration" command's args (§4.7: Off-Nao's Kinematic calibration tab): any of the four
// camera mount offsets in degrees under runswift's own key names (cameraoffsetXtop, ...Ytop,
// ...Xbottom, ...Ybottom; an absent one keeps its value), within +-45 and finite; "relative"
// (default false: the values replace the robot's; true: they are added to them, as Off-Nao's tab
// sends the change it previewed over the robot's streamed pose); "save" (default true: written to
// kinematics.offsetsfile). Any other key is refused.
struct CalibrationArgs {
  static constexpr std::array<const char*, 4> kKeys = {"cameraoffsetXtop", "cameraoffsetYtop", "cameraoffsetXbottom",
                                                       "cameraoffsetYbottom"};
  std::array<std::optional<float>, 4> offsetDeg{};  // in kKeys' order
  bool relative = false;
  bool save = true;
};
inline constexpr float kCalibrationMaxDeg = 45;
std::optional<CalibrationArgs> parseCalibrationArgs(const nlohmann::json& args, std::string* why);

using Message = std::variant<Subscribe, Command, Ping>;
struct Parsed {
  bool ok = false;
  Message message{};
  Rejection rejection = Rejection::BadCbor;
  std::string detail;  // what was wrong, for the log
};

// One client payload (without its length).
Parsed parseClientMessage(const std::uint8_t* data, std::size_t n);

// Splits a TCP byte stream into payloads. feed() appends; next() gives the next whole payload.
// A length over maxLength makes broken() true for good (the connection must close: a stream
// cannot resynchronise). Both directions use it: the robot reads its clients' small messages
// (the default cap, kMaxClientMessage) and Off-Nao reads the robot's stream, camera frames
// included (utils/offnao/Stream.hpp's StreamSplitter, a 16 MiB cap).
class MessageSplitter {
 public:
  explicit MessageSplitter(std::uint32_t maxLength = kMaxClientMessage) : maxLength_(maxLength) {}
  void feed(const std::uint8_t* data, std::size_t n);
  // The next whole payload, if there is one. false also when broken().
  bool next(std::vector<std::uint8_t>& payload);
  bool broken() const { return broken_; }
  std::uint32_t badLength() const { return badLength_; }
  std::uint32_t maxLength() const { return maxLength_; }

 private:
  std::uint32_t maxLength_;
  std::vector<std::uint8_t> buffer_;
  std::size_t start_ = 0;
  bool broken_ = false;
  std::uint32_t badLength_ = 0;
};

// A payload with its length in front (either direction).
std::vector<std::uint8_t> frame(const std::vector<std::uint8_t>& payload);
std::vector<std::uint8_t> frame(const nlohmann::json& message);

// Equal, in time that does not depend on where they differ (the secret's comparison).
bool secretEquals(std::string_view a, std::string_view b);

}  // namespace offnao
