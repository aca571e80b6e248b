#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <type_traits>
#include <utility>

#include "GroundTruth.hpp"

namespace {
std::string tempPath(const char* tag) { return "/tmp/sim_truth_" + std::string(tag) + std::to_string(getpid()) + ".csv"; }
}  // namespace

TEST(GroundTruth, WritesAndReadsBack) {
  const std::string path = tempPath("rt");
  {
    sim::GroundTruthWriter w(path);
    for (int t = 1; t <= 3; ++t) {
      sim::GroundTruthFrame f;
      f.timeUs = t * 10000;
      f.objects.push_back({"robot0", 100.0 * t, -50, 300, 0.5, 1, 2, t == 3});
      f.objects.push_back({"ball", 1, 2, 28, 0, 500, -250, false});
      w.write(f);
    }
  }
  const auto frames = sim::readGroundTruth(path);
  std::remove(path.c_str());
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[2].timeUs, 30000);
  const sim::ObjectTruth* r = frames[2].find("robot0");
  ASSERT_NE(r, nullptr);
  EXPECT_NEAR(r->x, 300, 0.01);
  EXPECT_NEAR(r->heading, 0.5, 1e-5);
  EXPECT_TRUE(r->fallen);
  EXPECT_FALSE(frames[0].find("robot0")->fallen);
  EXPECT_NEAR(frames[1].find("ball")->vy, -250, 0.1);
}

TEST(GroundTruth, TheDcmOffsetLineReadsBack) {  // DCM time = time_us + dcm_offset_us, exactly
  const std::string path = tempPath("off");
  { sim::GroundTruthWriter w(path, 1'030'000); }
  EXPECT_EQ(sim::readDcmOffsetUs(path), std::optional<std::int64_t>(1'030'000));
  EXPECT_TRUE(sim::readGroundTruth(path).empty());
  { sim::GroundTruthWriter w(path); }  // an old file: no line
  EXPECT_EQ(sim::readDcmOffsetUs(path), std::nullopt);
  std::remove(path.c_str());
}

TEST(GroundTruth, MalformedFilesNameTheLine) {
  const std::string path = tempPath("bad");
  std::ofstream(path) << "# comment\n" << sim::GROUND_TRUTH_HEADER << "\n10000,ball,1,2,3,0,0,0,0\n10000,ball,1,x,3,0,0,0,0\n";
  try {
    sim::readGroundTruth(path);
    FAIL() << "accepted a malformed row";
  } catch (const sim::GroundTruthError& e) {
    EXPECT_NE(std::string(e.what()).find(":4:"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "time,object\n";
  EXPECT_THROW(sim::readGroundTruth(path), sim::GroundTruthError);
  std::remove(path.c_str());
  EXPECT_THROW(sim::readGroundTruth("/nonexistent/truth.csv"), sim::GroundTruthError);
}

// find() hands out a pointer into the frame, so it exists only on a frame that is kept: on the
// temporary that SimWorld::groundTruth() returns the pointer would dangle at the end of the
// statement (issue 23). at() works on both, copying out of a temporary.
template <class Frame>
concept FindCompiles = requires(Frame&& f) { std::forward<Frame>(f).find(std::string("ball")); };
static_assert(FindCompiles<sim::GroundTruthFrame&>);
static_assert(FindCompiles<const sim::GroundTruthFrame&>);
static_assert(!FindCompiles<sim::GroundTruthFrame>, "find() on a temporary frame must not compile");
static_assert(!FindCompiles<const sim::GroundTruthFrame>, "find() on a temporary frame must not compile");
static_assert(std::is_same_v<decltype(std::declval<sim::GroundTruthFrame>().at("ball")), sim::ObjectTruth>,
              "at() on a temporary frame returns a copy");
static_assert(std::is_same_v<decltype(std::declval<const sim::GroundTruthFrame&>().at("ball")), const sim::ObjectTruth&>);

TEST(GroundTruth, AtNamesAMissingObject) {
  sim::GroundTruthFrame f;
  f.timeUs = 20000;
  f.objects.push_back({"ball", 1, 2, 28, 0, 0, 0, false});
  EXPECT_EQ(f.at("ball").z, 28);
  EXPECT_EQ(f.find("robot3"), nullptr);
  try {
    (void)std::move(f).at("robot3");
    FAIL() << "at() found an object that is not there";
  } catch (const sim::GroundTruthError& e) {
    EXPECT_NE(std::string(e.what()).find("'robot3'"), std::string::npos) << e.what();
  }
}
