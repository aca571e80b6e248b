// SimCamera (runswift's Camera seam over the simulator's shared memory) against CameraFeed (the
// simulator's writer), and the simulator's cameras end to end: frames at 30 per simulated
// second, stamped with the DCM clock.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <thread>

#include "CameraFeed.hpp"
#include "PerfectVision.hpp"
#include "SimLoopSupport.hpp"
#include "perception/vision/camera/SimCamera.hpp"
#include "../support/ErrorText.hpp"

namespace {

// The CameraError `f` throws; "(no error)" when it returns (a frame from a block it must refuse).
template <typename F>
std::string cameraError(F&& f) {
  return testsupport::errorText<vision::CameraError>(std::forward<F>(f));
}

std::string uniqueName(const std::string& tag) {
  static int n = 0;
  return "/rs-simcam-test-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(n++);
}

sim::YuvFrame frame(int w, int h, std::int64_t t, std::uint8_t fill) {
  sim::YuvFrame f;
  f.width = w;
  f.height = h;
  f.timestampUs = t;
  f.yuyv.assign(std::size_t(w) * h * 2, fill);
  return f;
}

TEST(SimCamera, DeliversTheSelectedCamerasNewestFrameWithItsTimestamp) {
  const std::string name = uniqueName("newest");
  sim::CameraFeed feed(name, 640, 480);
  vision::SimCamera cam(name, 2000);
  feed.publish(0, frame(640, 480, 1'000'000, 10));
  feed.publish(1, frame(640, 480, 1'000'000, 200));
  vision::CameraFrame f = cam.read();
  EXPECT_EQ(f.which, kinematics::Camera::Top);
  EXPECT_EQ(f.width, 640);
  EXPECT_EQ(f.height, 480);
  EXPECT_EQ(f.timestampUs, 1'000'000);
  EXPECT_EQ(f.yuyv[0], 10);
  EXPECT_EQ(f.yuyv[640 * 480 * 2 - 1], 10);

  cam.select(kinematics::Camera::Bottom);
  f = cam.read();
  EXPECT_EQ(f.which, kinematics::Camera::Bottom);
  EXPECT_EQ(f.yuyv[0], 200);

  // Two new top frames while nobody read: the newest comes, the older one counts as skipped.
  cam.select(kinematics::Camera::Top);
  feed.publish(0, frame(640, 480, 1'033'334, 11));
  feed.publish(0, frame(640, 480, 1'066'667, 12));
  f = cam.read();
  EXPECT_EQ(f.timestampUs, 1'066'667);
  EXPECT_EQ(f.yuyv[0], 12);
  EXPECT_EQ(cam.skipped(), 1u);
}

// Issue 20: when the newest slot never carries the sequence `latest` promises (a writer that
// died mid-frame, a corrupt block), read() looped without looking at its deadline: 100% CPU
// for ever, deaf to debug.shutdowntime and SIGTERM. It must end at its deadline (here: the test
// hangs until ctest's timeout on the old code) and at once when asked to stop.
TEST(SimCamera, ACorruptNewestSlotEndsAtTheDeadlineAndGivesWayToShutdown) {
  const std::string name = uniqueName("corrupt");
  sim::CameraFeed feed(name, 64, 48);
  const int fd = ::shm_open(name.c_str(), O_RDWR, 0);
  ASSERT_GE(fd, 0);
  void* p = ::mmap(nullptr, sizeof(vision::simcam::Block), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  ::close(fd);
  ASSERT_NE(p, MAP_FAILED);
  auto* block = static_cast<vision::simcam::Block*>(p);
  block->streams[0].latest.store(7);  // slot 7 % 3 never reads sequence 14
  {
    vision::SimCamera cam(name, 300);
    const std::string e = cameraError([&] { cam.read(); });
    EXPECT_NE(e.find("never became complete"), std::string::npos) << e;
  }
  {
    std::atomic<bool> stop{false};
    vision::SimCamera cam(name, 600'000, [&] { return stop.load(); });  // 10 minutes: only stop ends it
    std::thread stopper([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      stop = true;
    });
    const std::string e = cameraError([&] { cam.read(); });
    EXPECT_NE(e.find("shutting down"), std::string::npos) << e;
    stopper.join();
  }
  {
    // A healthy block with no frames gives way to shutdown too.
    block->streams[0].latest.store(0);
    std::atomic<bool> stop{true};
    vision::SimCamera cam(name, 600'000, [&] { return stop.load(); });
    EXPECT_THROW(cam.read(), vision::CameraError);
  }
  ::munmap(p, sizeof(vision::simcam::Block));
}

TEST(SimCamera, ABlockingReadWakesForTheNextFrame) {
  const std::string name = uniqueName("wake");
  sim::CameraFeed feed(name, 64, 48);
  vision::SimCamera cam(name, 5000);
  std::thread writer([&] {
    for (int i = 1; i <= 20; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      feed.publish(0, frame(64, 48, i * 33'333, static_cast<std::uint8_t>(i)));
    }
  });
  std::int64_t last = 0;
  int got = 0;
  while (last < 20 * 33'333) {
    const vision::CameraFrame f = cam.read();
    ASSERT_GT(f.timestampUs, last) << "frames come in order, never twice";
    ASSERT_EQ(f.yuyv[0], static_cast<std::uint8_t>(f.timestampUs / 33'333)) << "pixels and stamp of one frame";
    last = f.timestampUs;
    ++got;
  }
  writer.join();
  EXPECT_EQ(got + static_cast<int>(cam.skipped()), 20);
}

TEST(SimCamera, ErrorsNameTheBlock) {
  const std::string name = uniqueName("missing");
  const std::string missing = cameraError([&] { vision::SimCamera cam(name, 50); });
  EXPECT_NE(missing.find(name), std::string::npos) << "opened a block nobody created: " << missing;
  sim::CameraFeed feed(name, 64, 48);
  vision::SimCamera cam(name, 50);
  const std::string none = cameraError([&] { cam.read(); });
  EXPECT_NE(none.find("no new top frame"), std::string::npos) << "a frame from nowhere: " << none;
  EXPECT_THROW(feed.publish(0, frame(32, 48, 0, 0)), std::invalid_argument);
}

// Selected mode (issue 15: the Nao V3 streams one camera at a time): the reader's choice reaches
// the writer through the block, and a frame the writer rendered before it saw a switch is still
// delivered (CameraFrame::which says which camera), so a switch costs no frame.
TEST(SimCamera, SelectedModeTellsTheSimulatorAndLosesNoFrameOnASwitch) {
  const std::string name = uniqueName("selected");
  sim::CameraFeed feed(name, 64, 48, sim::CameraFeed::Mode::Selected);
  vision::SimCamera cam(name, 2000);
  EXPECT_EQ(feed.selected(), 0) << "top until the reader says";
  feed.publish(0, frame(64, 48, 1'000'000, 1));
  EXPECT_EQ(cam.read().which, kinematics::Camera::Top);
  cam.select(kinematics::Camera::Bottom);
  EXPECT_EQ(feed.selected(), 1);
  feed.publish(0, frame(64, 48, 1'033'333, 2));  // rendered before the writer saw the switch
  vision::CameraFrame f = cam.read();
  EXPECT_EQ(f.which, kinematics::Camera::Top);
  EXPECT_EQ(f.timestampUs, 1'033'333);
  feed.publish(feed.selected(), frame(64, 48, 1'066'667, 3));
  f = cam.read();
  EXPECT_EQ(f.which, kinematics::Camera::Bottom);
  EXPECT_EQ(f.yuyv[0], 3);
  // Back to the top camera: its last frame (1.033 s) is older than the last delivered, stale.
  cam.select(kinematics::Camera::Top);
  feed.publish(feed.selected(), frame(64, 48, 1'100'000, 4));
  f = cam.read();
  EXPECT_EQ(f.which, kinematics::Camera::Top);
  EXPECT_EQ(f.timestampUs, 1'100'000);
  EXPECT_EQ(cam.skipped(), 0u);
}

// Detections mode (perfect perception): a VisionFrame instead of pixels, and a reader of the
// wrong kind is told which option to use.
TEST(SimCamera, DetectionsModeDeliversVisionFramesAndRefusesAPixelReader) {
  const std::string name = uniqueName("detections");
  sim::CameraFeed feed(name, 640, 480, sim::CameraFeed::Mode::Detections);
  const std::string wrong = cameraError([&] { vision::SimCamera pixels(name, 500); });
  EXPECT_NE(wrong.find("vision.camera=perfect"), std::string::npos) << "a pixel reader opened a detections block: "
                                                                      << wrong;
  vision::SimCamera cam(name, 2000, {}, true);
  cam.select(kinematics::Camera::Bottom);
  EXPECT_EQ(feed.selected(), 1);
  vision::VisionFrame v;
  v.camera = kinematics::Camera::Bottom;
  v.ballSeen = true;
  v.ball.rrValid = true;
  v.ball.rr.distance = 812;
  v.numPosts = 1;
  v.posts[0].rr.distance = 2500;
  feed.publishDetections(v, 1'033'333);
  const vision::CameraFrame f = cam.read();
  EXPECT_EQ(f.yuyv, nullptr);
  ASSERT_NE(f.detections, nullptr);
  EXPECT_EQ(f.which, kinematics::Camera::Bottom);
  EXPECT_EQ(f.timestampUs, 1'033'333);
  EXPECT_TRUE(f.detections->ballSeen);
  EXPECT_FLOAT_EQ(f.detections->ball.rr.distance, 812);
  EXPECT_EQ(f.detections->numPosts, 1);
  sim::CameraFeed pixels(name + "-px", 64, 48, sim::CameraFeed::Mode::Selected);
  EXPECT_THROW(vision::SimCamera(name + "-px", 500, {}, true), vision::CameraError);
}

// The simulator's own cameras: robot 0 without a runswift (libagent alone), both cameras on; a
// reader thread takes every top frame as runswift's Perception thread would.
// Issue 23: the reader used to end at its first CameraError, a 3 s read deadline taken for "the
// simulator stopped"; under TSan on a loaded machine the start-up and the first render (Mesa's
// llvmpipe) took longer than that, and the reader gave up before the first frame (0 frames). It
// now ends when the test says (stopRequested), and the camera is opened before the simulation
// starts, so that no frame comes before the reader's baseline.
TEST(SimCamera, TheSimulatorStreamsBothCamerasAt30FramesPerSimulatedSecond) {
  sim::Scenario sc = simloop::scenario("cameras.scn");
  sc.robots[0].runswift = sim::RunswiftMode::None;
  sc.cameraMode = sim::CameraMode::Both;  // cameras = both: every frame time renders the two
  sim::SimulationOptions o = simloop::options("cams");
  sim::Simulation s(simloop::config(), sc, o);
  std::vector<std::int64_t> stamps;
  std::uint64_t skipped = 0, skippedBeforeFirst = 0;
  std::atomic<bool> done{false};
  // 60 s: only a simulator that hangs ends a read; the end of the test ends it at once.
  vision::SimCamera cam(s.cameraName(0), 60'000, [&] { return done.load(); });
  std::thread reader([&] {
    try {
      while (!done) {
        stamps.push_back(cam.read().timestampUs);
        skipped = cam.skipped();
        if (stamps.size() == 1) skippedBeforeFirst = skipped;  // the thread came late to its first read
      }
    } catch (const vision::CameraError&) {  // done, or the simulator hung (then too few frames below)
    }
  });
  s.start();
  for (int c = 0; c < 100; ++c) s.cycle();  // 1 s
  const std::int64_t end = s.dcmNowUs();
  done = true;
  vision::SimCamera bottom(s.cameraName(0), 1000);
  bottom.select(kinematics::Camera::Bottom);
  const vision::CameraFrame b = bottom.read();
  reader.join();
  ASSERT_GE(stamps.size(), 29u - skipped);
  for (std::size_t i = 1; i < stamps.size(); ++i) {
    const std::int64_t d = stamps[i] - stamps[i - 1];
    EXPECT_GT(d, 0) << "in order, never twice";
    if (skipped == 0) {
      EXPECT_TRUE(d == 30'000 || d == 40'000) << "30 frames/s on 10 ms DCM cycles: " << d;
    }
  }
  // Stamped with the DCM clock (from dcmStartUs), not the wall clock.
  EXPECT_GT(stamps.front(), o.dcmStartUs);
  EXPECT_LE(stamps.front(), o.dcmStartUs + 40'000 * static_cast<std::int64_t>(skippedBeforeFirst + 1));
  EXPECT_LE(stamps.back(), end);
  EXPECT_EQ(b.which, kinematics::Camera::Bottom);
  EXPECT_GE(b.timestampUs, stamps.back());
  EXPECT_GT(b.timestampUs, end - 40'000) << "the bottom camera's newest frame is the last frame time's";
  const std::uint64_t frames = s.summary().robots[0].cameraFrames;  // both cameras
  EXPECT_EQ(frames % 2, 0u);
  EXPECT_GE(frames / 2, stamps.size() + skipped);
  EXPECT_LE(frames / 2, stamps.size() + skipped + 1) << "the reader may stop one frame short";
}

// Perfect perception (issue 15): without noise the detections are the ground truth's geometry;
// with it, over many frames, the errors and the dropout are the model's (mean ~0, sd and rate
// as DetectionNoise says, within sampling error).
TEST(PerfectVision, DetectionsMatchGroundTruthWithinTheNoiseModel) {
  const sim::SimConfig config = simloop::config();
  sim::RobotSetup r;
  r.x = 0, r.y = 0, r.theta = 0;
  sim::SimWorld world(config, {r});
  const JointValues stand = sim::standPose(1.0f);
  for (int c = 0; c < 30; ++c) {
    world.command(0, stand);
    world.step10ms();
  }
  const sim::ObjectTruth me = world.robotTruth(0);
  // The ball 2.5 m ahead, where the top camera sees it.
  const double bx = me.x + 2500 * std::cos(me.heading), by = me.y + 2500 * std::sin(me.heading);
  world.placeBall(bx, by);
  world.step10ms();
  const sim::ObjectTruth b = world.ballTruth(), robot = world.robotTruth(0);
  const double dx = b.x - robot.x, dy = b.y - robot.y;
  const double trueD = std::hypot(dx, dy), trueH = std::remainder(std::atan2(dy, dx) - robot.heading, 2 * M_PI);

  sim::PerfectVisionModel exact;
  exact.noise = false;
  sim::PerfectVision clean(config.field, config.ball.radius, exact, 1);
  vision::VisionFrame f;
  clean.detect(world, 0, sim::Camera::Top, f);
  ASSERT_TRUE(f.ballSeen);
  EXPECT_NEAR(f.ball.rr.distance, trueD, 0.5);
  EXPECT_NEAR(f.ball.rr.heading, trueH, 1e-4);
  EXPECT_EQ(f.camera, kinematics::Camera::Top);
  // Facing the yellow goal (+x) from 3 m: both posts, sides told apart (its left post at +y),
  // at their true robot-relative places.
  ASSERT_EQ(f.numPosts, 2);
  for (int i = 0; i < 2; ++i) {
    const vision::PostDetection& p = f.posts[static_cast<std::size_t>(i)];
    EXPECT_EQ(p.colour, vision::Yellow);
    const double py = p.side == vision::PostSide::Left ? 700 : -700;
    EXPECT_NE(p.side, vision::PostSide::Either);
    const double pdx = config.field.goalPostX() - robot.x, pdy = py - robot.y;
    EXPECT_NEAR(p.rr.distance, std::hypot(pdx, pdy), 0.5);
    EXPECT_NEAR(p.rr.heading, std::remainder(std::atan2(pdy, pdx) - robot.heading, 2 * M_PI), 1e-4);
  }
  EXPECT_GT(f.numLinePoints, 0);
  for (int i = 0; i < f.numLinePoints; ++i) EXPECT_GT(f.linePoints[static_cast<std::size_t>(i)].rr.var[0], 0);

  // With the calibrated noise: 4000 frames.
  const sim::PerfectVisionModel model;
  sim::PerfectVision noisy(config.field, config.ball.radius, model, 7);
  int seen = 0;
  double sum = 0, sum2 = 0, sumH2 = 0;
  for (int n = 0; n < 4000; ++n) {
    noisy.detect(world, 0, sim::Camera::Top, f);
    if (!f.ballSeen) continue;
    ++seen;
    const double e = f.ball.rr.distance - trueD;
    sum += e, sum2 += e * e;
    const double eh = std::remainder(f.ball.rr.heading - trueH, 2 * M_PI);
    sumH2 += eh * eh;
  }
  const double rate = seen / 4000.0, want = model.ball.detect(trueD);
  EXPECT_NEAR(rate, want, 0.03) << "dropout as the model says at " << trueD << " mm";
  const double mean = sum / seen, sd = std::sqrt(sum2 / seen - mean * mean), sdWant = model.ball.sd(trueD);
  EXPECT_NEAR(mean, 0, 4 * sdWant / std::sqrt(seen));
  EXPECT_NEAR(sd, sdWant, 0.1 * sdWant);
  EXPECT_NEAR(std::sqrt(sumH2 / seen), model.ball.headingSd, 0.1 * model.ball.headingSd);
  // Beyond the model's range there is no ball at all.
  world.placeBall(robot.x + (model.maxBallMm + 300) * std::cos(robot.heading),
                  robot.y + (model.maxBallMm + 300) * std::sin(robot.heading));
  world.step10ms();
  clean.detect(world, 0, sim::Camera::Top, f);
  int far = 0;
  for (int n = 0; n < 200; ++n) {
    noisy.detect(world, 0, sim::Camera::Top, f);
    far += f.ballSeen;
  }
  EXPECT_EQ(far, 0);
}

}  // namespace
