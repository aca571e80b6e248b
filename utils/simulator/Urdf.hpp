// The parts of a URDF file the simulator builds a Nao from: links with their inertials and
// the joint tree. Visual and collision elements are not read: the V3.2 model's foot boxes sit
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
  Vec3 axis{1, 0, 0};
  bool hasLimit = false;
  double lower = 0, upper = 0;  // rad
  double effort = 0;            // N m
  double velocity = 0;          // rad/s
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
