// §4.15 goal-post detection, for blue and for yellow: candidate positions from the saliency
// histograms (§4.15.1), the post's extent from full-resolution edge scans (§4.15.2), sanity
// checks (§4.15.3), then side, colour and distance (§4.15.4).
#pragma once

#include "perception/kinematics/CameraGeometry.hpp"
#include "perception/vision/FieldEdge.hpp"
#include "perception/vision/FullRes.hpp"
#include "perception/vision/RobotDetector.hpp"
#include "perception/vision/VisionTypes.hpp"

namespace vision {

void detectGoals(const FullRes& img, const Saliency& s, const FieldEdgeResult& edge,
                 const RobotStage1& robots, const kinematics::CameraGeometry& g,
                 const VisionParams& p, VisionFrame& out);

}  // namespace vision
