// The stream's "calibration" command (issue 18, §4.7): its args parser, the hand-over to
// Perception, the saved file (write + rename) and reading it back at start-up.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "perception/kinematics/CameraCalibration.hpp"
#include "transmitter/OffNaoProtocol.hpp"
#include "utils/options.hpp"
#include "../support/TextFile.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

TEST(CalibrationCommand, ArgsAreTheFourOffsetsWithinTheirLimits) {
  std::string why;
  auto a = offnao::parseCalibrationArgs({{"cameraoffsetYtop", 2.5}, {"cameraoffsetXbottom", -1}}, &why);
  ASSERT_TRUE(a) << why;
  EXPECT_FALSE(a->offsetDeg[0]);
  EXPECT_FLOAT_EQ(*a->offsetDeg[1], 2.5f);
  EXPECT_FLOAT_EQ(*a->offsetDeg[2], -1.0f);
  EXPECT_FALSE(a->offsetDeg[3]);
  EXPECT_TRUE(a->save);
  EXPECT_FALSE(a->relative);
  a = offnao::parseCalibrationArgs({{"cameraoffsetXtop", 0}, {"save", false}, {"relative", true}}, &why);
  ASSERT_TRUE(a) << why;
  EXPECT_FALSE(a->save);
  EXPECT_TRUE(a->relative);
  const std::pair<json, const char*> bad[] = {
      {json::object(), "at least one"},
      {{{"cameraoffsetYtop", 46}}, "within +-45"},
      {{{"cameraoffsetYtop", "3"}}, "within +-45"},
      {{{"cameraoffsetYtop", 1}, {"roll", 2}}, "'roll' is not one of"},
      {{{"cameraoffsetYtop", 1}, {"save", 1}}, "save is not true or false"},
      {json::array({1, 2}), "not a map"}};
  for (const auto& [args, says] : bad) {
    why.clear();
    EXPECT_FALSE(offnao::parseCalibrationArgs(args, &why)) << args.dump();
    EXPECT_NE(why.find(says), std::string::npos) << args.dump() << ": " << why;
  }
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("rs-calibration-" + std::to_string(::getpid()));
  TempDir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

TEST(CalibrationCommand, SetSavesThroughARenameAndPerceptionTakesItOnce) {
  TempDir d;
  const fs::path file = d.path / "nao1-camera-offsets.cfg";
  std::ofstream(file) << "old\n";
  kinematics::CameraCalibration c({0.5f, 0, 0, 0}, file.string(), "nao1");
  kinematics::KinematicsConfig k;
  EXPECT_FALSE(c.take(k));
  EXPECT_EQ(c.set({0.5f, -2.25f, 1, 0}, true), "");
  EXPECT_TRUE(c.pending());
  const std::string text = testsupport::readText(file);
  EXPECT_NE(text.find("[kinematics]\ncameraoffsetXtop=0.5000\ncameraoffsetYtop=-2.2500\ncameraoffsetXbottom=1.0000\n"
                      "cameraoffsetYbottom=0.0000\n"),
            std::string::npos)
      << text;
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(d.path)) files += (void(e), 1);
  EXPECT_EQ(files, 1u) << "the temporary file is renamed, not left";
  ASSERT_TRUE(c.take(k));
  EXPECT_FLOAT_EQ(k.cameraOffsetYTop, -2.25f);
  EXPECT_FLOAT_EQ(k.cameraOffsetXBottom, 1.0f);
  EXPECT_FALSE(c.take(k));  // once
  EXPECT_EQ(c.applied(), 1u);
  EXPECT_EQ(c.current(), (kinematics::CameraOffsetsDeg{0.5f, -2.25f, 1, 0}));
  // A file that cannot be written: nothing applied, the reason names the file.
  kinematics::CameraCalibration nowhere({}, (d.path / "absent-dir" / "x.cfg").string(), "nao1");
  const std::string e = nowhere.set({1, 1, 1, 1}, true);
  EXPECT_NE(e.find("absent-dir/x.cfg.tmp-"), std::string::npos) << e;
  EXPECT_FALSE(nowhere.pending());
  EXPECT_EQ(nowhere.current(), kinematics::CameraOffsetsDeg{});
}

TEST(CalibrationCommand, TheSavedFileIsReadBackUnderTheCommandLine) {
  TempDir d;
  options::Loaded l;
  l.configDir = d.path.string();
  l.robotName = "nao1";
  kinematics::KinematicsConfig k;
  k.cameraOffsetXTop = 9;
  EXPECT_EQ(kinematics::applySavedOffsets(l, k), (d.path / "nao1-camera-offsets.cfg").string());
  EXPECT_FLOAT_EQ(k.cameraOffsetXTop, 9);  // no file yet: the config's stay
  ASSERT_EQ(kinematics::writeFileAtomically((d.path / "nao1-camera-offsets.cfg").string(),
                                            kinematics::offsetsFileText({1, 2, 3, 4}, "nao1")),
            "");
  l.origin["kinematics.cameraoffsetYbottom"] = "command line";
  k.cameraOffsetYBottom = -7;
  kinematics::applySavedOffsets(l, k);
  EXPECT_FLOAT_EQ(k.cameraOffsetXTop, 1);
  EXPECT_FLOAT_EQ(k.cameraOffsetYTop, 2);
  EXPECT_FLOAT_EQ(k.cameraOffsetXBottom, 3);
  EXPECT_FLOAT_EQ(k.cameraOffsetYBottom, -7);  // the command line wins
  k.offsetsFile = "none";
  EXPECT_EQ(kinematics::applySavedOffsets(l, k), "");
  // A damaged file is refused naming it and its line.
  k.offsetsFile = (d.path / "bad.cfg").string();
  std::ofstream(k.offsetsFile) << "[kinematics]\ncameraoffsetXtop=1\ncameraoffsetYtop=lots\n";
  try {
    kinematics::applySavedOffsets(l, k);
    ADD_FAILURE() << "a bad value was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bad.cfg:3: kinematics.cameraoffsetYtop = 'lots'"), std::string::npos) << e.what();
  }
  std::ofstream(k.offsetsFile) << "[kinematics]\nbodyPitchOffset=1\n";
  EXPECT_THROW(kinematics::applySavedOffsets(l, k), std::invalid_argument);
}

}  // namespace
