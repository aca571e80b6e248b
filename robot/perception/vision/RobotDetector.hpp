// §4.13 robot detection in two stages. Stage 1 (before ball and goals, which use its robot
// boxes for their sanity checks) removes unlikely robot regions, finds the band colour (also
// above the region: the band is often above the field edge), and combines neighbours. Stage 2
// (after them) reports robots found from the robot-coloured blobs of the saliency image
// (below), drops goal posts and balls taken for robots, and gives each its ground position.
//
// Why stage 2 no longer reports stage 1's regions (issue 17): on the real 2009 frames the
// robots stand at or beyond the field edge, where the region builder does not scan (it starts
// at the edge), so their regions are a few feet runs; and the regions it did confirm were
// mostly post bases, the observer's red arm, balls and lines (recall 5%, precision 9% on the
// labelled frames). Stage 2 instead groups the blobs of band colour (the 2009 Naos' blue
// trim, the 2010 waistbands) and keeps a group only where a robot could be: its feet on the
// field below it, the field occluded from it up to the field edge (a robot is taller than the
// camera, so it reaches the horizon), and its colours spanning a robot's height at the
// distance its feet give (tests/vision/README: the labels and the figures).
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

void detectRobotsStage2(const Saliency& s, const FieldEdgeResult& edge, const VisionFrame& detections,
                        const kinematics::CameraGeometry& g, const VisionParams& p, VisionFrame& out);

}  // namespace vision
