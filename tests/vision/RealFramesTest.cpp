// The real B-Human 2009 frames (RUNSWIFT_SHARED_DIR/data/bhuman2009) through the committed
// colour table, against the hand-checked labels (tests/vision/bhuman2009.labels). Guards the
// accuracy measured when they were made (config/vision/README.md); vision_eval prints it all.
// Robots (issue 17): recall and precision on the tuned frames and on the held-out block
// (tests/vision/README) separately.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <stdexcept>

#include "Evaluation.hpp"
#include "FrameSet.hpp"
#include "perception/vision/Vision.hpp"

using namespace vision;

namespace {

constexpr float BHUMAN2009_BALL_RADIUS_MM = 41.5f;

// The 160 frames through the pipeline once for all tests here.
struct Run {
  std::map<std::string, tools::FrameLabels> labels;
  std::map<std::string, VisionFrame> dets;
};

const Run& run() {
  static const Run r = [] {
    Run out;
    const char* shared = std::getenv("RUNSWIFT_SHARED_DIR");
    if (!shared) throw std::runtime_error("ctest sets RUNSWIFT_SHARED_DIR");
    const auto frames = tools::loadFrameSet(std::string(shared) + "/data/bhuman2009");
    if (frames.size() != 160u) throw std::runtime_error("expected 160 real frames");
    out.labels = tools::loadLabels(RUNSWIFT_SOURCE_DIR "/tests/vision/bhuman2009.labels");
    auto table =
        std::make_shared<const ColourTable>(ColourTable::load(RUNSWIFT_SOURCE_DIR "/config/vision/bhuman2009.ctable"));
    // The ball of these frames is larger than the 2010 ball (28 mm): through the kinematics
    // its image radius gives 41.5 mm (median of the tuned frames 000-119, p10-p90 40.2-44.3;
    // tests/vision/README). The radius distance needs the right size.
    VisionParams params;
    params.ballRadiusMm = BHUMAN2009_BALL_RADIUS_MM;
    Vision vis(table, params);
    for (const auto& f : frames) {
      if (!f.geometry) throw std::runtime_error(f.name + ": no camera pose");
      vis.process(f.image(), *f.geometry, out.dets[f.name]);
    }
    return out;
  }();
  return r;
}

}  // namespace

TEST(RealFrames, BallPostsAndEdgesAgainstLabels) {
  const auto& labels = run().labels;
  const auto& dets = run().dets;
  const tools::Evaluation e = tools::evaluate(labels, dets);
  std::printf("%s", e.report().c_str());
  EXPECT_GE(e.wholeFrames, 90);
  EXPECT_GE(e.wholeFound * 100, e.wholeFrames * 95);  // issue 6: at least 95% of whole balls
  EXPECT_EQ(e.falsePositives, 0);
  EXPECT_EQ(e.misplaced, 0);
  std::vector<float> c = e.centreErrors;
  std::sort(c.begin(), c.end());
  ASSERT_FALSE(c.empty());
  EXPECT_LT(c[c.size() / 2], 1.0f);
  EXPECT_LT(c[c.size() * 95 / 100], 2.0f);
  // Frame 050: a 57 px ball on a white line. The scan down its shaded rim stopped at the
  // first white pixel, 2.5 px short of the edge; it now takes the V-gradient peak there.
  {
    const auto& l = labels.at("050");
    const VisionFrame& d = dets.at("050");
    ASSERT_TRUE(d.ballSeen);
    EXPECT_LT(std::hypot(d.ball.centreU - l.ballU, d.ball.centreV - l.ballV), 2.0f);
  }
  // Issue 17: every whole ball's centre within 2 px and radius within 1.5 px of its label.
  for (const auto& [name, l] : labels) {
    if (l.ball != tools::FrameLabels::Ball::Whole) continue;
    const VisionFrame& d = dets.at(name);
    if (!d.ballSeen) continue;  // recall is asserted above
    EXPECT_LT(std::hypot(d.ball.centreU - l.ballU, d.ball.centreV - l.ballV), 2.0f) << "frame " << name;
    EXPECT_LT(std::abs(d.ball.radiusPx - l.ballR), 1.5f) << "frame " << name;
  }
  EXPECT_EQ(e.postsMatched, e.postsReported) << "a post where the labels have none";
  EXPECT_EQ(e.edgeFound, e.edgeFrames);
}

