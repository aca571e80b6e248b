#include "Urdf.hpp"

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace urdf {

namespace pt = boost::property_tree;

namespace {

Eigen::Vector3d vec(const std::string& s) {
  std::istringstream in(s);
  Eigen::Vector3d v;
  in >> v.x() >> v.y() >> v.z();
  if (!in) throw std::runtime_error("URDF: bad vector '" + s + "'");
  return v;
}

// Attributes are parsed from their text rather than with get<double>: boost's optional path
// trips GCC's maybe-uninitialized warning under ASan (-Werror).
double attribute(const pt::ptree& node, const std::string& path, double fallback) {
  const auto text = node.get_optional<std::string>(path);
  if (!text) return fallback;
  std::istringstream in(*text);
  double v;
  in >> v;
  if (!in) throw std::runtime_error("URDF: bad number '" + *text + "' at " + path);
  return v;
}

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
  pt::ptree tree;
  try {
    pt::read_xml(path, tree);
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot read URDF " + path + ": " + e.what());
  }
  Model m;
  for (const auto& [tag, node] : tree.get_child("robot")) {
    if (tag == "joint") {
      Joint j;
      j.name = node.get<std::string>("<xmlattr>.name");
      j.type = node.get<std::string>("<xmlattr>.type");
      j.parent = node.get<std::string>("parent.<xmlattr>.link");
      j.child = node.get<std::string>("child.<xmlattr>.link");
      if (auto o = node.get_child_optional("origin")) {
        j.xyz = vec(o->get<std::string>("<xmlattr>.xyz", "0 0 0"));
        j.rpy = vec(o->get<std::string>("<xmlattr>.rpy", "0 0 0"));
      }
      if (auto a = node.get_child_optional("axis")) j.axis = vec(a->get<std::string>("<xmlattr>.xyz"));
      if (auto l = node.get_child_optional("limit")) {
        j.lower = attribute(*l, "<xmlattr>.lower", 0);
        j.upper = attribute(*l, "<xmlattr>.upper", 0);
        j.velocity = attribute(*l, "<xmlattr>.velocity", 0);
        j.effort = attribute(*l, "<xmlattr>.effort", 0);
      }
      if (auto mm = node.get_child_optional("mimic")) j.mimic = mm->get<std::string>("<xmlattr>.joint");
      m.parentJointOf[j.child] = j.name;
      m.joints[j.name] = j;
    } else if (tag == "link") {
      if (auto in = node.get_child_optional("inertial")) {
        Inertial i;
        i.mass = attribute(*in, "mass.<xmlattr>.value", -1);
        if (i.mass < 0) throw std::runtime_error("URDF: an inertial without a mass");
        if (auto o = in->get_child_optional("origin")) i.com = vec(o->get<std::string>("<xmlattr>.xyz"));
        m.inertials[node.get<std::string>("<xmlattr>.name")] = i;
      }
    }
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
