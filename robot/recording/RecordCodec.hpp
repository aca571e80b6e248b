// The recording format's records (RecordingFormat.hpp) to and from runswift's own types. Each
// record is a CBOR map; decoding is tolerant in the one way the format promises (README.md):
// a field that is absent keeps the value the type defaults to, a field it does not know is
// never looked at, an array longer than the type holds is cut, a shorter one fills the front.
// A field of the wrong kind (a string where a number belongs) is a FieldError naming it.
//
// The record types (the "type" field):
//   header      format, major, minor, created (s since the epoch), robot, note
//   sensors     Motion's input, one per DCM cycle (§6.3.2): the TouchFrame
//   camera      one camera frame, raw YUV422 (YUYV) pixels as Perception read it (§4.1)
//   perception  one Perception cycle's inputs from Motion and its outputs: kinematics (§4.3),
//               detections (§4.8-4.15), localisation (chapter 5), behaviour's ActionCommand
//               (§6.3.1), the game state it acted on (§3.4.1) and what the team-mates had
//               said (§3.4.2; since 1.1): the inputs a replay feeds back (ReplaySource.hpp)
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "blackboard/Blackboard.hpp"
#include "motion/touch/Touch.hpp"
#include "perception/vision/camera/Camera.hpp"

namespace recording {

using json = nlohmann::json;

struct FieldError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One camera frame as a record holds it (the pixels owned).
struct CameraRecord {
  std::int64_t timestampUs = 0;
  kinematics::Camera which = kinematics::Camera::Top;
  int width = 0, height = 0;
  std::vector<std::uint8_t> yuyv;  // width * height * 2 bytes
};

// What a perception record holds of the kinematics (§4.3): the support foot and each camera's
// pose, the numbers that decide where a pixel lands on the field.
struct KinematicsRecord {
  int support = 0;  // kinematics::SupportFoot
  std::array<kinematics::RigidTransform, 2> cameraToRobot{};
};

// One Perception cycle.
struct PerceptionRecord {
  std::int64_t timestampUs = 0;  // Motion's newest sensor stamp the cycle ran on
  std::uint64_t cycle = 0;
  bool newFrame = false;         // vision ran on a frame this cycle
  std::int64_t frameUs = 0;      // that frame's stamp
  // Motion's section as Perception read it.
  std::uint64_t motionTicks = 0;
  Odometry odometry{};
  int activeAction = 0;          // ActionCommand::Body::ActionType
  KinematicsRecord kinematics{};
  vision::VisionFrame detections{};
  loc::LocalisationState localisation{};
  ActionCommand::All action{};
  // The game as behaviour saw it (all of GameInfo since 1.1; 1.0 files hold state, phase,
  // setPlay, kickoff, secsRemaining, penalised, firstHalf, the scores and the source).
  gc::GameInfo game{};
  // The team section as the cycle read it (since 1.1; a 1.0 file has none): every team-mate
  // ever heard (accepted > 0), and the injected clock's time the cycle compared their stamps
  // with (PerceptionCycle::nowUs), so a replay gives behaviour the same ages.
  teamcomm::TeamData team{};
  std::int64_t teamNowUs = 0;
};

json header(const std::string& robot, const std::string& note);

json encode(const TouchFrame& f);
json encode(const vision::CameraFrame& f);  // copies the pixels (CBOR binary)
json encode(const PerceptionRecord& p);
PerceptionRecord perceptionRecord(rstime::Microseconds timestampUs, const MotionBlackboard& motion,
                                  const PerceptionBlackboard& perception, bool newFrame,
                                  std::int64_t frameUs, const loc::LocalisationState& localisation,
                                  const ActionCommand::All& action, const gc::GameInfo& game,
                                  const teamcomm::TeamData& team, std::int64_t teamNowUs);

// Throw FieldError naming the field on a field of the wrong kind.
TouchFrame decodeSensors(const json& j);
CameraRecord decodeCamera(const json& j);  // also checks the pixels' size against width/height
CameraRecord decodeCamera(json&& j);       // the same, moving the pixels out of `j` (no copy)
PerceptionRecord decodePerception(const json& j);

// The parts of a record by themselves (the Off-Nao stream sends them alone).
json encode(const vision::VisionFrame& v);
json encode(const loc::LocalisationState& l);
json encode(const ActionCommand::All& a);
json encode(const SensorValues& s);
json encode(const gc::GameInfo& g);
json encode(const teamcomm::TeamData& t);  // the team-mates ever heard (accepted > 0) only
void decode(const json& j, gc::GameInfo& g);
void decode(const json& j, teamcomm::TeamData& t);
void decode(const json& j, vision::VisionFrame& v);
void decode(const json& j, loc::LocalisationState& l);
void decode(const json& j, ActionCommand::All& a);
void decode(const json& j, SensorValues& s);

}  // namespace recording
