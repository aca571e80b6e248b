// The project's one URDF reader (issue 12): the parts of a URDF file the simulator builds a Nao
// from, links with their inertials and the joint tree, which the kinematics tests also read
// (tests/kinematics/Urdf.hpp walks it with its own forward kinematics). Library sim_urdf: no
// MuJoCo, so the robot build's tests link it too. Visual and collision elements are not read: the V3.2 model's foot boxes sit
// at the ankle rather than the sole, so the simulator gives the Nao its own shapes.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "Pose.hpp"

namespace sim {

struct UrdfInertial {
  double mass = 0;  // kg
  Pose origin;      // of the centre of mass and inertia axes, in the link frame
  double ixx = 0, iyy = 0, izz = 0, ixy = 0, ixz = 0, iyz = 0;  // kg m^2
};

struct UrdfLink {
  std::string name;
  std::optional<UrdfInertial> inertial;
};

struct UrdfJoint {
  std::string name;
  std::string type;  // revolute, continuous, prismatic, fixed, ...
  std::string parent, child;
  Pose origin;       // child frame in the parent link's frame
  Vec3 rpy{0, 0, 0};  // origin's rotation as the file writes it (rad), for readers that want it
  Vec3 axis{1, 0, 0};  // unit length (except for fixed joints)
  bool hasLimit = false;
  double lower = 0, upper = 0;  // rad
  double effort = 0;            // N m
  double velocity = 0;          // rad/s
  std::string mimic;            // the joint this one follows, or empty (the Nao's RHipYawPitch)
};

struct UrdfRobot {
  std::string name;
  std::map<std::string, UrdfLink> links;
  std::vector<UrdfJoint> joints;

  const UrdfJoint* joint(const std::string& name) const;
  std::vector<const UrdfJoint*> childJoints(const std::string& link) const;
  double totalMass() const;
};

class UrdfError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws UrdfError naming the file and the element at fault.
UrdfRobot loadUrdf(const std::string& path);
UrdfRobot parseUrdf(const std::string& xmlText, const std::string& where);

}  // namespace sim
