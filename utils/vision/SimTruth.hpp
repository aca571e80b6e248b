// Ground truth for simulated frames (vision_sim): what each rendered frame shows, from the
// simulator's world state projected through the frame's camera geometry (§4.3-4.6). The
// labels are the evaluator's (Evaluation.hpp); the ball distance and the robots, which the
// hand-label format has no words for, are kept beside them.
#pragma once

#include <string>
#include <vector>

#include "Evaluation.hpp"
#include "SimWorld.hpp"
#include "perception/kinematics/CameraGeometry.hpp"
#include "perception/vision/VisionTypes.hpp"

namespace vision::tools {

// A robot in the frame: where its feet meet the carpet and the top of its head, its team.
struct TruthRobot {
  Colour team = Red;
  float u = 0, vFeet = 0, vTop = 0;  // camera pixels
  float distanceMm = 0;              // robot-relative, on the ground
  bool judged = false;               // whole, unoccluded and in the image: counts for recall
};

struct SimFrameTruth {
  std::string name;
  kinematics::Camera camera = kinematics::Camera::Bottom;
  FrameLabels labels;
  float ballDistanceMm = 0;  // robot-relative ground distance of the ball's centre
  std::vector<TruthRobot> robots;
};

// A simulated camera's geometry as vision takes it (Appendix A.2, robot-relative): from the
// pose MuJoCo renders with and the robot's ground-truth pose on the field (mm, rad).
kinematics::CameraGeometry cameraGeometryFromSim(const sim::CameraPose& cp, const AbsCoord& robot,
                                                 kinematics::Camera camera);

// Per object type on simulated frames: the evaluator's report plus the ball distance error
// by range (issue 6: under 10% out to 3 m) and the robots (§4.13).
std::string simReport(const std::vector<SimFrameTruth>& truth, const std::map<std::string, VisionFrame>& dets);

}  // namespace vision::tools
