#include "RobotXml.hpp"

#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "MjcfText.hpp"
#include "types/body.hpp"

namespace sim {

using namespace mjcf;

namespace {

// Links lighter than this (sensor frames of 2 mg, the grippers) carry no body of their own.
constexpr double MIN_BODY_MASS = 1e-3;  // kg

// The Nao V3's shapes, in each link's frame (metres). Sizes follow the robot's outline
// closely enough for falls, kicks and cameras; the cameras sit just outside the head sphere
// so they never look through it.
struct Shape {
  const char* name;  // suffix of the geom name, "" for unnamed
  const char* type;  // box, sphere, capsule
  Vec3 pos;          // box/sphere centre, or capsule start
  Vec3 size;         // box half sizes, sphere {r}, capsule {r}
  Vec3 to;           // capsule end
  const char* material;
};

std::vector<Shape> shapesOf(const std::string& link) {
  static const std::map<std::string, std::vector<Shape>> table = {
      {"torso", {{"chest", "box", {-0.008, 0, 0.018}, {0.05, 0.068, 0.088}, {}, "robot_body"}}},
      {"Head", {{"head", "sphere", {0, 0, 0.058}, {0.05, 0, 0}, {}, "robot_body"}}},
      {"LShoulder", {{"", "sphere", {0, 0, 0}, {0.024, 0, 0}, {}, "robot_joint"}}},
      {"RShoulder", {{"", "sphere", {0, 0, 0}, {0.024, 0, 0}, {}, "robot_joint"}}},
      {"LBicep", {{"", "capsule", {0.015, 0, 0}, {0.022, 0, 0}, {0.075, 0, 0}, "robot_body"}}},
      {"RBicep", {{"", "capsule", {0.015, 0, 0}, {0.022, 0, 0}, {0.075, 0, 0}, "robot_body"}}},
      {"LForeArm", {{"", "capsule", {0, 0, 0}, {0.02, 0, 0}, {0.045, 0, 0}, "robot_body"}}},
      {"RForeArm", {{"", "capsule", {0, 0, 0}, {0.02, 0, 0}, {0.045, 0, 0}, "robot_body"}}},
      {"l_wrist", {{"", "capsule", {0.005, 0, 0}, {0.022, 0, 0}, {0.055, 0, -0.005}, "robot_joint"}}},
      {"r_wrist", {{"", "capsule", {0.005, 0, 0}, {0.022, 0, 0}, {0.055, 0, -0.005}, "robot_joint"}}},
      {"LThigh", {{"", "capsule", {0, 0, -0.02}, {0.033, 0, 0}, {0, 0, -0.08}, "robot_body"}}},
      {"RThigh", {{"", "capsule", {0, 0, -0.02}, {0.033, 0, 0}, {0, 0, -0.08}, "robot_body"}}},
      {"LTibia", {{"", "capsule", {0, 0, -0.015}, {0.03, 0, 0}, {0, 0, -0.085}, "robot_body"}}},
      {"RTibia", {{"", "capsule", {0, 0, -0.015}, {0.03, 0, 0}, {0, 0, -0.085}, "robot_body"}}},
      // The soles: 160 x 88 mm, bottom face on the sole frame (45.11 mm below the ankle),
      // shifted outwards as the FSR layout is.
      {"l_ankle", {{"LFoot", "box", {0.02, 0.004, -0.03511}, {0.08, 0.044, 0.01}, {}, "robot_body"}}},
      {"r_ankle", {{"RFoot", "box", {0.02, -0.004, -0.03511}, {0.08, 0.044, 0.01}, {}, "robot_body"}}},
  };
  const auto it = table.find(link);
  return it == table.end() ? std::vector<Shape>{} : it->second;
}

// The camera looks along -z with +y up in MuJoCo; the Nao's camera frames look along +x with
// +z up. Columns: the MuJoCo camera's axes in the Nao frame.
const Mat3 CAMERA_AXES = {0, 0, -1, -1, 0, 0, 0, 1, 0};

struct Builder {
  const UrdfRobot& urdf;
  const SimConfig& config;
  std::string prefix;
  int index;
  Team team;
  std::set<std::string> actuated;  // the 21 plus the coupled hip
  std::set<std::string> seenSites;
  std::ostringstream body, actuators;

  std::string collisionAttrs(double friction) const {
    return " contype=\"" + std::to_string(robotBit(index)) + "\" conaffinity=\"" +
           std::to_string(robotAffinity(index)) + "\" group=\"" + std::to_string(GROUP_ROBOT) +
           "\" condim=\"3\" friction=\"" + num(friction) + " 0.005 0.0001\"";
  }

