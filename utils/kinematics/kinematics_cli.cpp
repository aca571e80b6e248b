// kinematics: the Nao's forward and inverse kinematics from the command line, as JSON, for a
// team checking a robot and for tests.
//
//   kinematics fk [NAME=RAD ...] [--support left|right] [--kinematics.KEY=DEG ...]
//       Joint angles by Aldebaran name and sign (rad; unnamed joints are 0). Prints the torso-
//       frame poses of both soles, both hands, the head and both cameras, the centre of mass,
//       each camera relative to each sole, and the robot-relative camera geometry (Appendix
//       A.2) for the support foot (default left).
//   kinematics ik [--left X,Y,Z,ROLL,PITCH,YAW] [--right X,Y,Z,ROLL,PITCH,YAW]
//       Sole poses in the torso frame (mm, rad; rotation Rz(yaw) Ry(pitch) Rx(roll)). Prints
//       each leg's exact solutions with its own HipYawPitch and, given both feet, the solution
//       with the one shared HipYawPitch motor (§6.6.1).
//
// Poses print as {"position_mm": [x, y, z], "rpy_rad": [roll, pitch, yaw], "rotation": 3x3}.
// Exit status: 0 done, 2 bad command line, 3 an IK target is unreachable.
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "KinematicsJson.hpp"
#include "perception/kinematics/ForwardKinematics.hpp"
#include "perception/kinematics/Kinematics.hpp"
#include "perception/kinematics/LegIK.hpp"

using namespace kinematics;
namespace po = boost::program_options;

namespace {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* USAGE =
    "usage: kinematics fk [NAME=RAD ...] [--support left|right] [--kinematics.KEY=DEG ...]\n"
    "       kinematics ik [--left X,Y,Z,ROLL,PITCH,YAW] [--right X,Y,Z,ROLL,PITCH,YAW]\n"
    "Joint names are Aldebaran's (HeadYaw, LHipPitch, ...); angles in radians; sole poses in\n"
    "the torso frame in mm and radians. See the source header for the JSON printed.\n";

double parseNumber(const std::string& s, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end || !std::isfinite(v)) throw UsageError(what + ": '" + s + "' is not a number");
  return v;
}

Eigen::Isometry3d parsePose(const std::string& s, const std::string& what) {
  std::vector<double> v;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');) v.push_back(parseNumber(item, what));
  if (v.size() != 6) throw UsageError(what + " wants X,Y,Z,ROLL,PITCH,YAW (mm and rad), got '" + s + "'");
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  t.linear() = rotZ(v[5]) * rotY(v[4]) * rotX(v[3]);
  return t;
}

int runFk(const std::vector<std::string>& args) {
  JointAngles q{};
  std::vector<bool> set(body::Joints::NUM, false);
  std::optional<double> rightHyp;
  SupportFoot support = SupportFoot::Left;
  std::vector<std::string> kinOpts;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--support") {
      if (i + 1 >= args.size()) throw UsageError("--support needs left or right");
      const std::string v = args[++i];
      if (v == "left") support = SupportFoot::Left;
      else if (v == "right") support = SupportFoot::Right;
      else throw UsageError("--support: '" + v + "' is neither left nor right");
    } else if (a.rfind("--kinematics.", 0) == 0) {
      kinOpts.push_back(a);
      if (a.find('=') == std::string::npos) {
        if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
        kinOpts.push_back(args[++i]);
      }
    } else if (a.find('=') != std::string::npos && a[0] != '-') {
      const std::string name = a.substr(0, a.find('=')), value = a.substr(a.find('=') + 1);
      const double v = parseNumber(value, name);
      if (name == "RHipYawPitch") {  // one motor with LHipYawPitch (§3.2)
        rightHyp = v;
        continue;
      }
      const auto j = body::Joints::fromName(name);
      if (!j) throw UsageError("'" + name + "' is not a joint name (HeadYaw, HeadPitch, LShoulderPitch, ...)");
      if (set[*j]) throw UsageError(name + " given twice");
      q[*j] = static_cast<float>(v);
      set[*j] = true;
      const auto& lim = body::Joints::limits[*j];
      if (v < lim.min - 1e-4 || v > lim.max + 1e-4)
        std::fprintf(stderr, "kinematics: warning: %s = %g is outside its range %.4f..%.4f\n", name.c_str(), v,
                     lim.min, lim.max);
    } else {
      throw UsageError("unexpected argument '" + a + "'");
    }
  }
  if (rightHyp) {
    if (set[body::Joints::LHipYawPitch] && std::abs(*rightHyp - q[body::Joints::LHipYawPitch]) > 1e-6)
      throw UsageError("RHipYawPitch and LHipYawPitch are one motor and cannot differ");
    q[body::Joints::LHipYawPitch] = static_cast<float>(*rightHyp);
  }
  po::options_description desc;
  addKinematicsOptions(desc);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(kinOpts).options(desc).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw UsageError(e.what());
  }
  const KinematicsConfig config = kinematicsConfig(vm);
  const BodyPose body = forwardKinematics(q, config.mountOffsets());
  RobotGeometry geo;
  Kinematics(config).update(q, support, geo);

  using kinjson::fixed;
  using kinjson::pose;
  using kinjson::vec3;
  kinjson::Json out = kinjson::Json::object();
  kinjson::Json& joints = out["joints_rad"] = kinjson::Json::object();
  for (std::size_t i = 0; i < body::Joints::NUM; ++i) joints[std::string(body::Joints::names[i])] = fixed(q[i]);
  out["torso_frame"] = {{"left_sole", pose(body.soleOf(Side::Left))},
                        {"right_sole", pose(body.soleOf(Side::Right))},
                        {"left_hand", pose(body.handOf(Side::Left))},
                        {"right_hand", pose(body.handOf(Side::Right))},
                        {"head", pose(body.head())},
                        {"top_camera", pose(body.cameraOf(Camera::Top))},
                        {"bottom_camera", pose(body.cameraOf(Camera::Bottom))}};
  const Eigen::Vector3d com = centreOfMass(body);
  out["centre_of_mass_mm"] = vec3(com.x(), com.y(), com.z(), 3);
  out["mass_kg"] = fixed(model::totalMassKg(), 5);
  kinjson::Json& fromSole = out["camera_from_sole"] = kinjson::Json::object();
  for (Side s : BOTH_SIDES) {
    const Eigen::Isometry3d inv = body.soleOf(s).inverse();
    fromSole[std::string(sideName(s)) + "_sole"] = {{"top_camera", pose(inv * body.cameraOf(Camera::Top))},
                                                    {"bottom_camera", pose(inv * body.cameraOf(Camera::Bottom))}};
  }
  kinjson::Json& rel = out["robot_relative"] = kinjson::Json::object();
  rel["support_foot"] = support == SupportFoot::Left ? "left" : "right";
  rel["centre_of_mass_mm"] = vec3(geo.centreOfMass.x, geo.centreOfMass.y, geo.centreOfMass.z, 3);
  for (Camera c : {Camera::Top, Camera::Bottom}) {
    const CameraGeometry& g = geo.cameraOf(c);
    int bodyColumns = 0;
    for (int u = 0; u < g.intrinsics.width; ++u) bodyColumns += g.bodyRow[u] < g.intrinsics.height;
    rel[std::string(cameraName(c)) + "_camera"] = {
        {"pose", pose(toEigen(g.cameraToRobot))},
        {"height_mm", fixed(g.heightMm(), 3)},
        {"pitch_rad", fixed(g.pitchRad())},
        {"horizon",
         {{"exists", g.horizon.exists}, {"left_row", fixed(g.horizon.leftRow, 3)}, {"right_row", fixed(g.horizon.rightRow, 3)}}},
        {"body_columns", bodyColumns}};
  }
  std::fputs(kinjson::dump(out).c_str(), stdout);
  return 0;
}

