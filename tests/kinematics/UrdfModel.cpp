#include "UrdfModel.hpp"

#include <cstdlib>
#include <stdexcept>

#include "Urdf.hpp"  // utils/simulator's: the project's one URDF reader (sim_urdf)

namespace urdf {

namespace {

Eigen::Vector3d eigen(const sim::Vec3& v) { return {v[0], v[1], v[2]}; }

Eigen::Matrix3d rpyMatrix(const Eigen::Vector3d& rpy) {
  // URDF: fixed-axis roll, pitch, yaw = Rz(yaw) Ry(pitch) Rx(roll).
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace

std::string modelPath() {
  const char* dir = std::getenv("RUNSWIFT_SHARED_DIR");
  if (!dir) throw std::runtime_error("RUNSWIFT_SHARED_DIR is not set (ctest sets it)");
  return std::string(dir) + "/models/nao_v32.urdf";
}

Model load(const std::string& path) {
  const sim::UrdfRobot robot = sim::loadUrdf(path);  // throws naming the file and element
  Model m;
  for (const sim::UrdfJoint& u : robot.joints) {
    Joint j;
    j.name = u.name;
    j.type = u.type;
    j.parent = u.parent;
    j.child = u.child;
    j.xyz = eigen(u.origin.p);
    j.rpy = eigen(u.rpy);
    j.axis = eigen(u.axis);
    j.lower = u.lower;
    j.upper = u.upper;
    j.velocity = u.velocity;
    j.effort = u.effort;
    j.mimic = u.mimic;
    m.parentJointOf[j.child] = j.name;
    m.joints[j.name] = j;
  }
  for (const auto& [name, link] : robot.links) {
    if (!link.inertial) continue;
    Inertial i;
    i.mass = link.inertial->mass;
    i.com = eigen(link.inertial->origin.p);
    m.inertials[name] = i;
  }
  if (m.joints.empty()) throw std::runtime_error("URDF " + path + " has no joints");
  return m;
}

const Joint& Model::joint(const std::string& name) const {
  auto it = joints.find(name);
  if (it == joints.end()) throw std::runtime_error("URDF has no joint " + name);
  return it->second;
}

Eigen::Isometry3d Model::linkInTorso(const std::string& link,
                                     const std::map<std::string, double>& q) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  std::string current = link;
  while (current != "torso") {
    auto it = parentJointOf.find(current);
    if (it == parentJointOf.end()) throw std::runtime_error("URDF link " + current + " has no path to torso");
    const Joint& j = joints.at(it->second);
    Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
    step.translation() = 1000.0 * j.xyz;
    step.linear() = rpyMatrix(j.rpy);
    if (j.type == "revolute" || j.type == "continuous") {
      const std::string& master = j.mimic.empty() ? j.name : j.mimic;
      auto v = q.find(master);
      const double angle = v == q.end() ? 0.0 : v->second;
      step.linear() = step.linear() * Eigen::AngleAxisd(angle, j.axis.normalized()).toRotationMatrix();
    }
    t = step * t;
    current = j.parent;
  }
  return t;
}

Eigen::Vector3d Model::centreOfMass(const std::map<std::string, double>& q, double* totalMass) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mass = 0;
  for (const auto& [link, in] : inertials) {
    sum += in.mass * (linkInTorso(link, q) * (1000.0 * in.com));
    mass += in.mass;
  }
  if (totalMass) *totalMass = mass;
  return sum / mass;
}

}  // namespace urdf
