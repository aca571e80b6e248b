// The Perception thread's kinematics stage (§4.3): once per camera frame, from the joint
// angles and foot sensors, the chain support foot -> leg -> torso -> neck -> camera, combined
// with the support-foot -> robot-relative transform (Appendix A.2) and cached for vision as
// plain data: both cameras' CameraGeometry (pose, horizon, body exclusion), the soles, the
// torso and the centre of mass, all robot-relative.
//
// §4.3 assumes the support foot is flat on the ground; if it is tilted "all of the calculations
// fall apart". With kinematics.torso=imu the inertial unit's torso roll and pitch replace the
// legs' (KinematicsConfig.hpp, TorsoTilt): the leg chain then gives only the torso's yaw and
// where the support sole stands.
#pragma once

#include <array>

#include "perception/kinematics/CameraGeometry.hpp"
#include "perception/kinematics/CameraIntrinsics.hpp"
#include "perception/kinematics/KinematicsConfig.hpp"
#include "perception/kinematics/RobotGeometry.hpp"
#include "types/SensorValues.hpp"
#include "types/body.hpp"

namespace kinematics {

// §4.3: the foot whose four FSRs sum higher carries the robot; on a tie (standing, or both
// unloaded) the left, since either is then flat.
SupportFoot supportFootFromFsrs(const SensorValues& s);

// The torso's {roll, pitch} over the ground (rad; the Z-Y-X Euler angles, as InertialAngleX/Y).
std::array<float, 2> rollPitchOf(const RigidTransform& torsoToRobot);

struct LegChain;  // LegChain.hpp (Eigen): this header stays plain for the blackboard's readers

class Kinematics {
 public:
  // Throws std::invalid_argument on intrinsics it cannot hold (width 1..MAX_WIDTH, height
  // 1..65535, field of view in (0, 180) degrees).
  explicit Kinematics(const KinematicsConfig& config = {}, const CameraIntrinsics& top = {},
                      const CameraIntrinsics& bottom = {});

  // Everything for one frame. Angles in body::Joints order (rad). `imuTilt`, the inertial
  // unit's torso {roll, pitch} (InertialAngleX/Y, rad), is used if given and the config says
  // kinematics.torso=imu; `tilt` overrides the config's choice. Fused needs a filter over
  // frames, which the Perception stage keeps (PerceptionStages.cpp): it takes the legs' tilt
  // from legChain() and gives the filtered tilt to geometry(). Called alone with Fused, this
  // uses the legs.
  void update(const std::array<float, body::Joints::NUM>& joints, SupportFoot support,
              RobotGeometry& out, const std::array<float, 2>* imuTilt = nullptr) const;
  void update(const std::array<float, body::Joints::NUM>& joints, SupportFoot support,
              RobotGeometry& out, const std::array<float, 2>* imuTilt, TorsoTilt tilt) const;
  RobotGeometry update(const SensorValues& sensors) const;

  // The two halves of update(): the leg chain, then everything published from it. `tilt`, the
  // torso's {roll, pitch} over the ground (rad), replaces the legs' if given and finite; null:
  // the legs'. update(..., tilt) is geometry(legChain(...), TorsoTilt::Imu ? imuTilt : null).
  LegChain legChain(const std::array<float, body::Joints::NUM>& joints, SupportFoot support) const;
  void geometry(const LegChain& chain, const std::array<float, 2>* tilt, RobotGeometry& out) const;
  // One camera's pose alone (robot-relative), as geometry() would give it: for the stage's log.
  RigidTransform cameraToRobot(const LegChain& chain, Camera c, const std::array<float, 2>* tilt) const;

  const KinematicsConfig& config() const { return config_; }
  const CameraIntrinsics& intrinsics(Camera c) const { return intrinsics_[static_cast<int>(c)]; }

 private:
  KinematicsConfig config_;
  std::array<CameraIntrinsics, 2> intrinsics_;
};

}  // namespace kinematics
