// The `kinematics` tool's JSON (kinematics_cli.cpp), through nlohmann (issue 12: the project's
// one JSON library; the hand-written writer this replaces did not escape strings). Keys keep
// the order they are added in; reals are rounded to a fixed number of decimals (mm to 3, rad
// and the rest to 6), as the tool always printed them; NaN and infinity print as null.
// Header-only, so the robot build's copy of the tool (cmake/RobotBuild.cmake) needs no new source.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "perception/kinematics/ForwardKinematics.hpp"
#include "perception/kinematics/LegIK.hpp"

namespace kinjson {

using Json = nlohmann::ordered_json;

inline Json fixed(double v, int decimals = 6) {
  if (!std::isfinite(v)) return nullptr;
  const double scale = std::pow(10.0, decimals);
  return std::round(v * scale) / scale;
}

inline Json vec3(double x, double y, double z, int decimals) {
  return Json::array({fixed(x, decimals), fixed(y, decimals), fixed(z, decimals)});
}

// {"position_mm": [x, y, z], "rpy_rad": [roll, pitch, yaw], "rotation": 3x3}
inline Json pose(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& R = t.linear();
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R(2, 1), R(2, 2)), yaw = std::atan2(R(1, 0), R(0, 0));
  Json rotation = Json::array();
  for (int i = 0; i < 3; ++i) rotation.push_back(vec3(R(i, 0), R(i, 1), R(i, 2), 6));
  return {{"position_mm", vec3(t.translation().x(), t.translation().y(), t.translation().z(), 3)},
          {"rpy_rad", vec3(roll, pitch, yaw, 6)},
          {"rotation", std::move(rotation)}};
}

// One leg's six angles by Aldebaran name; the right leg's HipYawPitch is the shared motor
// (§3.2), printed under the right leg's name.
inline Json legAngles(kinematics::Side side, const kinematics::LegAngles& a) {
  kinematics::JointAngles q{};
  kinematics::setLegAngles(side, a, q);
  using J = body::Joints::JointCode;
  const bool left = side == kinematics::Side::Left;
  const J js[] = {J::LHipYawPitch, left ? J::LHipRoll : J::RHipRoll, left ? J::LHipPitch : J::RHipPitch,
                  left ? J::LKneePitch : J::RKneePitch, left ? J::LAnklePitch : J::RAnklePitch,
                  left ? J::LAnkleRoll : J::RAnkleRoll};
  Json out = Json::object();
  for (int i = 0; i < 6; ++i) {
    std::string name(body::Joints::names[js[i]]);
    if (i == 0 && !left) name = "RHipYawPitch";
    out[name] = fixed(i == 0 ? a.hipYawPitch : q[js[i]]);
  }
  return out;
}

// One leg's IK result against its target; `message` is kinematics::describe()'s sentence.
inline Json legResult(kinematics::Side side, const kinematics::LegIKResult& r, const Eigen::Isometry3d& target,
                      std::string_view message) {
  Json solutions = Json::array();
  for (int k = 0; k < r.count; ++k) {
    const Eigen::Isometry3d reached = kinematics::soleInTorso(side, r.solutions[k]);
    solutions.push_back(
        {{"joints_rad", legAngles(side, r.solutions[k])},
         {"position_error_mm", fixed((reached.translation() - target.translation()).norm())},
         {"rotation_error_rad", fixed(Eigen::AngleAxisd(reached.linear().transpose() * target.linear()).angle())}});
  }
  Json out = {{"status", kinematics::ikStatusName(r.status)}, {"message", message}, {"solutions", std::move(solutions)}};
  if (r.status == kinematics::IKStatus::OutsideJointLimits) out["out_of_limits_joints_rad"] = legAngles(side, r.outOfLimits);
  return out;
}

// Indented two spaces, one value a line; bytes that are not UTF-8 are replaced, never thrown on.
inline std::string dump(const Json& j) { return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n"; }

}  // namespace kinjson
