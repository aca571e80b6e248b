// The Nao V3 body as runswift sees it: 21 joints (report §3.2 [C] joint order; the two
// HipYawPitch joints share one motor, driven by LHipYawPitch), the sensors read from ALMemory
// at 100 Hz (§6.12-6.15), and the LEDs libagent and behaviour drive (§6.3.1).
// Angles are radians, Aldebaran's names and signs.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace body {

namespace Joints {
enum JointCode : std::size_t {
  HeadYaw,
  HeadPitch,
  LShoulderPitch,
  LShoulderRoll,
  LElbowYaw,
  LElbowRoll,
  LHipYawPitch,  // also drives RHipYawPitch: one motor (§3.2, Appendix B)
  LHipRoll,
  LHipPitch,
  LKneePitch,
  LAnklePitch,
  LAnkleRoll,
  RHipRoll,
  RHipPitch,
  RKneePitch,
  RAnklePitch,
  RAnkleRoll,
  RShoulderPitch,
  RShoulderRoll,
  RElbowYaw,
  RElbowRoll,
  NUMBER_OF_JOINTS
};
inline constexpr std::size_t NUM = NUMBER_OF_JOINTS;

// Aldebaran's joint names, which are also the ALMemory device names.
inline constexpr std::array<std::string_view, NUM> names = {
    "HeadYaw",      "HeadPitch",     "LShoulderPitch", "LShoulderRoll", "LElbowYaw",
    "LElbowRoll",   "LHipYawPitch",  "LHipRoll",       "LHipPitch",     "LKneePitch",
    "LAnklePitch",  "LAnkleRoll",    "RHipRoll",       "RHipPitch",     "RKneePitch",
    "RAnklePitch",  "RAnkleRoll",    "RShoulderPitch", "RShoulderRoll", "RElbowYaw",
    "RElbowRoll"};

// The motor limits. Range and velocity come from Aldebaran's V3.2 model
// (../shared/models/nao_v32.urdf), which settles the [!] inconsistency in the 2010 code's
// ankle-roll tables; effort is the motor's stall torque in N m from the same model.
struct Limits {
  float min;          // rad
  float max;          // rad
  float maxVelocity;  // rad/s
  float maxEffort;    // N m
};
extern const std::array<Limits, NUM> limits;

// Lookup by Aldebaran name; nullopt if the name is not one of the 21.
std::optional<JointCode> fromName(std::string_view name);

// ALMemory keys of the NaoQi 1.x DCM for each joint.
std::string positionSensorKey(JointCode j);     // .../Position/Sensor/Value
std::string positionActuatorKey(JointCode j);   // .../Position/Actuator/Value
std::string stiffnessActuatorKey(JointCode j);  // .../Hardness/Actuator/Value
std::string temperatureSensorKey(JointCode j);  // .../Temperature/Sensor/Value
std::string currentSensorKey(JointCode j);      // .../ElectricCurrent/Sensor/Value
}  // namespace Joints

// Scalar sensors read every DCM cycle (§6.13, §6.14); sonar is separate (§6.15).
namespace Sensors {
enum SensorCode : std::size_t {
  InertialAccX,  // m/s^2, robot frame (x forward, y left, z up)
  InertialAccY,
  InertialAccZ,
  InertialGyrX,  // rad/s (the V3 has a 2-axis gyroscope, §6.14)
  InertialGyrY,
  InertialAngleX,  // rad, torso roll from Aldebaran's IMU filter
  InertialAngleY,  // rad, torso pitch
  LFootFsrFrontLeft,  // kg (§6.14: 4 FSRs per foot)
  LFootFsrFrontRight,
  LFootFsrRearLeft,
  LFootFsrRearRight,
  RFootFsrFrontLeft,
  RFootFsrFrontRight,
  RFootFsrRearLeft,
  RFootFsrRearRight,
  ChestBoardButton,  // 1.0 pressed (§6.13)
  LFootBumperLeft,
  LFootBumperRight,
  RFootBumperLeft,
  RFootBumperRight,
  BatteryCharge,   // 0..1
  BatteryCurrent,  // A, negative while discharging
  NUMBER_OF_SENSORS
};
inline constexpr std::size_t NUM = NUMBER_OF_SENSORS;
extern const std::array<std::string_view, NUM> names;   // short names, e.g. "InertialAccX"
extern const std::array<std::string_view, NUM> keys;    // ALMemory keys
}  // namespace Sensors

// The 2010 sonar (§6.15): both sides run continuously every 100 ms with up to 10 echoes.
namespace Sonar {
inline constexpr std::size_t ECHOES = 10;
enum Side : std::size_t { Left, Right };
inline constexpr std::size_t NUM = 2 * ECHOES;  // Left0..Left9, Right0..Right9, metres
inline constexpr std::size_t index(Side s, std::size_t echo) { return s * ECHOES + echo; }
inline constexpr float MIN_RANGE = 0.30f;    // closer objects read as 0.3 m
inline constexpr float MAX_RANGE = 2.54f;    // theoretical; unreliable beyond 1 m
inline constexpr float ERROR_VALUE = 0.02f;  // the stuck-sensor failure mode
std::string key(Side s, std::size_t echo);
}  // namespace Sonar

// LEDs (§6.3.1): 10 segments per ear (blue only), 8 segments per eye and the chest and
// feet in RGB. The DCM takes one intensity 0..1 per LED channel.
namespace LEDs {
inline constexpr std::size_t EAR_SEGMENTS = 10;
inline constexpr std::size_t EYE_SEGMENTS = 8;
enum Channel : std::size_t {
  LeftEar0,  // LeftEar0..9 then RightEar0..9
  RightEar0 = LeftEar0 + EAR_SEGMENTS,
  LeftEyeRed0 = RightEar0 + EAR_SEGMENTS,  // 8 red, 8 green, 8 blue per eye
  RightEyeRed0 = LeftEyeRed0 + 3 * EYE_SEGMENTS,
  ChestRed = RightEyeRed0 + 3 * EYE_SEGMENTS,
  ChestGreen,
  ChestBlue,
  LeftFootRed,
  LeftFootGreen,
  LeftFootBlue,
  RightFootRed,
  RightFootGreen,
  RightFootBlue,
  NUMBER_OF_LEDS
};
inline constexpr std::size_t NUM = NUMBER_OF_LEDS;
const std::array<std::string, NUM>& keys();  // ALMemory actuator keys
}  // namespace LEDs

}  // namespace body
