// The Nao V3.2's geometry and masses, as numbers the robot can carry (it has no ../shared).
// Every value is copied from ../shared/models/nao_v32.urdf (Aldebaran's published model, via
// ros-naoqi nao_description) and converted to mm; tests/kinematics/UrdfConstantsTest.cpp parses
// the URDF and checks each one. Where the report's Appendix B numbers differ (tibia 102.74,
// hip 49.79 x 84.79 mm: the older V3 documentation, Eq B.2-B.7) the URDF wins, because it is
// the robot this project models (its soles are at (0, +-50, -333.01) mm).
//
// Frames follow the URDF: every joint first translates by its origin, then rotates about its
// axis; x forward, y left, z up, in the torso frame at the zero pose.
#pragma once

#include <array>
#include <cstddef>

namespace kinematics::model {

// --- Link offsets (mm), the URDF joint origins ---
inline constexpr double NECK_OFFSET_Z = 126.5;      // HeadYaw origin (0 0 0.1265)
inline constexpr double HIP_OFFSET_Y = 50.0;        // L/RHipYawPitch origin (0 +-0.05 -0.085)
inline constexpr double HIP_OFFSET_Z = 85.0;
inline constexpr double THIGH_LENGTH = 100.0;       // L/RKneePitch origin (0 0 -0.1)
inline constexpr double TIBIA_LENGTH = 102.9;       // L/RAnklePitch origin (0 0 -0.1029)
inline constexpr double FOOT_HEIGHT = 45.11;        // L/RLeg_effector_fixedjoint (0 0 -0.04511)
inline constexpr double SHOULDER_OFFSET_Y = 98.0;   // L/RShoulderPitch origin (0 +-0.098 0.1)
inline constexpr double SHOULDER_OFFSET_Z = 100.0;
inline constexpr double UPPER_ARM_LENGTH = 90.0;    // L/RElbowYaw origin (0.09 0 0)
inline constexpr double LOWER_ARM_LENGTH = 50.55;   // L/RWristYaw origin (0.05055 0 0)
inline constexpr double HAND_OFFSET_X = 58.0;       // L/RHand origin (0.058 0 -0.0159)
inline constexpr double HAND_OFFSET_Z = -15.9;

// The hip yaw-pitch axes are tilted 45 degrees in the coronal plane (§6.6.1): the URDF gives
// (0, 0.707106, -0.707106) for the left hip and (0, 0.707106, 0.707106) for the right.

// --- Cameras (mm, rad): fixed frames on the Head link (CameraTop/Bottom_sensor_fixedjoint).
// Camera frame: x along the optical axis, y left, z up (the URDF's Camera*_frame, not its
// *_optical_frame).
inline constexpr double TOP_CAMERA_X = 53.9;
inline constexpr double TOP_CAMERA_Z = 67.9;
inline constexpr double TOP_CAMERA_PITCH = 0.0;
inline constexpr double BOTTOM_CAMERA_X = 48.8;
inline constexpr double BOTTOM_CAMERA_Z = 23.81;
inline constexpr double BOTTOM_CAMERA_PITCH = 0.6981;  // 40 degrees down (Eq B.14)

// --- Masses (kg) and centres of mass (mm, in the link's own frame) ---
// The links the 21 body joints move. The URDF's 2-milligram placeholders (fingers, FSR and
// gripper frames, 5e-5 kg together) are left out.
enum Link : std::size_t {
  Torso,
  Neck,  // after HeadYaw
  Head,  // after HeadPitch
  LPelvis, LHip, LThigh, LTibia, LAnklePitch, LAnkle,  // after LHipYawPitch .. LAnkleRoll
  RPelvis, RHip, RThigh, RTibia, RAnklePitch, RAnkle,
  LShoulder, LBicep, LElbow, LForeArm, LWrist,  // after LShoulderPitch .. LWristYaw
  RShoulder, RBicep, RElbow, RForeArm, RWrist,
  NUM_LINKS
};

struct LinkInertia {
  const char* urdfName;
  double massKg;
  std::array<double, 3> comMm;  // in the link frame
};

inline constexpr std::array<LinkInertia, NUM_LINKS> links = {{
    {"torso", 1.02628, {-4.8, 0.0, 42.27}},
    {"Neck", 0.05959, {-0.03, 0.0, -25.73}},
    {"Head", 0.47672, {3.83, 0.0, 51.56}},
    {"LPelvis", 0.07244, {-7.17, -11.87, 27.05}},
    {"LHip", 0.1353, {-16.49, 0.29, -4.75}},
    {"LThigh", 0.39798, {1.31, 2.01, -53.86}},
    {"LTibia", 0.29714, {4.71, 2.1, -48.91}},
    {"LAnklePitch", 0.13892, {1.42, 0.28, 6.38}},
    {"l_ankle", 0.16304, {24.89, 3.3, -32.08}},
    {"RPelvis", 0.07244, {-7.17, 11.87, 27.05}},
    {"RHip", 0.1353, {-16.49, -0.29, -4.75}},
    {"RThigh", 0.39798, {1.31, -2.01, -53.86}},
    {"RTibia", 0.29714, {4.71, -2.1, -48.91}},
    {"RAnklePitch", 0.13892, {1.42, -0.28, 6.38}},
    {"r_ankle", 0.16304, {24.89, -3.3, -32.08}},
    {"LShoulder", 0.06984, {-1.78, -25.07, 0.19}},
    {"LBicep", 0.12166, {20.67, 3.88, 3.62}},
    {"LElbow", 0.05959, {-25.73, -0.01, -0.2}},
    {"LForeArm", 0.0377, {19.4, 3.04, 2.5}},
    {"l_wrist", 0.14314, {32.41, 2.68, -2.72}},
    {"RShoulder", 0.06984, {-1.78, 25.07, 0.19}},
    {"RBicep", 0.12166, {20.67, -3.88, 3.62}},
    {"RElbow", 0.05959, {-25.73, 0.01, -0.2}},
    {"RForeArm", 0.0377, {19.4, -3.04, 2.5}},
    {"r_wrist", 0.14314, {32.41, -2.68, -2.72}},
}};

inline constexpr double totalMassKg() {
  double m = 0;
  for (const auto& l : links) m += l.massKg;
  return m;
}

}  // namespace kinematics::model
