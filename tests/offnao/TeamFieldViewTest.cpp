// Off-Nao's field view shows the team-mates (issue 18): the recording of a 2-robot simulation
// that test_team_replay leaves in the build tree (tests/recording/TeamReplayTest.cpp: robot 0,
// player 2, hearing player 3) is opened at a frame where player 3 was heard; under Xvfb the
// Overview's field must show a team-mate marker where player 3's packet put itself, and none at
// a frame before anyone was heard.
#include <gtest/gtest.h>

#include <QImage>
#include <filesystem>

#include "FieldView.hpp"
#include "OffNaoRun.hpp"
#include "Stream.hpp"

using namespace offnao;

namespace {
constexpr std::uint32_t kTeammateRgb = 0x7878FF;  // Widgets.cpp's team-mate marker

QImage fieldAt(const std::string& dir, std::size_t frame, test::Run& run) {
  const std::string out = dir + "/f" + std::to_string(frame);
  std::filesystem::create_directories(out);
  run = test::runOffnao("--open " TEAM_RECORDING " --frame " + std::to_string(frame) + " --screenshot-dir " + out +
                        " --tab overview");
  return QImage(QString::fromStdString(out + "/overview-field.png"));
}
}  // namespace

TEST(TeamFieldView, TheFieldViewShowsTheTeamMatesOfARecordedTwoRobotSimulation) {
  if (!test::haveXvfb()) GTEST_SKIP() << "no Xvfb (Debian: xvfb)";
  ASSERT_TRUE(std::filesystem::exists(TEAM_RECORDING)) << "made by test_team_replay (the fixture)";
  const tool::RecordingModel model(TEAM_RECORDING);
  ASSERT_GT(model.frames(), 30u);
  // The last frame with player 3 heard, and the first frame (if nobody was heard yet there).
  std::optional<std::size_t> with, without;
  for (std::size_t i = 0; i < model.frames(); ++i) {
    const tool::RobotState s = model.at(i);
    if (!s.perception) continue;
    int present = 0;
    for (const auto& m : s.perception->team.mates) present += m.present;
    if (s.perception->team.mates[3].present && present == 1) with = i;
    if (present == 0 && !without) without = i;
  }
  ASSERT_TRUE(with) << "no frame where robot 0 had heard player 3";
  const tool::RobotState s = model.at(*with);
  const auto& pose = s.perception->team.mates[3].packet.pose;
  const std::string dir = test::tempDir("teamfield");
  test::Run run;
  const QImage im = fieldAt(dir, *with, run);
  ASSERT_EQ(run.status, 0) << run.output;
  ASSERT_FALSE(im.isNull()) << run.output;
  const tool::FieldTransform t(im.width(), im.height());
  const auto mate = test::centroidOf(im, kTeammateRgb);
  std::printf("frame %zu: player 3 at %.0f, %.0f mm (its packet); marker %ld px at %.1f, %.1f\n", *with, pose[0], pose[1],
              mate.count, mate.x, mate.y);
  ASSERT_GT(mate.count, 50) << "no team-mate marker";
  const tool::PixelF m = t.toField(static_cast<float>(mate.x), static_cast<float>(mate.y));
  const float mmPerPx = 1 / t.scale();
  EXPECT_NEAR(m.x, pose[0], 1.5f * mmPerPx);
  EXPECT_NEAR(m.y, pose[1], 1.5f * mmPerPx);
  if (without) {
    const QImage before = fieldAt(dir, *without, run);
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_EQ(test::centroidOf(before, kTeammateRgb).count, 0) << "a team-mate drawn at frame " << *without;
  }
  std::filesystem::remove_all(dir);
}
