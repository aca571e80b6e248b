#include "types/body.hpp"

#include <string>

namespace body {

namespace Joints {
// From ../shared/models/nao_v32.urdf (Aldebaran's V3.2 numbers), in the enum's order.
const std::array<Limits, NUM> limits = {{
    {-2.08567f, 2.08567f, 8.26797f, 1.547f},      // HeadYaw
    {-0.671952f, 0.514872f, 7.19407f, 1.532f},    // HeadPitch
    {-2.08567f, 2.08567f, 8.26797f, 1.329f},      // LShoulderPitch
    {0.00872665f, 1.64934f, 7.19407f, 1.7835f},   // LShoulderRoll
    {-2.08567f, 2.08567f, 8.26797f, 1.547f},      // LElbowYaw
    {-1.56207f, -0.00872665f, 7.19407f, 1.532f},  // LElbowRoll
    {-1.14529f, 0.740718f, 4.16174f, 3.348f},     // LHipYawPitch
    {-0.379435f, 0.79046f, 4.16174f, 3.348f},     // LHipRoll
    {-1.53589f, 0.48398f, 6.40239f, 3.023f},      // LHipPitch
    {-0.0923279f, 2.11255f, 6.40239f, 3.023f},    // LKneePitch
    {-1.18944f, 0.922581f, 6.40239f, 3.023f},     // LAnklePitch
    {-0.397761f, 0.768992f, 4.16174f, 3.348f},    // LAnkleRoll
    {-0.79046f, 0.379435f, 4.16174f, 3.348f},     // RHipRoll
    {-1.53589f, 0.48398f, 6.40239f, 3.0226f},     // RHipPitch
    {-0.0923279f, 2.11255f, 6.40239f, 3.0226f},   // RKneePitch
    {-1.1863f, 0.932006f, 6.40239f, 3.0226f},     // RAnklePitch
    {-0.768992f, 0.397761f, 4.16174f, 3.348f},    // RAnkleRoll
    {-2.08567f, 2.08567f, 8.26797f, 1.329f},      // RShoulderPitch
    {-1.64934f, -0.00872665f, 7.19407f, 1.783f},  // RShoulderRoll
    {-2.08567f, 2.08567f, 8.26797f, 1.547f},      // RElbowYaw
    {0.00872665f, 1.56207f, 7.19407f, 1.532f},    // RElbowRoll
}};

std::optional<JointCode> fromName(std::string_view name) {
  for (std::size_t i = 0; i < NUM; ++i)
    if (names[i] == name) return static_cast<JointCode>(i);
  return std::nullopt;
}

namespace {
std::string device(JointCode j) { return "Device/SubDeviceList/" + std::string(names[j]) + "/"; }
}  // namespace
std::string positionSensorKey(JointCode j) { return device(j) + "Position/Sensor/Value"; }
std::string positionActuatorKey(JointCode j) { return device(j) + "Position/Actuator/Value"; }
std::string stiffnessActuatorKey(JointCode j) { return device(j) + "Hardness/Actuator/Value"; }
std::string temperatureSensorKey(JointCode j) { return device(j) + "Temperature/Sensor/Value"; }
std::string currentSensorKey(JointCode j) { return device(j) + "ElectricCurrent/Sensor/Value"; }
}  // namespace Joints

namespace Sensors {
const std::array<std::string_view, NUM> names = {
    "InertialAccX",       "InertialAccY",       "InertialAccZ",      "InertialGyrX",
    "InertialGyrY",       "InertialAngleX",     "InertialAngleY",    "LFootFsrFrontLeft",
    "LFootFsrFrontRight", "LFootFsrRearLeft",   "LFootFsrRearRight", "RFootFsrFrontLeft",
    "RFootFsrFrontRight", "RFootFsrRearLeft",   "RFootFsrRearRight", "ChestBoardButton",
    "LFootBumperLeft",    "LFootBumperRight",   "RFootBumperLeft",   "RFootBumperRight",
    "BatteryCharge",      "BatteryCurrent"};

const std::array<std::string_view, NUM> keys = {
    "Device/SubDeviceList/InertialSensor/AccX/Sensor/Value",
    "Device/SubDeviceList/InertialSensor/AccY/Sensor/Value",
    "Device/SubDeviceList/InertialSensor/AccZ/Sensor/Value",
    "Device/SubDeviceList/InertialSensor/GyrX/Sensor/Value",
    "Device/SubDeviceList/InertialSensor/GyrY/Sensor/Value",
    "Device/SubDeviceList/InertialSensor/AngleX/Sensor/Value",
    "Device/SubDeviceList/InertialSensor/AngleY/Sensor/Value",
    "Device/SubDeviceList/LFoot/FSR/FrontLeft/Sensor/Value",
    "Device/SubDeviceList/LFoot/FSR/FrontRight/Sensor/Value",
    "Device/SubDeviceList/LFoot/FSR/RearLeft/Sensor/Value",
    "Device/SubDeviceList/LFoot/FSR/RearRight/Sensor/Value",
    "Device/SubDeviceList/RFoot/FSR/FrontLeft/Sensor/Value",
    "Device/SubDeviceList/RFoot/FSR/FrontRight/Sensor/Value",
    "Device/SubDeviceList/RFoot/FSR/RearLeft/Sensor/Value",
    "Device/SubDeviceList/RFoot/FSR/RearRight/Sensor/Value",
    "Device/SubDeviceList/ChestBoard/Button/Sensor/Value",
    "Device/SubDeviceList/LFoot/Bumper/Left/Sensor/Value",
    "Device/SubDeviceList/LFoot/Bumper/Right/Sensor/Value",
    "Device/SubDeviceList/RFoot/Bumper/Left/Sensor/Value",
    "Device/SubDeviceList/RFoot/Bumper/Right/Sensor/Value",
    "Device/SubDeviceList/Battery/Charge/Sensor/Value",
    "Device/SubDeviceList/Battery/Current/Sensor/Value"};
}  // namespace Sensors

namespace Sonar {
std::string key(Side s, std::size_t echo) {
  // NaoQi 1.x: US/Left/Sensor/Value is the first echo, then Value1..Value9.
  std::string k = std::string("Device/SubDeviceList/US/") + (s == Left ? "Left" : "Right") +
                  "/Sensor/Value";
  if (echo > 0) k += std::to_string(echo);
  return k;
}
}  // namespace Sonar

namespace LEDs {
const std::array<std::string, NUM>& keys() {
  static const std::array<std::string, NUM> k = [] {
    std::array<std::string, NUM> out;
    const std::string base = "Device/SubDeviceList/";
    for (std::size_t i = 0; i < EAR_SEGMENTS; ++i) {
      const std::string deg = std::to_string(i * 36) + "Deg";
      out[LeftEar0 + i] = base + "Ears/Led/Left/" + deg + "/Actuator/Value";
      out[RightEar0 + i] = base + "Ears/Led/Right/" + deg + "/Actuator/Value";
    }
    const char* colours[3] = {"Red", "Green", "Blue"};
    for (std::size_t c = 0; c < 3; ++c)
      for (std::size_t i = 0; i < EYE_SEGMENTS; ++i) {
        const std::string deg = std::to_string(i * 45) + "Deg";
        out[LeftEyeRed0 + c * EYE_SEGMENTS + i] =
            base + "Face/Led/" + colours[c] + "/Left/" + deg + "/Actuator/Value";
        out[RightEyeRed0 + c * EYE_SEGMENTS + i] =
            base + "Face/Led/" + colours[c] + "/Right/" + deg + "/Actuator/Value";
      }
    for (std::size_t c = 0; c < 3; ++c) {
      out[ChestRed + c] = base + "ChestBoard/Led/" + colours[c] + "/Actuator/Value";
      out[LeftFootRed + c] = base + "LFoot/Led/" + colours[c] + "/Actuator/Value";
      out[RightFootRed + c] = base + "RFoot/Led/" + colours[c] + "/Actuator/Value";
    }
    return out;
  }();
  return k;
}
}  // namespace LEDs

}  // namespace body
