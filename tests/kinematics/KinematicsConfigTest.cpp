// The five kinematics.* options (§3.5, digest §3.3): defaults 0, read from an INI stream
// (the report's example), bad values named.
#include <gtest/gtest.h>

#include <boost/program_options.hpp>
#include <sstream>

#include "perception/kinematics/KinematicsConfig.hpp"
#include "../support/ErrorText.hpp"

namespace po = boost::program_options;
using namespace kinematics;

namespace {
po::variables_map parse(const std::string& ini) {
  po::options_description desc;
  addKinematicsOptions(desc);
  po::variables_map vm;
  std::istringstream in(ini);
  po::store(po::parse_config_file(in, desc), vm);
  po::notify(vm);
  return vm;
}

// What kinematicsConfig says about an INI it must refuse; "(accepted)" if it takes it.
std::string refusal(const std::string& ini) {
  return testsupport::errorText<std::invalid_argument>([&] { kinematicsConfig(parse(ini)); }, "(accepted)");
}
}  // namespace

TEST(KinematicsConfig, DefaultsAreZero) {
  const KinematicsConfig c = kinematicsConfig(parse(""));
  EXPECT_EQ(c.cameraOffsetXTop, 0);
  EXPECT_EQ(c.cameraOffsetYTop, 0);
  EXPECT_EQ(c.cameraOffsetXBottom, 0);
  EXPECT_EQ(c.cameraOffsetYBottom, 0);
  EXPECT_EQ(c.bodyPitchOffset, 0);
}

TEST(KinematicsConfig, ReadsTheReportsExample) {
  const KinematicsConfig c = kinematicsConfig(parse(
      "[kinematics]\ncameraoffsetXbottom=0.0\ncameraoffsetYbottom=1.0\ncameraoffsetXtop=0.4\n"
      "cameraoffsetYtop=-2.9\nbodyPitchOffset=2.5\n"));
  EXPECT_FLOAT_EQ(c.cameraOffsetXBottom, 0.0f);
  EXPECT_FLOAT_EQ(c.cameraOffsetYBottom, 1.0f);
  EXPECT_FLOAT_EQ(c.cameraOffsetXTop, 0.4f);
  EXPECT_FLOAT_EQ(c.cameraOffsetYTop, -2.9f);
  EXPECT_FLOAT_EQ(c.bodyPitchOffset, 2.5f);
  const CameraMountOffsets o = c.mountOffsets();
  EXPECT_NEAR(o.topPitch, -2.9 * 3.14159265358979 / 180, 1e-7);
  EXPECT_NEAR(o.topYaw, 0.4 * 3.14159265358979 / 180, 1e-7);
  EXPECT_NEAR(o.bottomPitch, 1.0 * 3.14159265358979 / 180, 1e-7);
  EXPECT_NEAR(c.bodyPitchOffsetRad(), 2.5 * 3.14159265358979 / 180, 1e-7);
}

TEST(KinematicsConfig, BadValuesNameTheKey) {
  EXPECT_THROW(parse("[kinematics]\ncameraoffsetXtop=abc\n"), po::error);
  const std::string pitch = refusal("[kinematics]\nbodyPitchOffset=90\n");
  EXPECT_NE(pitch.find("kinematics.bodyPitchOffset"), std::string::npos) << "90 degrees: " << pitch;
  EXPECT_THROW(kinematicsConfig(parse("[kinematics]\ncameraoffsetYbottom=nan\n")), std::invalid_argument);
}

TEST(KinematicsConfig, JointDelayDefaultsToTheDcmsAndIsBounded) {
  EXPECT_EQ(kinematicsConfig(parse("")).jointDelayMs, 10);
  EXPECT_EQ(kinematicsConfig(parse("[kinematics]\njoint_delay_ms=0\n")).jointDelayMs, 0);
  const std::string delay = refusal("[kinematics]\njoint_delay_ms=500\n");  // the history holds 160
  EXPECT_NE(delay.find("kinematics.joint_delay_ms"), std::string::npos) << "500 ms: " << delay;
  EXPECT_THROW(kinematicsConfig(parse("[kinematics]\njoint_delay_ms=-10\n")), std::invalid_argument);
}

TEST(KinematicsConfig, TorsoTiltIsLegsImuOrFused) {
  EXPECT_EQ(kinematicsConfig(parse("")).torsoTilt, TorsoTilt::Fused);
  EXPECT_EQ(kinematicsConfig(parse("[kinematics]\ntorso=imu\n")).torsoTilt, TorsoTilt::Imu);
  EXPECT_EQ(kinematicsConfig(parse("[kinematics]\ntorso=legs\n")).torsoTilt, TorsoTilt::Legs);
  const std::string gyro = refusal("[kinematics]\ntorso=gyro\n");
  EXPECT_NE(gyro.find("kinematics.torso"), std::string::npos) << gyro;
  EXPECT_NE(gyro.find("gyro"), std::string::npos) << gyro;
}

TEST(KinematicsConfig, FusedAndItsTimeConstant) {
  const KinematicsConfig c = kinematicsConfig(parse("[kinematics]\ntorso=fused\nimu_blend_s=0.25\n"));
  EXPECT_EQ(c.torsoTilt, TorsoTilt::Fused);
  EXPECT_DOUBLE_EQ(c.imuBlendS, 0.25);
  EXPECT_DOUBLE_EQ(kinematicsConfig(parse("")).imuBlendS, 0.1);
  const std::string blend = refusal("[kinematics]\nimu_blend_s=-1\n");
  EXPECT_NE(blend.find("kinematics.imu_blend_s"), std::string::npos) << "a negative time constant: " << blend;
}
