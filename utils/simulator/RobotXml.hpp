// One simulated Nao as MJCF, built from the URDF's masses, inertias and joint tree
// (../shared/models/nao_v32.urdf):
//  - the torso gets a free joint;
//  - the 21 body joints of body::Joints plus RHipYawPitch become hinges with the model's
//    limits, armature, damping and dry friction; RHipYawPitch is coupled to LHipYawPitch by an
//    equality constraint, because one motor drives both (§3.2, Appendix B);
//  - each of the 21 gets a position servo whose gains and torque limit the simulator scales
//    by stiffness at run time (see MotorModel.hpp);
//  - the wrist links are welded to the forearms, the finger links are dropped;
//  - the sensor frames (cameras, IMU, FSRs, sonars, soles) become sites, the cameras become
//    MuJoCo cameras looking along the frame's +x;
//  - collision and visual shapes are the simulator's own (Urdf.hpp says why), plus a team band.
// Every name is prefixed with robotPrefix(index), e.g. "r0/LKneePitch".
#pragma once

#include <string>

#include "SimConfig.hpp"
#include "Urdf.hpp"

namespace sim {

enum class Team { Red, Blue };

struct RobotXml {
  std::string body;       // inside <worldbody>
  std::string actuators;  // inside <actuator>
  std::string equality;   // inside <equality>
  std::string sensors;    // inside <sensor>
};

std::string robotPrefix(int index);

// Names inside one robot (prefix them with robotPrefix).
namespace robotnames {
inline constexpr const char* TORSO = "torso";
inline constexpr const char* HEAD = "Head";
inline constexpr const char* LEFT_FOOT_GEOM = "LFoot";
inline constexpr const char* RIGHT_FOOT_GEOM = "RFoot";
inline constexpr const char* LEFT_FOOT_BODY = "l_ankle";
inline constexpr const char* RIGHT_FOOT_BODY = "r_ankle";
inline constexpr const char* CAMERA_TOP = "CameraTop";
inline constexpr const char* CAMERA_BOTTOM = "CameraBottom";
inline constexpr const char* ACCELEROMETER = "accelerometer";
inline constexpr const char* GYROMETER = "gyrometer";
inline constexpr const char* ACCELEROMETER_SITE = "ImuTorsoAccelerometer_frame";
inline constexpr const char* GYROMETER_SITE = "ImuTorsoGyrometer_frame";
inline constexpr const char* LEFT_SONAR_SITE = "LSonar_frame";
inline constexpr const char* RIGHT_SONAR_SITE = "RSonar_frame";
inline constexpr const char* LEFT_SOLE_SITE = "l_sole";
inline constexpr const char* RIGHT_SOLE_SITE = "r_sole";
// FSR sites in body::Sensors order: front-left, front-right, rear-left, rear-right.
inline constexpr const char* LEFT_FSR_SITES[4] = {"LFsrFL_frame", "LFsrFR_frame", "LFsrRL_frame", "LFsrRR_frame"};
inline constexpr const char* RIGHT_FSR_SITES[4] = {"RFsrFL_frame", "RFsrFR_frame", "RFsrRL_frame", "RFsrRR_frame"};
inline constexpr const char* COUPLED_HIP = "RHipYawPitch";
}  // namespace robotnames

// Throws UrdfError if the model lacks a joint, link or frame the simulator needs.
RobotXml robotXml(const UrdfRobot& urdf, int index, Team team, const SimConfig& config);

// The servo's proportional gain at full stiffness for a joint of this stall torque (N m/rad).
double servoKp(const MotorConfig& motor, double effort);

}  // namespace sim
