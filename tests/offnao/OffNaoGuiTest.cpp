// The offnao app under Xvfb on a recording (issue 18): `offnao --open REC --screenshot-dir DIR
// --tab all` shows each tab and saves a PNG of each; the pictures are checked against what the
// recording holds: the overlay's ball circle where the recorded detection is, the field view's
// robot marker where the recorded pose is, its ball where the recorded ball is, the kinematic
// calibration's projected field lines where the chain puts them.
#include <gtest/gtest.h>

#include <QImage>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "FieldView.hpp"
#include "Fixture.hpp"
#include "OffNaoRun.hpp"
#include "Overlay.hpp"

using namespace offnao;

namespace {
constexpr std::uint32_t kMarkerRgb = 0xFF00FF, kFieldBallRgb = 0xFF8000;  // Widgets.cpp's field colours

struct GuiRun : ::testing::Test {
  static void SetUpTestSuite() {
    if (!test::haveXvfb()) return;
    dir = test::tempDir("gui");
    rec = dir + "/fixture.rsrec";
    test::writeRecording(rec, test::Scene{});
    run = test::runOffnao("--open " + rec + " --colour-table " SOURCE_DIR "/config/vision/sim.ctable --screenshot-dir " +
                          dir + " --tab all");
  }
  static void TearDownTestSuite() {
    if (!dir.empty()) std::filesystem::remove_all(dir);
  }
  void SetUp() override {
    if (!test::haveXvfb()) GTEST_SKIP() << "no Xvfb (Debian: xvfb)";
    ASSERT_EQ(run.status, 0) << run.output;
  }
  static QImage png(const std::string& name) { return QImage(QString::fromStdString(dir + "/" + name + ".png")); }
  static inline std::string dir, rec;
  static inline test::Run run;
};
}  // namespace

TEST_F(GuiRun, EveryTabIsShownAndSaved) {
  std::set<std::string> seen;
  for (const char* t : {"overview", "vision", "calibration", "graph", "kinematics", "camera"}) {
    const QImage im = png(t);
    ASSERT_FALSE(im.isNull()) << t << "\n" << run.output;
    EXPECT_GE(im.width(), 800) << t;
    // Each tab looks different from the others.
    seen.insert(std::string(reinterpret_cast<const char*>(im.constBits()), static_cast<std::size_t>(im.sizeInBytes())));
  }
  EXPECT_EQ(seen.size(), 6u);
}

TEST_F(GuiRun, TheBallCircleIsWhereTheRecordedDetectionIs) {
  const test::Scene s;
  const auto& b = s.perception.detections.ball;
  for (const char* name : {"overview-image", "vision-image"}) {
    const QImage im = png(name);
    ASSERT_EQ(im.width(), s.width) << name;  // the frame at its own size
    int onCircle = 0;
    for (int deg = 0; deg < 360; deg += 15) {
      const double a = deg * 3.14159265 / 180;
      const int x = static_cast<int>(std::lround(b.centreU + b.radiusPx * std::cos(a)));
      const int y = static_cast<int>(std::lround(b.centreV + b.radiusPx * std::sin(a)));
      bool hit = false;
      for (int dy = -1; dy <= 1 && !hit; ++dy)
        for (int dx = -1; dx <= 1 && !hit; ++dx) hit = test::isRgb(im, x + dx, y + dy, tool::kBallRgb);
      onCircle += hit;
    }
    EXPECT_EQ(onCircle, 24) << name;
    // And nowhere else: every ball-coloured pixel is on that circle.
    long off = 0, all = 0;
    for (int y = 0; y < im.height(); ++y)
      for (int x = 0; x < im.width(); ++x)
        if (test::isRgb(im, x, y, tool::kBallRgb)) {
          ++all;
          off += std::fabs(std::hypot(x - b.centreU, y - b.centreV) - b.radiusPx) > 2.5;
        }
    EXPECT_GT(all, 100) << name;
    EXPECT_EQ(off, 0) << name;
    // The frame itself underneath (grey Y=100 converts to 100, 100, 100).
    EXPECT_TRUE(test::isRgb(im, 100, 400, 0x646464)) << std::hex << im.pixel(100, 400);
  }
}

