// Per-robot kinematics calibration (§3.5, §4.7): the five kinematics.* keys of the 2010 code
// (digest §3.3), all in degrees, default 0. They usually live in <robot>.cfg, e.g.
//   [kinematics]
//   cameraoffsetXbottom=0.0
//   cameraoffsetYbottom=1.0
//   cameraoffsetXtop=0.4
//   cameraoffsetYtop=-2.9
//   bodyPitchOffset=2.5
// "X" is the camera's yaw offset (positive turns it left), "Y" its pitch offset (positive looks
// further down), as in the 2010 code where X was added to the head yaw and Y to the camera's
// tilt. bodyPitchOffset (§4.7, the "body offset" found looking over the shoulder) tilts the
// torso on the support leg: positive leans it forward, so the cameras look further down too.
#pragma once

#include <string>

#include "utils/ProgramOptionsFwd.hpp"

namespace kinematics {

// §4.7: the per-robot camera mount errors, applied where the camera sits on the head (yaw
// about the head's z axis, then pitch added to the camera's tilt; positive pitch looks further
// down, positive yaw further left, as HeadPitch and HeadYaw). Radians; the config keys
// below are in degrees.
struct CameraMountOffsets {
  double topYaw = 0, topPitch = 0, bottomYaw = 0, bottomPitch = 0;
};

// Where the torso's roll and pitch over the ground come from (issue 13). Legs: the report's
// §4.3 chain, the support foot flat on the carpet. Imu: the inertial unit's filtered torso
// angles (InertialAngleX/Y, as the DCM gives them), the torso pivoting about the support sole
// so its yaw and the foot's place on the ground stay the legs'. Backlash in six leg joints
// adds up to a degree or more of torso tilt that the encoders do not see, and a foot that rolls
// onto its edge tilts the whole chain; the IMU sees both but has its own bias and lag. Fused:
// the IMU's quick changes on the legs' slow tilt (TorsoTiltFilter.hpp).
enum class TorsoTilt { Legs, Imu, Fused };

struct KinematicsConfig {
  float cameraOffsetXTop = 0;     // deg, kinematics.cameraoffsetXtop
  float cameraOffsetYTop = 0;     // deg, kinematics.cameraoffsetYtop
  float cameraOffsetXBottom = 0;  // deg, kinematics.cameraoffsetXbottom
  float cameraOffsetYBottom = 0;  // deg, kinematics.cameraoffsetYbottom
  float bodyPitchOffset = 0;      // deg, kinematics.bodyPitchOffset
  // ms, kinematics.joint_delay_ms: how much older a sensor frame's joint angles are than its
  // DCM stamp (the motor boards' read-back over the chest board's bus). Perception computes a
  // frame's kinematics from the angles at the frame's stamp plus this (JointHistory.hpp). 10 ms
  // is the realistic simulator profile's (utils/simulator/README.md, Profiles); the simulator
  // passes its own value. Calibrate a robot by sweeping the head over a line: the right delay
  // keeps the line still on the field.
  int jointDelayMs = 10;
  // kinematics.offsetsfile: where a calibration sent from Off-Nao is saved and read back at
  // start-up (CameraCalibration.hpp); "" = <config-dir>/<robot>-camera-offsets.cfg, "none" = never.
  std::string offsetsFile;
  // kinematics.torso: legs | imu | fused. Fused by default: on the whole-field tour it had the
  // smallest camera error and the best localisation on both simulator profiles
  // (utils/localisation/README.md, "The camera's tilt"); legs is the report's §4.3.
  TorsoTilt torsoTilt = TorsoTilt::Fused;
  // s, kinematics.imu_blend_s: fused's time constant (0..10; TorsoTiltFilter.hpp). 0.1 s had
  // the smallest camera pitch and roll error on the realistic simulator profile.
  double imuBlendS = 0.1;
  // kinematics.logfile: one CSV row per camera frame with the camera's pose both ways (legs and
  // IMU) and the IMU's angles, to compare with the simulator's --camera-truth ("" none).
  std::string logFile;

  CameraMountOffsets mountOffsets() const;  // in radians
  double bodyPitchOffsetRad() const;
};

void addKinematicsOptions(boost::program_options::options_description& desc);
// Throws std::invalid_argument naming the key if a value is not a finite angle within
// +-45 degrees (a calibration offset larger than that is a typo, not a mount error).
KinematicsConfig kinematicsConfig(const boost::program_options::variables_map& vm);

}  // namespace kinematics
