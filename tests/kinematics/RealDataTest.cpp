// Real data (../shared/data/bhuman2009/meta.json): with the logged joint angles our bottom
// camera's height above the ground and its pitch against B-Human's own estimate, on the frames
// where the robot stands on both feet and holds still (the joints are logged up to 150 ms away
// from the image, so moving frames compare different moments).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "BHumanLog.hpp"
#include "RecordFigure.hpp"

namespace {

constexpr double RAD2DEG = 180.0 / 3.14159265358979323846;

struct Data {
  std::vector<bhuman::Frame> frames;
  std::vector<bhuman::Comparison> all, standing;
};

const Data& data() {
  static const Data loaded = [] {
    Data d;
    d.frames = bhuman::loadFrames(bhuman::defaultDir());
    const kinematics::Kinematics k;
    for (const auto& f : d.frames)
      if (f.joints) d.all.push_back(bhuman::compare(f, k));
    bhuman::markStill(d.frames, d.all);
    for (const auto& c : d.all)
      if (c.standing()) d.standing.push_back(c);
    return d;
  }();
  return loaded;
}

}  // namespace

TEST(RealData, LoadsEveryFrame) {
  EXPECT_EQ(data().frames.size(), 160u);
  EXPECT_EQ(data().all.size(), 150u);  // README: 10 frames have no joint angles
  EXPECT_NEAR(data().frames[0].cameraTranslationMm[2], 484.8, 0.1);  // README: frame 0
  EXPECT_GE(data().standing.size(), 12u);
}

TEST(RealData, CameraHeightWithinFiveMillimetresWhereTheRobotStands) {
  std::vector<double> d;
  for (const auto& c : data().standing) {
    EXPECT_LT(std::abs(c.oursHeightMm - c.theirsHeightMm), 5.0) << "frame " << c.index;
    d.push_back(c.oursHeightMm - c.theirsHeightMm);
  }
  const auto dist = bhuman::distributionOfAbs(d);
  kintest::recordFigure("height_median_mm", dist.median);
  kintest::recordFigure("height_max_mm", dist.max);
}

// Pitch: within 1 degree wherever the head is level or raised. With the head pitched down
// (frames 147-159) B-Human's estimate, which includes its IMU's torso tilt, looks 1-2 degrees
// further down than the joint angles say, and so do the field lines in those frames
// (RealFramesTest, `kinematics_overlay --fit-pitch`): the robot leans forward on its ankles,
// which no joint sensor shows (§4.3's flat-foot assumption). Those frames are held to 2.5.
TEST(RealData, CameraPitchAgreesWhereTheRobotStands) {
  std::vector<double> d;
  int headUp = 0;
  for (const auto& c : data().standing) {
    const double diff = (c.oursPitchRad - c.theirsPitchRad) * RAD2DEG;
    const auto& f = data().frames[static_cast<std::size_t>(c.index)];
    const bool up = (*f.joints)[body::Joints::HeadPitch] <= 0;
    headUp += up;
    EXPECT_LT(std::abs(diff), up ? 1.0 : 2.5) << "frame " << c.index;
    d.push_back(diff);
  }
  EXPECT_GE(headUp, 6);
  const auto dist = bhuman::distributionOfAbs(d);
  kintest::recordFigure("pitch_median_deg", dist.median);
  kintest::recordFigure("pitch_max_deg", dist.max);
}

TEST(RealData, LoaderNamesWhatIsWrong) {
  const std::string dir = ::testing::TempDir() + "/kinematics_bad_meta_" + std::to_string(::getpid());
  ASSERT_EQ(std::system(("mkdir -p " + dir).c_str()), 0);
  auto write = [&](const std::string& text) {
    FILE* f = std::fopen((dir + "/meta.json").c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(text.c_str(), f);
    std::fclose(f);
  };
  write(R"([{"frame": "a.png", "image_timestamp_ms": 1, "joints_rad": {"NoSuchJoint": 0},
            "camera_rotation": [[1,0,0],[0,1,0],[0,0,1]], "camera_translation_mm": [0,0,0]}])");
  try {
    bhuman::loadFrames(dir);
    FAIL() << "accepted an unknown joint";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("entry 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("NoSuchJoint"), std::string::npos) << e.what();
  }
  write(R"([{"frame": "a.png", "image_timestamp_ms": 1, "joints_rad": null,
            "camera_rotation": [[1,0,0],[0,1,0]], "camera_translation_mm": [0,0,0]}])");
  EXPECT_THROW(bhuman::loadFrames(dir), std::runtime_error);
  EXPECT_THROW(bhuman::loadFrames(dir + "/missing"), std::runtime_error);
  std::system(("rm -rf " + dir).c_str());
}