// Issue 17's goals: recall >= 80% and precision >= 90% on both blocks, band right where
// visible. Recall meets it on both blocks, precision on the held-out block, so those are
// asserted as the goal; the tuned block's precision does not yet (third pass: 86.3%,
// tests/vision/README), so it is a floor at today's value, to fail on a regression; raise
// it to the goal once it is met. Since the third pass every matched band is right.
TEST(RealFrames, RobotsAgainstLabels) {
  const auto& labels = run().labels;
  const auto& dets = run().dets;
  const auto tuned = tools::evaluate(tools::selectBlock(labels, false), dets);
  const auto held = tools::evaluate(tools::selectBlock(labels, true), dets);
  std::printf("tuned block:\n%sheld-out block:\n%s", tuned.report().c_str(), held.report().c_str());
  ASSERT_EQ(tuned.labelledRobots, 52);
  ASSERT_EQ(held.labelledRobots, 22);
  EXPECT_GE(tuned.robotRecall(), 0.80);
  EXPECT_GE(held.robotRecall(), 0.80);
  EXPECT_GE(tuned.robotPrecision(), 0.90);  // the goal (fourth pass: 44/47 = 93.6%)
  EXPECT_GE(held.robotPrecision(), 0.90);
  EXPECT_GE(tuned.bandRight + held.bandRight, 63);  // third pass: all 63 matched with a visible band
  EXPECT_EQ(tuned.bandRight + held.bandRight, tuned.bandLabelled + held.bandLabelled);
}

// Issue 17: the radius distance was 0 for the near balls (frames 046-111): the report's
// Pythagoras with the camera height has no answer when the radius puts the ball nearer the
// camera than the camera is above it. Now taken along the centre pixel's ray, it is never 0
// and agrees with the kinematic distance (the balls of the tuned frames: median 1.3%).
TEST(RealFrames, BallRadiusDistance) {
  const auto& labels = run().labels;
  const auto& dets = run().dets;
  const auto tuned = tools::evaluate(tools::selectBlock(labels, false), dets);
  const auto all = tools::evaluate(labels, dets);
  EXPECT_EQ(all.radiusDistanceZero, 0);
  std::vector<float> r = tuned.radiusDistanceErrors;
  ASSERT_GE(r.size(), 70u);
  std::sort(r.begin(), r.end());
  EXPECT_LT(r[r.size() / 2], 5.0f) << "median |radius distance - kinematic| / kinematic, %";
}

// Issue 17: frame 112 looks down at carpet only, a ball cut by the top border. The lower rim
// of the ball made a "field edge" under which nothing was looked at; with the edge gone the
// ball's shadowed rim, classed red, made a "red robot" the ball was rejected inside. Now
// the columns green from their top down to a line outvote it, and a red robot narrower than
// two balls is the ball's rim. The centre: the V-U half-level circle (tests/vision/README).
TEST(RealFrames, BallCutByTheTopBorderOverCarpetOnly) {
  const auto& dets = run().dets;
  const VisionFrame& d = dets.at("112");
  EXPECT_EQ(d.numEdges, 0) << "a field edge in a frame of carpet only";
  ASSERT_TRUE(d.ballSeen);
  EXPECT_LT(std::hypot(d.ball.centreU - 502.0f, d.ball.centreV - 25.9f), 4.0f);
  // Frames 045 and 048 look at the centre circle's arc at the top with carpet beyond it: the
  // arc made a "field edge" too.
  EXPECT_EQ(dets.at("045").numEdges, 0);
  EXPECT_EQ(dets.at("048").numEdges, 0);
}
