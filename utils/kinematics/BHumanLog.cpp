#include "BHumanLog.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "perception/kinematics/ForwardKinematics.hpp"
#include "utils/ReadFile.hpp"

namespace bhuman {

using Json = nlohmann::json;
using kinematics::Side;
using kinematics::SupportFoot;

namespace {

float number(const Json& node, const std::string& what) {
  if (!node.is_number()) throw std::runtime_error(what + " " + node.dump() + " is not a number");
  const float v = node.get<float>();
  if (!std::isfinite(v)) throw std::runtime_error(what + " " + node.dump() + " is not a finite number");
  return v;
}

std::vector<float> numbers(const Json& array, const std::string& what) {
  if (!array.is_array()) throw std::runtime_error(what + " is not an array");
  std::vector<float> v;
  for (const Json& child : array) v.push_back(number(child, what));
  return v;
}

const Json& field(const Json& entry, const char* key) {
  const auto it = entry.find(key);
  if (it == entry.end()) throw std::runtime_error(std::string("no ") + key);
  return *it;
}

}  // namespace

std::string defaultDir() {
  const char* dir = std::getenv("RUNSWIFT_SHARED_DIR");
  if (!dir) throw std::runtime_error("RUNSWIFT_SHARED_DIR is not set (ctest sets it; or pass the data folder)");
  return std::string(dir) + "/data/bhuman2009";
}

std::vector<Frame> loadFrames(const std::string& dir) {
  const std::string path = dir + "/meta.json";
  Json root;
  try {
    root = Json::parse(rsfile::readFile(path, rsfile::kTextDataMaxBytes, "B-Human frame list"));
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot read " + path + ": " + e.what());
  }
  if (!root.is_array()) throw std::runtime_error(path + ": not a JSON array of frames");
  std::vector<Frame> frames;
  int index = 0;
  for (const Json& entry : root) {
    const std::string where = path + " entry " + std::to_string(index);
    try {
      Frame f;
      f.index = index;
      if (!entry.is_object()) throw std::runtime_error("not an object");
      const Json& frame = field(entry, "frame");
      if (!frame.is_string()) throw std::runtime_error("frame is not a file name");
      f.png = dir + "/" + frame.get<std::string>();
      const Json& ms = field(entry, "image_timestamp_ms");
      if (!ms.is_number_integer()) throw std::runtime_error("image_timestamp_ms " + ms.dump() + " is not an integer");
      f.imageMs = ms.get<std::int64_t>();
      const Json& joints = field(entry, "joints_rad");
      if (!joints.is_null() && !joints.is_object()) throw std::runtime_error("joints_rad is not an object");
      if (!joints.empty()) {
        std::array<float, body::Joints::NUM> q{};
        std::array<bool, body::Joints::NUM> seen{};
        float rightHipYawPitch = 0;
        bool haveRight = false;
        for (const auto& [name, value] : joints.items()) {
          if (name == "RHipYawPitch") {  // the same motor as LHipYawPitch (§3.2)
            rightHipYawPitch = number(value, name);
            haveRight = true;
            continue;
          }
          const auto j = body::Joints::fromName(name);
          if (!j) throw std::runtime_error("unknown joint '" + name + "'");
          q[*j] = number(value, name);
          seen[*j] = true;
        }
        for (std::size_t i = 0; i < body::Joints::NUM; ++i)
          if (!seen[i]) throw std::runtime_error("joint " + std::string(body::Joints::names[i]) + " missing");
        if (haveRight && std::abs(rightHipYawPitch - q[body::Joints::LHipYawPitch]) > 1e-3f)
          throw std::runtime_error("RHipYawPitch differs from LHipYawPitch (one motor)");
        f.joints = q;
      }
      const Json& rot = field(entry, "camera_rotation");
      if (!rot.is_array()) throw std::runtime_error("camera_rotation is not 3x3");
      int r = 0;
      for (const Json& row : rot) {
        const auto v = numbers(row, "camera_rotation row");
        if (v.size() != 3 || r >= 3) throw std::runtime_error("camera_rotation is not 3x3");
        std::copy(v.begin(), v.end(), f.cameraRotation[r++].begin());
      }
      if (r != 3) throw std::runtime_error("camera_rotation is not 3x3");
      const auto t = numbers(field(entry, "camera_translation_mm"), "camera_translation_mm");
      if (t.size() != 3) throw std::runtime_error("camera_translation_mm has not 3 numbers");
      std::copy(t.begin(), t.end(), f.cameraTranslationMm.begin());
      frames.push_back(std::move(f));
    } catch (const std::exception& e) {
      throw std::runtime_error(where + ": " + e.what());
    }
    ++index;
  }
  if (frames.empty()) throw std::runtime_error(path + " holds no frames");
  return frames;
}

Comparison compare(const Frame& f, const kinematics::Kinematics& k) {
  if (!f.joints) throw std::invalid_argument("frame " + std::to_string(f.index) + " has no joint angles");
  Comparison c;
  c.index = f.index;
  const kinematics::BodyPose body = kinematics::forwardKinematics(*f.joints);
  c.support = body.soleOf(Side::Left).translation().z() <= body.soleOf(Side::Right).translation().z()
                  ? SupportFoot::Left
                  : SupportFoot::Right;
  const Side s = c.support == SupportFoot::Left ? Side::Left : Side::Right;
  const Side o = s == Side::Left ? Side::Right : Side::Left;
  const Eigen::Isometry3d other = body.soleOf(s).inverse() * body.soleOf(o);
  c.otherFootHeightMm = static_cast<float>(other.translation().z());
  c.otherFootTiltRad = static_cast<float>(std::acos(std::clamp(other.linear()(2, 2), -1.0, 1.0)));
  c.bothFeetDown = std::abs(c.otherFootHeightMm) < 5 && c.otherFootTiltRad < 2 * 3.14159265f / 180;

  kinematics::RobotGeometry g;
  k.update(*f.joints, c.support, g);
  const auto& cam = g.cameraOf(kinematics::Camera::Bottom);
  c.oursHeightMm = cam.heightMm();
  c.oursPitchRad = cam.pitchRad();
  c.oursRollRad = std::atan2(cam.cameraToRobot.R[2][1], cam.cameraToRobot.R[2][2]);
  c.theirsHeightMm = f.cameraTranslationMm[2];
  c.theirsPitchRad = -std::asin(f.cameraRotation[2][0]);
  c.theirsRollRad = std::atan2(f.cameraRotation[2][1], f.cameraRotation[2][2]);
  return c;
}

void markStill(const std::vector<Frame>& frames, std::vector<Comparison>& cs, float maxMotionRad) {
  std::vector<const Frame*> withJoints;
  for (const auto& f : frames)
    if (f.joints) withJoints.push_back(&f);
  auto motion = [](const Frame& a, const Frame& b) {
    float m = 0;
    for (std::size_t j = 0; j < body::Joints::NUM; ++j) m = std::max(m, std::abs((*a.joints)[j] - (*b.joints)[j]));
    return m;
  };
  for (auto& c : cs) {
    std::size_t i = 0;
    while (i < withJoints.size() && withJoints[i]->index != c.index) ++i;
    if (i == withJoints.size()) continue;
    float m = 0;
    if (i > 0) m = std::max(m, motion(*withJoints[i], *withJoints[i - 1]));
    if (i + 1 < withJoints.size()) m = std::max(m, motion(*withJoints[i], *withJoints[i + 1]));
    c.jointMotionRad = m;
    c.still = m <= maxMotionRad && withJoints.size() > 1;
  }
}

Distribution distributionOfAbs(std::vector<double> v) {
  Distribution d;
  d.n = static_cast<int>(v.size());
  if (v.empty()) return d;
  for (double& x : v) x = std::abs(x);
  std::sort(v.begin(), v.end());
  d.median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  d.max = v.back();
  double sum = 0;
  for (double x : v) sum += x;
  d.mean = sum / static_cast<double>(v.size());
  return d;
}

}  // namespace bhuman
