// §4.13 robot detection in two stages. Stage 1 (before ball and goals, which use its robot
// boxes for their sanity checks) removes unlikely robot regions, finds the band colour (also
// above the region: the band is often above the field edge), and combines neighbours. Stage 2
// (after them) drops goal posts and balls taken for robots and reports the rest.
#pragma once

#include <array>

#include "perception/kinematics/CameraGeometry.hpp"
#include "perception/vision/FieldEdge.hpp"
#include "perception/vision/RegionBuilder.hpp"
#include "perception/vision/VisionTypes.hpp"

namespace vision {

struct RobotCandidate {
  ImageBox sal;          // saliency pixels
  ImageBox robotColours; // saliency pixels; right < left: none
  Colour team = Unclassified;
  int numRobotPixels = 0;
};

struct RobotStage1 {
  static constexpr int MAX = RegionResult::MAX_ROBOT_REGIONS;
  int num = 0;
  std::array<RobotCandidate, MAX> robots;
};

void detectRobotsStage1(const Saliency& s, const FieldEdgeResult& edge, const RegionResult& regions,
                        const VisionParams& p, RobotStage1& out);

void detectRobotsStage2(const RobotStage1& in, const VisionFrame& detections, int salRows,
                        const kinematics::CameraGeometry& g, VisionFrame& out);

}  // namespace vision