TEST_F(GuiRun, TheFieldViewShowsTheRecordedPoseAndBall) {
  const test::Scene s;
  const QImage im = png("overview-field");
  ASSERT_FALSE(im.isNull());
  const tool::FieldTransform t(im.width(), im.height());
  const auto robot = test::centroidOf(im, kMarkerRgb);
  ASSERT_GT(robot.count, 50);
  const tool::PixelF r = t.toField(static_cast<float>(robot.x), static_cast<float>(robot.y));
  const float mmPerPx = 1 / t.scale();
  EXPECT_NEAR(r.x, s.perception.localisation.pose.x, 1.5f * mmPerPx);
  EXPECT_NEAR(r.y, s.perception.localisation.pose.y, 1.5f * mmPerPx);
  const auto ball = test::centroidOf(im, kFieldBallRgb);
  ASSERT_GT(ball.count, 5);
  const tool::PixelF p = t.toField(static_cast<float>(ball.x), static_cast<float>(ball.y));
  EXPECT_NEAR(p.x, s.perception.localisation.ballEgo.x, 1.5f * mmPerPx);
  EXPECT_NEAR(p.y, s.perception.localisation.ballEgo.y, 1.5f * mmPerPx);
  // The fixture's robot heard nobody: no team-mate marker (TeamFieldViewTest.cpp draws one).
  EXPECT_EQ(test::centroidOf(im, 0x7878FF).count, 0);
}

TEST_F(GuiRun, TheKinematicTabProjectsTheFieldLinesThroughTheChain) {
  const test::Scene s;
  const QImage im = png("kinematics-image");
  ASSERT_EQ(im.width(), s.width);
  const auto g = tool::geometryFor(s.perception.kinematics, kinematics::Camera::Bottom, s.width, s.height);
  int inside = 0, drawn = 0;
  for (const tool::Shape& l : tool::fieldLineShapes(g, s.perception.localisation.pose)) {
    const float mx = 0.5f * (l.x1 + l.x2), my = 0.5f * (l.y1 + l.y2);
    if (mx < 2 || my < 2 || mx > static_cast<float>(s.width) - 3 || my > static_cast<float>(s.height) - 3) continue;
    ++inside;
    bool hit = false;
    for (int dy = -1; dy <= 1 && !hit; ++dy)
      for (int dx = -1; dx <= 1 && !hit; ++dx)
        hit = test::isRgb(im, static_cast<int>(std::lround(mx)) + dx, static_cast<int>(std::lround(my)) + dy, tool::kFieldLineRgb);
    drawn += hit;
  }
  ASSERT_GT(inside, 5) << "the fixture's robot should see the side line";
  EXPECT_EQ(drawn, inside);
}

// The Graph tab plots the recording's sensor frames: the accelerometers' z (the third trace,
// blue) in the top plot, varying as the fixture's -9.81 + 0.1 (i % 5); nothing of it below.
TEST_F(GuiRun, TheGraphPlotsTheRecordedSensors) {
  const QImage im = png("graph");
  ASSERT_FALSE(im.isNull());
  constexpr std::uint32_t kThirdTraceRgb = 0x0000DC;  // Widgets.cpp's plot colours
  long top = 0, rest = 0;
  for (int y = 0; y < im.height(); ++y)
    for (int x = 0; x < im.width(); ++x)
      if (test::isRgb(im, x, y, kThirdTraceRgb)) (y < im.height() / 4 ? top : rest)++;
  EXPECT_GT(top, 20);
  EXPECT_EQ(rest, 0);
}

TEST(Gui, ABadRecordingIsNamedAndRefused) {
  if (!test::haveXvfb()) GTEST_SKIP() << "no Xvfb (Debian: xvfb)";
  const std::string dir = test::tempDir("bad");
  const std::string bad = dir + "/not-a-recording.rsrec";
  { std::ofstream(bad) << "hello"; }
  const auto r = test::runOffnao("--open " + bad + " --screenshot-dir " + dir);
  std::filesystem::remove_all(dir);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("not-a-recording.rsrec"), std::string::npos) << r.output;
  const auto u = test::runOffnao("--frobnicate");
  EXPECT_EQ(u.status, 2) << u.output;
  EXPECT_NE(u.output.find("--frobnicate"), std::string::npos) << u.output;
}
