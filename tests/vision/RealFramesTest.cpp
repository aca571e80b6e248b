// The real B-Human 2009 frames (RUNSWIFT_SHARED_DIR/data/bhuman2009) through the committed
// colour table, against the hand-checked labels (tests/vision/bhuman2009.labels). Guards the
// accuracy measured when they were made (config/vision/README.md); vision_eval prints it all.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>

#include "Evaluation.hpp"
#include "FrameSet.hpp"
#include "perception/vision/Vision.hpp"

using namespace vision;

TEST(RealFrames, BallPostsAndEdgesAgainstLabels) {
  const char* shared = std::getenv("RUNSWIFT_SHARED_DIR");
  ASSERT_NE(shared, nullptr) << "ctest sets RUNSWIFT_SHARED_DIR";
  const auto frames = tools::loadFrameSet(std::string(shared) + "/data/bhuman2009");
  ASSERT_EQ(frames.size(), 160u);
  const auto labels = tools::loadLabels(RUNSWIFT_SOURCE_DIR "/tests/vision/bhuman2009.labels");
  auto table = std::make_shared<const ColourTable>(ColourTable::load(RUNSWIFT_SOURCE_DIR "/config/vision/bhuman2009.ctable"));
  Vision vis(table);
  std::map<std::string, VisionFrame> dets;
  for (const auto& f : frames) {
    ASSERT_TRUE(f.geometry.has_value()) << f.name;
    vis.process(f.image(), *f.geometry, dets[f.name]);
  }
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
  EXPECT_EQ(e.postsMatched, e.postsReported) << "a post where the labels have none";
  EXPECT_EQ(e.edgeFound, e.edgeFrames);
}