  double subtreeMass(const std::string& link) const {
    const UrdfLink& l = urdf.links.at(link);
    double m = l.inertial ? l.inertial->mass : 0;
    for (const UrdfJoint* j : urdf.childJoints(link)) m += subtreeMass(j->child);
    return m;
  }

  void inertial(std::ostream& o, const std::string& link, const std::string& indent) const {
    const UrdfLink& l = urdf.links.at(link);
    if (!l.inertial || l.inertial->mass < MIN_BODY_MASS) return;
    const UrdfInertial& i = *l.inertial;
    // Rotate the tensor into the link frame: MuJoCo's fullinertia is in the body frame.
    const Mat3 I = {i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz};
    const Mat3 Ib = mul(i.origin.R, mul(I, transpose(i.origin.R)));
    o << indent << "<inertial pos=\"" << vec(i.origin.p) << "\" mass=\"" << num(i.mass) << "\" fullinertia=\""
      << nums({Ib[0], Ib[4], Ib[8], Ib[1], Ib[2], Ib[5]}) << "\"/>\n";
  }

  void geoms(std::ostream& o, const std::string& link, const std::string& indent) const {
    for (const Shape& s : shapesOf(link)) {
      const bool foot = std::string(s.type) == "box" && (link == "l_ankle" || link == "r_ankle");
      o << indent << "<geom";
      if (*s.name) o << " name=\"" << prefix << s.name << "\"";
      o << " type=\"" << s.type << "\" material=\"" << s.material << "\"";
      if (std::string(s.type) == "capsule")
        o << " size=\"" << num(s.size[0]) << "\" fromto=\"" << vec(s.pos) << ' ' << vec(s.to) << "\"";
      else if (std::string(s.type) == "sphere")
        o << " size=\"" << num(s.size[0]) << "\" pos=\"" << vec(s.pos) << "\"";
      else
        o << " size=\"" << vec(s.size) << "\" pos=\"" << vec(s.pos) << "\"";
      // Shapes carry no mass: the URDF's inertials are the Nao's.
      o << " mass=\"0\"" << collisionAttrs(foot ? config.robot.footFriction : config.robot.bodyFriction) << "/>\n";
    }
    if (link == "torso") {
      // The team band round the waist (§3.2: pink for red, blue for blue), visual only.
      o << indent << "<geom name=\"" << prefix << "band\" type=\"box\" material=\""
        << (team == Team::Red ? "red_band" : "blue_band") << "\" pos=\"-0.008 0 -0.045\" size=\"0.053 0.071 0.02\""
        << " mass=\"0\" contype=\"0\" conaffinity=\"0\" group=\"" << GROUP_ROBOT << "\"/>\n";
    }
  }

  // Sensor frames hang off their links through fixed joints, sometimes in chains.
  void sites(std::ostream& o, const std::string& link, const Pose& toBody, const std::string& indent) {
    for (const UrdfJoint* j : urdf.childJoints(link)) {
      if (j->type != "fixed") continue;
      const Pose pose = compose(toBody, j->origin);
      if (seenSites.insert(j->child).second)
        o << indent << "<site name=\"" << prefix << j->child << "\" pos=\"" << vec(pose.p) << "\" quat=\""
          << quat(pose.R) << "\" size=\"0.005\" group=\"5\"/>\n";
      if (j->child == "CameraTop_frame" || j->child == "CameraBottom_frame") camera(o, j->child, pose, indent);
      sites(o, j->child, pose, indent);
    }
  }

  void camera(std::ostream& o, const std::string& frame, const Pose& pose, const std::string& indent) const {
    const CameraConfig& c = config.camera;
    const double hfov = c.hfovDeg * M_PI / 180;
    const double fovy = 2 * std::atan(std::tan(hfov / 2) * c.height / c.width) * 180 / M_PI;
    const std::string name = frame == "CameraTop_frame" ? robotnames::CAMERA_TOP : robotnames::CAMERA_BOTTOM;
    o << indent << "<camera name=\"" << prefix << name << "\" pos=\"" << vec(pose.p) << "\" quat=\""
      << quat(mul(pose.R, CAMERA_AXES)) << "\" fovy=\"" << num(fovy) << "\"/>\n";
  }

