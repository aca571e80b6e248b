#include "Urdf.hpp"

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <fstream>
#include <set>
#include <sstream>
#include "utils/LoadFile.hpp"

namespace sim {

namespace pt = boost::property_tree;

namespace {

Vec3 parseVec3(const std::string& text, const std::string& where) {
  std::istringstream in(text);
  Vec3 v{};
  for (double& x : v)
    if (!(in >> x)) throw UrdfError(where + ": expected three numbers, found '" + text + "'");
  return v;
}

double number(const pt::ptree& attrs, const char* key, const std::string& where, bool required = true,
              double fallback = 0) {
  const auto v = attrs.get_optional<std::string>(key);
  if (!v) {
    if (required) throw UrdfError(where + ": missing attribute '" + key + "'");
    return fallback;
  }
  std::istringstream in(*v);
  double x = 0;
  if (!(in >> x)) throw UrdfError(where + ": attribute '" + key + "' is not a number: '" + *v + "'");
  return x;
}

Pose parseOrigin(const pt::ptree& element, const std::string& where, Vec3* rpyOut = nullptr) {
  Pose p;
  const auto origin = element.get_child_optional("origin.<xmlattr>");
  if (!origin) return p;
  if (auto xyz = origin->get_optional<std::string>("xyz")) p.p = parseVec3(*xyz, where + " origin xyz");
  if (auto rpy = origin->get_optional<std::string>("rpy")) {
    const Vec3 v = parseVec3(*rpy, where + " origin rpy");
    p.R = fromRpy(v);
    if (rpyOut) *rpyOut = v;
  }
  return p;
}

}  // namespace

const UrdfJoint* UrdfRobot::joint(const std::string& n) const {
  for (const UrdfJoint& j : joints)
    if (j.name == n) return &j;
  return nullptr;
}

std::vector<const UrdfJoint*> UrdfRobot::childJoints(const std::string& link) const {
  std::vector<const UrdfJoint*> out;
  for (const UrdfJoint& j : joints)
    if (j.parent == link) out.push_back(&j);
  return out;
}

double UrdfRobot::totalMass() const {
  double m = 0;
  for (const auto& entry : links)
    if (entry.second.inertial) m += entry.second.inertial->mass;
  return m;
}

UrdfRobot parseUrdf(const std::string& xmlText, const std::string& where) {
  pt::ptree tree;
  std::istringstream in(xmlText);
  try {
    pt::read_xml(in, tree);
  } catch (const pt::xml_parser_error& e) {
    throw UrdfError(where + ":" + std::to_string(e.line()) + ": malformed XML: " + e.message());
  }
  const auto robot = tree.get_child_optional("robot");
  if (!robot) throw UrdfError(where + ": no <robot> element");
  UrdfRobot out;
  out.name = robot->get<std::string>("<xmlattr>.name", "");
  for (const auto& [tag, element] : *robot) {
    if (tag == "link") {
      UrdfLink link;
      link.name = element.get<std::string>("<xmlattr>.name", "");
      const std::string at = where + ": link '" + link.name + "'";
      if (link.name.empty()) throw UrdfError(where + ": a <link> without a name");
      if (out.links.count(link.name)) throw UrdfError(at + " is defined twice");
      if (const auto inertial = element.get_child_optional("inertial")) {
        UrdfInertial i;
        const auto mass = inertial->get_child_optional("mass.<xmlattr>");
        const auto inertia = inertial->get_child_optional("inertia.<xmlattr>");
        if (!mass || !inertia) throw UrdfError(at + ": <inertial> needs <mass> and <inertia>");
        i.mass = number(*mass, "value", at + " mass");
        if (i.mass < 0) throw UrdfError(at + ": negative mass");
        i.origin = parseOrigin(*inertial, at + " inertial");
        i.ixx = number(*inertia, "ixx", at + " inertia");
        i.iyy = number(*inertia, "iyy", at + " inertia");
        i.izz = number(*inertia, "izz", at + " inertia");
        i.ixy = number(*inertia, "ixy", at + " inertia", false);
        i.ixz = number(*inertia, "ixz", at + " inertia", false);
        i.iyz = number(*inertia, "iyz", at + " inertia", false);
        link.inertial = i;
      }
      out.links.emplace(link.name, link);
    } else if (tag == "joint") {
      UrdfJoint j;
      j.name = element.get<std::string>("<xmlattr>.name", "");
      j.type = element.get<std::string>("<xmlattr>.type", "");
      const std::string at = where + ": joint '" + j.name + "'";
      if (j.name.empty()) throw UrdfError(where + ": a <joint> without a name");
      if (j.type.empty()) throw UrdfError(at + ": no type");
      j.parent = element.get<std::string>("parent.<xmlattr>.link", "");
      j.child = element.get<std::string>("child.<xmlattr>.link", "");
      if (j.parent.empty() || j.child.empty()) throw UrdfError(at + ": needs <parent link> and <child link>");
      j.origin = parseOrigin(element, at, &j.rpy);
      if (auto axis = element.get_optional<std::string>("axis.<xmlattr>.xyz")) {
        j.axis = parseVec3(*axis, at + " axis");
        const double n = norm(j.axis);
        if (j.type != "fixed") {
          if (n < 1e-9) throw UrdfError(at + ": zero axis");
          j.axis = scale(j.axis, 1 / n);
        }
      }
      if (const auto limit = element.get_child_optional("limit.<xmlattr>")) {
        j.hasLimit = true;
        j.lower = number(*limit, "lower", at + " limit", false);
        j.upper = number(*limit, "upper", at + " limit", false);
        j.effort = number(*limit, "effort", at + " limit", false);
        j.velocity = number(*limit, "velocity", at + " limit", false);
        if (j.lower > j.upper) throw UrdfError(at + ": limit lower > upper");
      }
      if (const auto mimic = element.get_optional<std::string>("mimic.<xmlattr>.joint")) {
        j.mimic = *mimic;
        if (j.mimic.empty()) throw UrdfError(at + ": <mimic> without a joint");
      }
      if (out.joint(j.name)) throw UrdfError(at + " is defined twice");
      out.joints.push_back(j);
    }
  }
  std::set<std::string> children;
  for (const UrdfJoint& j : out.joints) {
    const std::string at = where + ": joint '" + j.name + "'";
    if (!out.links.count(j.parent)) throw UrdfError(at + ": unknown parent link '" + j.parent + "'");
    if (!out.links.count(j.child)) throw UrdfError(at + ": unknown child link '" + j.child + "'");
    if (!children.insert(j.child).second) throw UrdfError(at + ": link '" + j.child + "' has two parents");
    if (!j.mimic.empty() && !out.joint(j.mimic)) throw UrdfError(at + ": mimics unknown joint '" + j.mimic + "'");
  }
  return out;
}

UrdfRobot loadUrdf(const std::string& path) {
  return rsfile::loadAs<UrdfError>(path, rsfile::kTextDataMaxBytes, "robot model", parseUrdf);
}

}  // namespace sim
