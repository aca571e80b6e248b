// One real frame through our kinematics: the chain for its logged joints, the line pixels on
// the ground, the fitted field pose; and the camera pitch the field lines themselves want.
#pragma once

#include <vector>

#include "BHumanLog.hpp"
#include "FieldPoseFit.hpp"
#include "YuyvFrame.hpp"

namespace bhuman {

struct FrameResult {
  Comparison comparison;  // ours against B-Human's camera pose
  kinematics::RobotGeometry geometry;
  std::vector<LinePoint> points;
  PoseFit fit;
};

// `pitchOffsetDeg` is the bottom camera's kinematics.cameraoffsetYbottom; with `start` the pose
// is only refined from there, else searched over the whole field.
FrameResult analyse(const Frame& f, const YuyvFrame& image, float hfovDeg, const FieldLineMap& map,
                    float pitchOffsetDeg = 0, const AbsCoord* start = nullptr);

// The field lines as a third, independent judge of the camera pitch: sweep the bottom camera's
// pitch offset (steps of 0.5, 0.1, 0.02 degrees within +-6), refit the pose each time, and keep
// the pitch with the lowest robust line residual.
struct PitchFit {
  double linesDeg = 0, oursDeg = 0, theirsDeg = 0;  // optical axis below the horizontal
  double rmsOursMm = 0, rmsFittedMm = 0;
  AbsCoord pose;
};
PitchFit fitPitch(const Frame& f, const YuyvFrame& image, float hfovDeg, const FieldLineMap& map);

}  // namespace bhuman
