#include "perception/kinematics/KinematicsConfig.hpp"

#include <boost/program_options.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

namespace kinematics {

namespace po = boost::program_options;

namespace {
constexpr double DEG = 3.14159265358979323846 / 180.0;
constexpr float MAX_OFFSET_DEG = 45;
constexpr const char* kJointDelayKey = "kinematics.joint_delay_ms";
constexpr const char* kTorsoKey = "kinematics.torso";
constexpr const char* kLogKey = "kinematics.logfile";
constexpr const char* kBlendKey = "kinematics.imu_blend_s";
constexpr int kMaxJointDelayMs = 100;  // the history holds 160 ms (types/JointHistory.hpp)

struct Key {
  const char* name;
  float KinematicsConfig::*field;
  const char* help;
};
constexpr Key KEYS[] = {
    {"kinematics.cameraoffsetXtop", &KinematicsConfig::cameraOffsetXTop,
     "top camera yaw offset (deg, + turns it left), §4.7"},
    {"kinematics.cameraoffsetYtop", &KinematicsConfig::cameraOffsetYTop,
     "top camera pitch offset (deg, + looks further down), §4.7"},
    {"kinematics.cameraoffsetXbottom", &KinematicsConfig::cameraOffsetXBottom,
     "bottom camera yaw offset (deg, + turns it left), §4.7"},
    {"kinematics.cameraoffsetYbottom", &KinematicsConfig::cameraOffsetYBottom,
     "bottom camera pitch offset (deg, + looks further down), §4.7"},
    {"kinematics.bodyPitchOffset", &KinematicsConfig::bodyPitchOffset,
     "torso pitch offset on the support leg (deg, + leans forward), §4.7"},
};
}  // namespace

CameraMountOffsets KinematicsConfig::mountOffsets() const {
  return {cameraOffsetXTop * DEG, cameraOffsetYTop * DEG, cameraOffsetXBottom * DEG,
          cameraOffsetYBottom * DEG};
}

double KinematicsConfig::bodyPitchOffsetRad() const { return bodyPitchOffset * DEG; }

void addKinematicsOptions(po::options_description& desc) {
  const KinematicsConfig defaults;
  auto add = desc.add_options();
  for (const Key& k : KEYS)
    add(k.name, po::value<float>()->default_value(defaults.*(k.field)), k.help);
  add(kJointDelayKey, po::value<int>()->default_value(defaults.jointDelayMs),
      "how much older a sensor frame's joint angles are than its stamp (ms, 0..100): a camera "
      "frame's kinematics use the angles of its capture time plus this");
  add("kinematics.offsetsfile", po::value<std::string>()->default_value(defaults.offsetsFile),
      "where camera offsets sent from Off-Nao are saved (write + rename) and read back at start-up, "
      "over the config files' (empty: <config-dir>/<robot>-camera-offsets.cfg; none: never)");
  add(kTorsoKey, po::value<std::string>()->default_value("fused"),
      "the torso's roll and pitch over the ground: legs (the support foot flat, §4.3), imu (the inertial "
      "unit's InertialAngleX/Y) or fused (the IMU's quick changes on the legs' slow tilt)");
  add(kBlendKey, po::value<double>()->default_value(defaults.imuBlendS),
      "kinematics.torso=fused: time constant (s, 0..10) of the low-passed IMU - legs difference");
  add(kLogKey, po::value<std::string>()->default_value(""),
      "CSV of each camera frame's camera pose, from the legs and from the IMU (for issue 13's comparison "
      "with the simulator's --camera-truth); empty: none");
}

KinematicsConfig kinematicsConfig(const po::variables_map& vm) {
  KinematicsConfig c;
  for (const Key& k : KEYS) {
    if (!vm.count(k.name)) continue;
    const float v = vm[k.name].as<float>();
    if (!std::isfinite(v) || std::abs(v) > MAX_OFFSET_DEG)
      throw std::invalid_argument(std::string(k.name) + " = " + std::to_string(v) +
                                  ": must be an angle in degrees within +-45");
    c.*(k.field) = v;
  }
  if (vm.count(kJointDelayKey)) {
    const int v = vm[kJointDelayKey].as<int>();
    if (v < 0 || v > kMaxJointDelayMs)
      throw std::invalid_argument(std::string(kJointDelayKey) + " = " + std::to_string(v) +
                                  ": must be 0..100 ms (the joint history holds 160 ms)");
    c.jointDelayMs = v;
  }
  if (vm.count("kinematics.offsetsfile")) c.offsetsFile = vm["kinematics.offsetsfile"].as<std::string>();
  if (vm.count(kTorsoKey)) {
    const std::string v = vm[kTorsoKey].as<std::string>();
    if (v == "legs")
      c.torsoTilt = TorsoTilt::Legs;
    else if (v == "imu")
      c.torsoTilt = TorsoTilt::Imu;
    else if (v == "fused")
      c.torsoTilt = TorsoTilt::Fused;
    else
      throw std::invalid_argument(std::string(kTorsoKey) + " = '" + v + "': must be legs, imu or fused");
  }
  if (vm.count(kBlendKey)) {
    const double v = vm[kBlendKey].as<double>();
    if (!std::isfinite(v) || v < 0 || v > 10)
      throw std::invalid_argument(std::string(kBlendKey) + " = " + std::to_string(v) + ": must be 0..10 s");
    c.imuBlendS = v;
  }
  if (vm.count(kLogKey)) c.logFile = vm[kLogKey].as<std::string>();
  return c;
}

}  // namespace kinematics
