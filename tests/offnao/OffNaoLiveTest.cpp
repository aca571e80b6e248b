// The offnao app against a live Off-Nao stream (issue 18): runswift's own transmitter
// (robot/transmitter/OffNaoTransmitter) in this process on a loopback port, fed by a stand-in
// Perception thread through the frame slot, and `offnao --connect` under Xvfb: it must receive
// camera frames, show the streamed frame and pose, and its remote-control keys must steer.
#include <gtest/gtest.h>

#include <QImage>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include "FieldView.hpp"
#include "Fixture.hpp"
#include "OffNaoRun.hpp"
#include "transmitter/OffNaoTransmitter.hpp"

using namespace offnao;

TEST(Live, OffnaoReceivesFramesFromTheTransmitter) {
  if (!test::haveXvfb()) GTEST_SKIP() << "no Xvfb (Debian: xvfb)";
  Blackboard bb;
  auto slot = std::make_shared<OffNaoFrameSlot>();
  auto stats = std::make_shared<OffNaoStats>();
  OffNaoConfig config;
  config.port = 0;  // a free one
  config.secret = "s3cret";
  auto remote = std::make_shared<offnao::RemoteControl>();
  OffNaoTransmitter tx(config, bb, slot, nullptr, stats, "live-test", remote);
  const test::Scene scene;
  bb.localisation.write(scene.perception.localisation);
  std::atomic<bool> stop{false};
  std::thread serve([&] {
    while (!stop) tx.tick();
  });
  std::atomic<std::uint64_t> cycles{0};
  std::atomic<int> steeredForward{0};  // the largest walk forward remote control gave Perception
  std::thread perception([&] {  // a frame every 33 ms (30 Hz), as a camera
    const auto pixels = test::uniformFrame(640, 480, 160, 128, 128);
    vision::CameraFrame f;
    f.yuyv = pixels.data();
    f.width = 640;
    f.height = 480;
    f.which = kinematics::Camera::Top;
    MotionBlackboard m;
    PerceptionBlackboard p;
    const loc::LocalisationState& l = scene.perception.localisation;
    ActionCommand::All a;
    gc::GameInfo g;
    teamcomm::TeamData team;
    while (!stop) {
      f.timestampUs = static_cast<std::int64_t>(++cycles) * 33'333;
      slot->perceptionTick({f, true, m, p, l, a, g, team, 0});
      ActionCommand::All steered;  // Perception's own hook: remote control in place of behaviour
      remote->steer(steered, g);
      if (steered.body.actionType == ActionCommand::Body::WALK && steered.body.forward > steeredForward)
        steeredForward = steered.body.forward;
      std::this_thread::sleep_for(std::chrono::milliseconds(33));
    }
  });
  const std::string dir = test::tempDir("live");
  const auto r = test::runOffnao("--connect 127.0.0.1:" + std::to_string(tx.port()) +
                                 " --secret s3cret --rate 30 --frames 10 --seconds 20 --keys RW --screenshot-dir " +
                                 dir + " --tab overview");
  stop = true;
  perception.join();
  serve.join();
  ASSERT_EQ(r.status, 0) << r.output;
  unsigned long long frames = 0;
  const auto at = r.output.find("offnao: received ");
  ASSERT_NE(at, std::string::npos) << r.output;
  frames = std::stoull(r.output.substr(at + 17));
  EXPECT_GE(frames, 10u) << r.output;
  // §3.4.3: R turned remote control on and W held walks forward; the commands went through the
  // robot's secret check and parser into Perception's steering.
  EXPECT_GE(remote->received(), 1u) << r.output;
  EXPECT_GT(steeredForward.load(), 0) << r.output;
  EXPECT_NE(r.output.find("last reply: command: ok: remote walk forward"), std::string::npos) << r.output;
  std::printf("%s", r.output.c_str());
  EXPECT_GE(stats->bytesOut.load(), 5u * 640 * 480 * 2);
  EXPECT_EQ(stats->refusedTotal(), 0u);
  // The streamed frame is what the tool shows (Y 160 grey), and the streamed pose its marker's.
  const QImage im(QString::fromStdString(dir + "/overview-image.png"));
  ASSERT_EQ(im.width(), 640);
  EXPECT_TRUE(test::isRgb(im, 320, 240, 0xA0A0A0)) << std::hex << im.pixel(320, 240);
  const QImage fieldIm(QString::fromStdString(dir + "/overview-field.png"));
  const auto marker = test::centroidOf(fieldIm, 0xFF00FF);
  ASSERT_GT(marker.count, 50);
  const tool::FieldTransform t(fieldIm.width(), fieldIm.height());
  const tool::PixelF pose = t.toField(static_cast<float>(marker.x), static_cast<float>(marker.y));
  EXPECT_NEAR(pose.x, scene.perception.localisation.pose.x, 15);
  EXPECT_NEAR(pose.y, scene.perception.localisation.pose.y, 15);
  std::filesystem::remove_all(dir);
}
