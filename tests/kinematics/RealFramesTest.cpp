// The real images themselves (../shared/data/bhuman2009/frames): the field lines, matched
// through our chain and camera model, want the camera pitch our joint-angle chain gives.
#include <gtest/gtest.h>

#include <cstdio>

#include "FrameAnalysis.hpp"
#include "types/FieldGeometry.hpp"
#include "RecordFigure.hpp"

namespace {
const std::vector<bhuman::Frame>& frames() {
  static const auto f = bhuman::loadFrames(bhuman::defaultDir());
  return f;
}
constexpr float HFOV_DEG = 44.0875f;  // the default intrinsics (CameraIntrinsics.hpp)
}  // namespace

TEST(RealFrames, DefaultFieldOfViewIsTheOneTheTestUses) {
  EXPECT_NEAR(kinematics::CameraIntrinsics{}.horizontalFovRad * 180 / 3.14159265f, HFOV_DEG, 1e-3);
}

// Frame 0 (centre circle, halfway line, penalty mark) and frame 129 (penalty mark, goal box,
// goal line): two scenes, the head raised in both, the robot standing still.
TEST(RealFrames, FieldLinesAgreeWithOurCameraPitch) {
  const bhuman::FieldLineMap map;
  for (int i : {0, 129}) {
    const auto& f = frames()[static_cast<std::size_t>(i)];
    const auto p = bhuman::fitPitch(f, bhuman::YuyvFrame::load(f.png), HFOV_DEG, map);
    EXPECT_LT(std::abs(p.linesDeg - p.oursDeg), 0.5) << "frame " << i;
    EXPECT_LT(p.rmsOursMm, 15.0) << "frame " << i;  // the lines fit without any calibration
    kintest::recordFigure("frame" + std::to_string(i) + "_lines_minus_ours_deg", p.linesDeg - p.oursDeg);
  }
}

// The overlay's pose fit finds where the robot stood in frame 129: facing a goal along the
// field, the penalty mark some 1.5 m ahead (either goal: the field is symmetric).
TEST(RealFrames, PoseFitFindsTheGoalScene) {
  const bhuman::FieldLineMap map;
  const auto& f = frames()[129];
  const auto r = bhuman::analyse(f, bhuman::YuyvFrame::load(f.png), HFOV_DEG, map);
  const float facing = std::abs(units::normaliseAngle(r.fit.pose.theta));
  const bool towardsPlusX = facing < 0.1f;
  EXPECT_TRUE(towardsPlusX || std::abs(facing - units::PI) < 0.1f) << r.fit.pose.theta;
  const float markX = towardsPlusX ? field::MARKER_CENTER_X : -field::MARKER_CENTER_X;
  EXPECT_NEAR(std::abs(markX - r.fit.pose.x), 1500, 200);
  EXPECT_GT(r.fit.inlierFraction, 0.85);
}