  void link(const std::string& name, const UrdfJoint* via, int depth) {
    const std::string indent(4 + 2 * depth, ' ');
    const std::string in = indent + "  ";
    body << indent << "<body name=\"" << prefix << name << "\"";
    if (via) body << " pos=\"" << vec(via->origin.p) << "\" quat=\"" << quat(via->origin.R) << "\"";
    // Robots start apart, off the field, so the model never holds them overlapping; SimWorld
    // places them before the first step.
    else body << " pos=\"" << nums({index * 1.0, -20.0, 0.4}) << "\"";
    body << ">\n";
    if (!via) {
      body << in << "<freejoint name=\"" << prefix << "root\"/>\n";
    } else if (actuated.count(via->name)) {
      const RobotModelConfig& r = config.robot;
      body << in << "<joint name=\"" << prefix << via->name << "\" type=\"hinge\" axis=\"" << vec(via->axis)
           << "\" limited=\"true\" range=\"" << nums({via->lower, via->upper}) << "\" armature=\""
           << num(r.armature) << "\" damping=\"" << num(r.damping) << "\" frictionloss=\"" << num(r.frictionLoss)
           << "\"/>\n";
    }  // else: welded (the wrists)
    inertial(body, name, in);
    geoms(body, name, in);
    sites(body, name, Pose{}, in);
    for (const UrdfJoint* j : urdf.childJoints(name)) {
      if (j->type == "fixed") continue;
      if (actuated.count(j->name) || subtreeMass(j->child) >= MIN_BODY_MASS) link(j->child, j, depth + 1);
      // else: the fingers and grippers, massless in the model, are left out
    }
    body << indent << "</body>\n";
  }
};

}  // namespace

std::string robotPrefix(int index) { return "r" + std::to_string(index) + "/"; }

double servoKp(const MotorConfig& motor, double effort) { return effort / motor.saturationError; }

RobotXml robotXml(const UrdfRobot& urdf, int index, Team team, const SimConfig& config) {
  Builder b{urdf, config, robotPrefix(index), index, team, {}, {}, {}, {}};
  for (std::string_view n : body::Joints::names) b.actuated.insert(std::string(n));
  b.actuated.insert(robotnames::COUPLED_HIP);
  for (const std::string& j : b.actuated) {
    const UrdfJoint* joint = urdf.joint(j);
    if (!joint) throw UrdfError("robot model '" + urdf.name + "' has no joint '" + j + "'");
    if (joint->type != "revolute" || !joint->hasLimit || joint->effort <= 0 || joint->velocity <= 0)
      throw UrdfError("robot model joint '" + j + "' must be revolute with lower, upper, effort and velocity limits");
  }
  if (!urdf.links.count(robotnames::TORSO)) throw UrdfError("robot model has no 'torso' link");
  b.link(robotnames::TORSO, nullptr, 0);

  for (const char* site : {robotnames::ACCELEROMETER_SITE, robotnames::GYROMETER_SITE, robotnames::LEFT_SONAR_SITE,
                           robotnames::RIGHT_SONAR_SITE, robotnames::LEFT_SOLE_SITE, robotnames::RIGHT_SOLE_SITE,
                           "CameraTop_frame", "CameraBottom_frame"})
    if (!b.seenSites.count(site)) throw UrdfError(std::string("robot model has no frame '") + site + "'");
  for (int i = 0; i < 4; ++i)
    for (const char* site : {robotnames::LEFT_FSR_SITES[i], robotnames::RIGHT_FSR_SITES[i]})
      if (!b.seenSites.count(site)) throw UrdfError(std::string("robot model has no frame '") + site + "'");

  RobotXml out;
  out.body = b.body.str();
  std::ostringstream act, eq, sens;
  for (std::string_view n : body::Joints::names) {
    const UrdfJoint& j = *urdf.joint(std::string(n));
    const double kp = servoKp(config.motor, j.effort);
    act << "    <general name=\"" << b.prefix << n << "\" joint=\"" << b.prefix << n
        << "\" gaintype=\"fixed\" biastype=\"affine\" gainprm=\"" << num(kp) << "\" biasprm=\""
        << nums({0, -kp, -kp * config.motor.dampingRatio}) << "\" ctrllimited=\"true\" ctrlrange=\""
        << nums({j.lower, j.upper}) << "\" forcelimited=\"true\" forcerange=\"" << nums({-j.effort, j.effort})
        << "\"/>\n";
  }
  // One motor, two joints: RHipYawPitch follows LHipYawPitch.
  eq << "    <joint name=\"" << b.prefix << "hip_coupling\" joint1=\"" << b.prefix << robotnames::COUPLED_HIP
     << "\" joint2=\"" << b.prefix << "LHipYawPitch\" polycoef=\"0 1 0 0 0\" solref=\"0.005 1\"/>\n";
  sens << "    <accelerometer name=\"" << b.prefix << robotnames::ACCELEROMETER << "\" site=\"" << b.prefix
       << robotnames::ACCELEROMETER_SITE << "\"/>\n";
  sens << "    <gyro name=\"" << b.prefix << robotnames::GYROMETER << "\" site=\"" << b.prefix
       << robotnames::GYROMETER_SITE << "\"/>\n";
  out.actuators = act.str();
  out.equality = eq.str();
  out.sensors = sens.str();
  return out;
}

}  // namespace sim
