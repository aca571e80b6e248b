// ../shared/models/nao_v32.urdf for the kinematics tests: the joints (origin, axis, limits,
// mimic) and link inertias, read by the project's one URDF reader (utils/simulator/Urdf.hpp,
// issue 12), and a generic forward kinematics that walks the URDF tree. The walk shares no code
// with rs_kinematics, so comparing the two checks the hand-written chains against the model.
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

namespace urdf {

struct Joint {
  std::string name, type, parent, child;
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();  // metres, as in the file
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  double lower = 0, upper = 0, velocity = 0, effort = 0;
  std::string mimic;  // joint it follows (multiplier 1, offset 0 on the Nao)
};

struct Inertial {
  double mass = 0;                                    // kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // metres, link frame
};

struct Model {
  std::map<std::string, Joint> joints;        // by joint name
  std::map<std::string, Inertial> inertials;  // by link name
  std::map<std::string, std::string> parentJointOf;  // child link -> joint

  const Joint& joint(const std::string& name) const;
  // Pose of a link in the torso frame (mm) for joint values by name (missing: 0; mimic
  // joints follow their master).
  Eigen::Isometry3d linkInTorso(const std::string& link, const std::map<std::string, double>& q) const;
  // Centre of mass of every link with mass (mm, torso frame) and the total mass (kg).
  Eigen::Vector3d centreOfMass(const std::map<std::string, double>& q, double* totalMass = nullptr) const;
};

// The URDF at $RUNSWIFT_SHARED_DIR/models/nao_v32.urdf; throws std::runtime_error naming the
// path if it is missing or unreadable.
std::string modelPath();
Model load(const std::string& path);

}  // namespace urdf
