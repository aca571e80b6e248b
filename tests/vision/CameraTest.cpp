// The Camera seam's Nao implementation (no camera here: its error paths) and the options.
#include <gtest/gtest.h>
#include <linux/videodev2.h>

#include <boost/program_options.hpp>

#include "perception/vision/VisionConfig.hpp"
#include "perception/vision/camera/NaoCamera.hpp"
#include "../support/ErrorText.hpp"

using namespace vision;
namespace po = boost::program_options;

namespace {

std::string openError(const std::string& path) {
  return testsupport::errorText<CameraError>([&] { NaoCamera cam(path, path, CameraSettings{}); }, "");
}

po::variables_map parse(std::vector<std::string> args) {
  po::options_description d;
  addVisionOptions(d);
  std::vector<const char*> argv{"test"};
  for (auto& a : args) argv.push_back(a.c_str());
  po::variables_map vm;
  po::store(po::parse_command_line(static_cast<int>(argv.size()), argv.data(), d), vm);
  po::notify(vm);
  return vm;
}

}  // namespace

TEST(NaoCamera, MissingDeviceNamesPathAndStep) {
  const std::string e = openError("/dev/runswift-no-such-camera");
  EXPECT_NE(e.find("/dev/runswift-no-such-camera"), std::string::npos) << e;
  EXPECT_NE(e.find("open"), std::string::npos) << e;
}

TEST(NaoCamera, NonV4l2DeviceIsRefused) {
  const std::string e = openError("/dev/null");
  EXPECT_NE(e.find("VIDIOC_QUERYCAP"), std::string::npos) << e;
}

TEST(CameraSettings, ControlsSkipUnsetAndAppendExtras) {
  CameraSettings s;
  s.exposure = 20;
  s.extra = parseCameraControls("17:3, 18:-2");
  const auto c = s.controls();
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(c[0].first, static_cast<std::uint32_t>(V4L2_CID_EXPOSURE_AUTO));
  EXPECT_EQ(c[0].second, V4L2_EXPOSURE_MANUAL);
  EXPECT_EQ(c[2].first, static_cast<std::uint32_t>(V4L2_CID_EXPOSURE));
  EXPECT_EQ(c[2].second, 20);
  EXPECT_EQ(c[3].first, static_cast<std::uint32_t>(V4L2_CID_BASE + 17));
  EXPECT_EQ(c[4].second, -2);
  EXPECT_THROW(parseCameraControls("17"), std::invalid_argument);
  EXPECT_THROW(parseCameraControls("x:1"), std::invalid_argument);
  EXPECT_THROW(parseCameraControls("1:2:3"), std::invalid_argument);
  EXPECT_TRUE(parseCameraControls("").empty());
}

TEST(VisionConfig, DefaultsAndErrors) {
  const VisionConfig d = visionConfig(parse({}));
  EXPECT_EQ(d.camera, "nao");
  EXPECT_EQ(d.settings.exposure, -1);
  EXPECT_EQ(d.settings.autoExposure, 0);
  const VisionConfig c = visionConfig(parse({"--vision.exposure=40", "--vision.camera=sim", "--vision.camera_controls=3:4"}));
  EXPECT_EQ(c.settings.exposure, 40);
  EXPECT_EQ(c.camera, "sim");
  ASSERT_EQ(c.settings.extra.size(), 1u);
  try {
    visionConfig(parse({"--vision.camera=webcam"}));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("vision.camera"), std::string::npos);
  }
  try {
    visionConfig(parse({"--vision.gain=-5"}));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("vision.gain"), std::string::npos);
  }
}