int runIk(const std::vector<std::string>& args) {
  std::optional<Eigen::Isometry3d> left, right;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    std::string value;
    std::string key = a;
    if (a.find('=') != std::string::npos) {
      key = a.substr(0, a.find('='));
      value = a.substr(a.find('=') + 1);
    } else if (a == "--left" || a == "--right") {
      if (i + 1 >= args.size()) throw UsageError(a + " needs X,Y,Z,ROLL,PITCH,YAW");
      value = args[++i];
    }
    if (key == "--left") left = parsePose(value, "--left");
    else if (key == "--right") right = parsePose(value, "--right");
    else throw UsageError("unexpected argument '" + a + "'");
  }
  if (!left && !right) throw UsageError("ik needs --left and/or --right");
  bool reachable = true;
  kinjson::Json out = kinjson::Json::object();
  for (Side s : BOTH_SIDES) {
    const auto& t = s == Side::Left ? left : right;
    if (!t) continue;
    const LegIKResult r = solveLeg(s, *t);
    reachable &= r.ok();
    out[sideName(s)] = kinjson::legResult(s, r, *t, describe(s, r));
  }
  if (left && right) {
    const LegsIKResult r = solveLegs(*left, *right);
    reachable &= r.ok();
    out["shared_hip_yaw_pitch"] = {
        {"status", ikStatusName(r.status)},
        {"hip_yaw_pitch_rad", kinjson::fixed(r.hipYawPitch)},
        {"iterations", r.iterations},
        {"left", kinjson::legResult(Side::Left, r.leg[0], *left, describe(Side::Left, r.leg[0]))},
        {"left_yaw_error_rad", kinjson::fixed(r.leg[0].yawErrorRad)},
        {"right", kinjson::legResult(Side::Right, r.leg[1], *right, describe(Side::Right, r.leg[1]))},
        {"right_yaw_error_rad", kinjson::fixed(r.leg[1].yawErrorRad)}};
  }
  std::fputs(kinjson::dump(out).c_str(), stdout);
  return reachable ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2) throw UsageError("no command (fk or ik)");
    const std::string cmd = argv[1];
    if (cmd == "-h" || cmd == "--help" || cmd == "help") {
      std::fputs(USAGE, stdout);
      return 0;
    }
    const std::vector<std::string> args(argv + 2, argv + argc);
    for (const auto& a : args)
      if (a == "-h" || a == "--help") {
        std::fputs(USAGE, stdout);
        return 0;
      }
    if (cmd == "fk") return runFk(args);
    if (cmd == "ik") return runIk(args);
    throw UsageError("unknown command '" + cmd + "' (fk or ik)");
  } catch (const UsageError& e) {
    std::fprintf(stderr, "kinematics: %s\n%s", e.what(), USAGE);
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "kinematics: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kinematics: %s\n", e.what());
    return 1;
  }
}
