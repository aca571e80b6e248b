// The B-Human 2009 real frames (../shared/data/bhuman2009, see its README.md): meta.json's joint
// angles and B-Human's own camera pose estimate per frame, and the comparison of our kinematic
// chain against that estimate (camera height above the ground and pitch).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "perception/kinematics/Kinematics.hpp"

namespace bhuman {

struct Frame {
  int index = 0;
  std::string png;  // absolute path
  long long imageMs = 0;
  std::optional<std::array<float, body::Joints::NUM>> joints;  // null in 10 frames
  std::array<std::array<float, 3>, 3> cameraRotation{};  // B-Human: camera -> robot, x optical
  std::array<float, 3> cameraTranslationMm{};
};

// Reads <dir>/meta.json. Throws std::runtime_error naming the file and the entry on anything
// malformed (a missing key, a joint name that is not one of Aldebaran's, a bad matrix).
std::vector<Frame> loadFrames(const std::string& dir);
// $RUNSWIFT_SHARED_DIR/data/bhuman2009; throws if the variable is unset.
std::string defaultDir();

// The data's images: the bottom camera, 640x240 = every second row of the 640x480 frame.
inline constexpr int IMAGE_WIDTH = 640;
inline constexpr int IMAGE_HEIGHT = 240;
inline constexpr int ROW_STEP = 2;  // a row y of the data is row 2y of the camera image

struct Comparison {
  int index = 0;
  kinematics::SupportFoot support = kinematics::SupportFoot::Left;
  bool bothFeetDown = false;      // the other sole within 5 mm / 2 deg of the support's plane
  // The joints barely move around this frame (see markStill): the joint angles, logged up to
  // 150 ms away from the image, then describe the image's moment too.
  bool still = false;
  float jointMotionRad = 0;  // largest joint change to the neighbouring frames
  bool standing() const { return bothFeetDown && still; }
  float otherFootHeightMm = 0;    // the other sole above the support sole's plane
  float otherFootTiltRad = 0;
  float oursHeightMm = 0, theirsHeightMm = 0;
  float oursPitchRad = 0, theirsPitchRad = 0;  // optical axis below the horizontal
  float oursRollRad = 0, theirsRollRad = 0;
};

// No foot sensors in the log: the support foot is the sole lower in the torso frame, i.e. the
// one carrying the robot when the torso is upright.
Comparison compare(const Frame& f, const kinematics::Kinematics& k);

// Marks the comparisons whose frame's joints differ from both neighbouring frames' (in the
// log's order; frames without joints are skipped) by at most `maxMotionRad` on every joint.
void markStill(const std::vector<Frame>& frames, std::vector<Comparison>& cs, float maxMotionRad = 0.02f);

struct Distribution {
  int n = 0;
  double median = 0, max = 0, mean = 0;
};
Distribution distributionOfAbs(std::vector<double> values);

}  // namespace bhuman
