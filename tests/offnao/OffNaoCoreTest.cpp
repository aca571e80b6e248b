// Off-Nao's plain classes (utils/offnao, issue 18): decoding, overlay geometry, the field view,
// image entropy and the hill climb (§4.16), plot buffers, remote keys (§3.4.3), colour training
// (§4.8) and vision re-run on a recorded frame.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "CameraTuning.hpp"
#include "Calibration.hpp"
#include "FieldView.hpp"
#include "Fixture.hpp"
#include "Overlay.hpp"
#include "PlotBuffer.hpp"
#include "RemoteControl.hpp"
#include "Stream.hpp"
#include "transmitter/OffNaoProtocol.hpp"
#include "types/FieldGeometry.hpp"

using namespace offnao::tool;
using recording::json;

namespace {
std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("offnao-" + std::to_string(::getpid()) + "-" + name)).string();
}
}  // namespace

// --- Stream ---

TEST(Stream, SplitsTheRobotsMessagesWhateverTheChunks) {
  const auto a = offnao::frame(json{{"type", "reply"}, {"to", "ping"}, {"ok", true}});
  std::vector<std::uint8_t> big(700'000, 7);  // larger than a client message may be
  const auto b = offnao::frame(big);
  std::vector<std::uint8_t> all = a;
  all.insert(all.end(), b.begin(), b.end());
  StreamSplitter s;
  std::vector<std::vector<std::uint8_t>> got;
  std::vector<std::uint8_t> p;
  for (std::size_t i = 0; i < all.size(); i += 1000) {
    s.feed(all.data() + i, std::min<std::size_t>(1000, all.size() - i));
    while (s.next(p)) got.push_back(p);
  }
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[1], big);
  EXPECT_FALSE(s.broken());
}

TEST(Stream, AHugeLengthBreaksTheStream) {
  StreamSplitter s;
  const std::uint8_t len[] = {0xFF, 0xFF, 0xFF, 0x7F};
  s.feed(len, 4);
  std::vector<std::uint8_t> p;
  EXPECT_FALSE(s.next(p));
  EXPECT_TRUE(s.broken());
  EXPECT_EQ(s.badLength(), 0x7FFFFFFFu);
}

TEST(Stream, AppliesRecordsAndCountsDamage) {
  const offnao::test::Scene scene;
  RobotState st;
  StreamCounts c;
  EXPECT_TRUE(applyPayload(st, c, json::to_cbor(recording::encode(scene.perception))));
  ASSERT_TRUE(st.perception);
  EXPECT_FLOAT_EQ(st.perception->localisation.pose.x, 1234);
  EXPECT_FLOAT_EQ(st.perception->detections.ball.centreU, 412);
  vision::CameraFrame f{scene.pixels.data(), scene.width, scene.height, 5, kinematics::Camera::Top, nullptr};
  EXPECT_TRUE(applyPayload(st, c, json::to_cbor(recording::encode(f))));
  ASSERT_TRUE(st.frame[0]);
  EXPECT_EQ(st.frame[0]->yuyv, scene.pixels);
  EXPECT_TRUE(applyPayload(st, c, json::to_cbor(json{{"type", "reply"}, {"to", "remote"}, {"ok", false}, {"reason", "no"}})));
  EXPECT_EQ(st.lastReply, "remote: refused: no");
  EXPECT_FALSE(applyPayload(st, c, {0xFF, 0x00}));                                          // not CBOR
  EXPECT_FALSE(applyPayload(st, c, json::to_cbor(json{{"type", "camera"}, {"width", "x"}})));  // wrong kind
  EXPECT_FALSE(applyPayload(st, c, json::to_cbor(json{{"type", "novelty"}})));
  // An array claiming 2^64 - 1 items (nlohmann throws even with exceptions off: found by
  // fuzz_offnao_stream), and nesting far deeper than the reader recurses safely.
  EXPECT_FALSE(applyPayload(st, c, {0xA1, 0x61, 'x', 0x9B, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF}));
  EXPECT_FALSE(applyPayload(st, c, std::vector<std::uint8_t>(100000, 0x81)));
  EXPECT_EQ(c.damaged, 4u);
  EXPECT_EQ(c.unknown, 1u);
  EXPECT_EQ(c.frames, 1u);
  EXPECT_EQ(c.messages, 8u);
}

TEST(Stream, MessagesToTheRobotParseWithItsOwnParser) {
  const auto m = subscribeMessage({"frames", "perception"}, 12);
  const auto parsed = offnao::parseClientMessage(m.data() + 4, m.size() - 4);
  ASSERT_TRUE(parsed.ok) << parsed.detail;
  const auto& sub = std::get<offnao::Subscribe>(parsed.message);
  EXPECT_EQ(sub.parts, offnao::kFrames | offnao::kPerception);
  EXPECT_DOUBLE_EQ(sub.rateHz, 12);
  const auto c = commandMessage("s3cret", "remote", json{{"enabled", true}});
  const auto pc = offnao::parseClientMessage(c.data() + 4, c.size() - 4);
  ASSERT_TRUE(pc.ok) << pc.detail;
  EXPECT_EQ(std::get<offnao::Command>(pc.message).secret, "s3cret");
}

TEST(Stream, ARecordingSteppedFrameByFrame) {
  const std::string path = tempPath("model.rsrec");
  offnao::test::writeRecording(path, offnao::test::Scene{}, 30);
  RecordingModel m(path);
  std::filesystem::remove(path);
  EXPECT_EQ(m.frames(), 1u);
  EXPECT_EQ(m.sensors().size(), 30u);
  EXPECT_EQ(m.robot(), "fixture");
  EXPECT_TRUE(m.damage().empty());
  const RobotState s = m.at(5);  // clamped
  ASSERT_TRUE(s.frame[1]);
  ASSERT_TRUE(s.perception);
  ASSERT_TRUE(s.sensors);
  EXPECT_EQ(s.sensors->sequence, 29u);  // the newest before the frame
  EXPECT_EQ(s.perception->cycle, 42u);
}

TEST(Stream, ADamagedRecordingKeepsWhatCameBefore) {
  const std::string path = tempPath("cut.rsrec");
  offnao::test::writeRecording(path, offnao::test::Scene{}, 10);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 10);  // the perception record cut
  RecordingModel m(path);
  std::filesystem::remove(path);
  EXPECT_EQ(m.frames(), 1u);
  EXPECT_TRUE(m.perceptions().empty());
  EXPECT_NE(m.damage().find("cut short"), std::string::npos) << m.damage();
  EXPECT_THROW(RecordingModel("/nonexistent/x.rsrec"), recording::RecordingError);
}

// --- Overlay ---

TEST(Overlay, DetectionsBecomeShapesOfTheirLayers) {
  offnao::test::Scene s;
  auto& d = s.perception.detections;
  d.numPosts = 1;
  d.posts[0].box = {10, 20, 30, 200};
  d.posts[0].colour = vision::Yellow;
  d.numEdges = 1;
  d.edges[0] = {0, 1, -100, 30, false, {}};  // v = 100
  const auto all = detectionShapes(d, kDetectionLayers, 640, 480);
  ASSERT_EQ(all.size(), 3u);
  const auto ball = std::find_if(all.begin(), all.end(), [](const Shape& x) { return x.layer == kBall; });
  ASSERT_NE(ball, all.end());
  EXPECT_EQ(ball->kind, Shape::Circle);
  EXPECT_FLOAT_EQ(ball->x1, 412);
  EXPECT_FLOAT_EQ(ball->x2, 25);
  EXPECT_EQ(ball->rgb, kBallRgb);
  const auto edge = std::find_if(all.begin(), all.end(), [](const Shape& x) { return x.layer == kFieldEdges; });
  EXPECT_FLOAT_EQ(edge->y1, 100);
  EXPECT_FLOAT_EQ(edge->y2, 100);
  EXPECT_FLOAT_EQ(std::fabs(edge->x2 - edge->x1), 639);
  EXPECT_EQ(detectionShapes(d, kPosts, 640, 480).size(), 1u);
  d.ballSeen = false;
  EXPECT_TRUE(detectionShapes(d, kBall, 640, 480).empty());
}

TEST(Overlay, ALineThatMissesTheImageIsNotDrawn) {
  Shape s;
  EXPECT_FALSE(clipLine(0, 1, -1000, 640, 480, s));  // v = 1000
  EXPECT_TRUE(clipLine(1, -1, 0, 640, 480, s));      // the diagonal u = v
  EXPECT_NEAR(std::hypot(s.x2 - s.x1, s.y2 - s.y1), std::hypot(479.f, 479.f), 1e-3);
}

// §4.7: the halfway line 1 m ahead of a camera 460 mm up, pitched down 0.69 rad, lies in the
// row the pinhole model puts it in, whatever the projection code does.
TEST(Overlay, FieldLinesLandWhereThePinholeModelPutsThem) {
  recording::KinematicsRecord k;
  k.cameraToRobot[1] = offnao::test::cameraPose(0.69f, 460);
  const auto g = geometryFor(k, kinematics::Camera::Bottom, 640, 480);
  AbsCoord pose;
  pose.x = -1000 - 50;  // the camera 1000 mm behind the halfway line (it sits 50 mm ahead of the origin)
  const auto shapes = fieldLineShapes(g, pose);
  const float f = kinematics::CameraIntrinsics{}.focalPx();
  const float expectV = 239.5f + f * std::tan(std::atan(460.0f / 1000) - 0.69f);
  int onHalfway = 0;
  for (const Shape& s : shapes) {
    // The halfway line's pieces are the (near) horizontal ones at the expected row.
    if (std::fabs(s.y1 - expectV) < 1.0f && std::fabs(s.y2 - expectV) < 1.0f) ++onHalfway;
  }
  EXPECT_GT(onHalfway, 5) << "expected the halfway line at v = " << expectV;
  // A pitch offset of +1 degree looks further down: the line (a below the optical axis) moves
  // up to a - 1 degree.
  CameraOffsets o;
  o.pitch = 3.14159265f / 180;
  const auto g2 = geometryFor(k, kinematics::Camera::Bottom, 640, 480, o);
  const auto up = g2.robotToPixel(kinematics::fieldToRobot(pose, {0, 0, 0}));
  const auto before = g.robotToPixel(kinematics::fieldToRobot(pose, {0, 0, 0}));
  ASSERT_TRUE(up && before);
  const float a = std::atan(460.0f / 1000) - 0.69f, deg = 3.14159265f / 180;
  EXPECT_NEAR(before->v - up->v, f * (std::tan(a) - std::tan(a - deg)), 0.2f);
  EXPECT_NEAR(up->u, before->u, 0.1f);
}

TEST(Overlay, YuvToRgbIsBt601) {
  const auto rgb = yuyvToRgb(offnao::test::uniformFrame(4, 2, 128, 128, 128), 4, 2);
  ASSERT_EQ(rgb.size(), 24u);
  for (auto c : rgb) EXPECT_EQ(c, 128);
  const auto red = yuyvToRgb(offnao::test::uniformFrame(2, 1, 76, 85, 255), 2, 1);
  EXPECT_GT(red[0], 240);
  EXPECT_LT(red[1], 20);
  EXPECT_LT(red[2], 20);
}

// --- Field view ---

TEST(FieldView, TheTransformKeepsTheFieldsAspectAndRoundTrips) {
  const FieldTransform t(740, 540);
  const PixelF c = t.toPixel(0, 0);
  EXPECT_FLOAT_EQ(c.x, 370);
  EXPECT_FLOAT_EQ(c.y, 270);
  const PixelF p = t.toPixel(1000, 500);
  EXPECT_GT(p.x, c.x);
  EXPECT_LT(p.y, c.y);  // +y is up the screen
  const PixelF back = t.toField(p.x, p.y);
  EXPECT_NEAR(back.x, 1000, 1e-2);
  EXPECT_NEAR(back.y, 500, 1e-2);
  EXPECT_LE(t.toPixel(field::FULL_LENGTH / 2, 0).x, 740.01f);
  EXPECT_GE(t.toPixel(0, field::FULL_WIDTH / 2).y, -0.01f);
}

TEST(FieldView, TheEllipseFollowsTheCovariance) {
  const Ellipse e = covarianceEllipse(400 * 400, 0, 100 * 100, 2);
  EXPECT_NEAR(e.semiMajor, 800, 1e-2);
  EXPECT_NEAR(e.semiMinor, 200, 1e-2);
  EXPECT_NEAR(e.angleRad, 0, 1e-6);
  // The same turned by 30 degrees: R diag R^T.
  const float a = 0.5235988f, c = std::cos(a), s = std::sin(a), l1 = 400 * 400, l2 = 100 * 100;
  const Ellipse r = covarianceEllipse(c * c * l1 + s * s * l2, c * s * (l1 - l2), s * s * l1 + c * c * l2, 2);
  EXPECT_NEAR(r.semiMajor, 800, 0.1);
  EXPECT_NEAR(r.semiMinor, 200, 0.1);
  EXPECT_NEAR(r.angleRad, a, 1e-4);
}

TEST(FieldView, ObstaclesAreRobotRelative) {
  const offnao::test::Scene s;
  const FieldScene f = fieldScene(s.perception.localisation);
  ASSERT_EQ(f.obstacles.size(), 1u);
  // 800 mm ahead of a robot at (1234, -1300) facing -1.2 rad.
  EXPECT_NEAR(f.obstacles[0].x, 1234 + 800 * std::cos(-1.2f), 0.1);
  EXPECT_NEAR(f.obstacles[0].y, -1300 + 800 * std::sin(-1.2f), 0.1);
  EXPECT_FLOAT_EQ(f.obstacles[0].radius, 200);
  EXPECT_NEAR(f.poseEllipse.semiMajor, 500, 1e-2);
  EXPECT_TRUE(f.ballValid);
}

TEST(FieldView, TeamMatesAreThosePresentAsTheirPacketsSay) {
  const offnao::test::Scene s;
  teamcomm::TeamData team;
  auto& m = team.mates[4];
  m.present = true;
  m.packet.player = 4;
  m.packet.pose = {-2000, 900, 1.0f};
  m.packet.ball = {300, -200};
  m.packet.ballAgeMs = 500;
  m.packet.flags = teamcomm::kFlagPenalised;
  m.sentUs = 9'000'000;
  team.mates[5].accepted = 3;  // heard once, but not present any more
  team.mates[5].packet.pose = {100, 100, 0};
  const FieldScene f = fieldScene(s.perception.localisation, team, 10'000'000);
  ASSERT_EQ(f.teammates.size(), 1u);
  EXPECT_EQ(f.teammates[0].player, 4);
  EXPECT_FLOAT_EQ(f.teammates[0].x, -2000);
  EXPECT_FLOAT_EQ(f.teammates[0].theta, 1.0f);
  EXPECT_TRUE(f.teammates[0].ballValid);
  EXPECT_FLOAT_EQ(f.teammates[0].ballAgeS, 1.5f);  // 0.5 s at sending + 1 s since
  EXPECT_TRUE(f.teammates[0].penalised);
  EXPECT_FALSE(f.teammates[0].fallen);
  m.packet.ballAgeMs = teamcomm::kBallNeverSeen;
  EXPECT_FALSE(fieldScene(s.perception.localisation, team, 10'000'000).teammates[0].ballValid);
  EXPECT_TRUE(fieldScene(s.perception.localisation).teammates.empty());
}

// --- Camera tuning (§4.16) ---

TEST(CameraTuning, EntropyOfKnownHistograms) {
  auto flat = offnao::test::uniformFrame(64, 4, 90, 100, 110);
  EXPECT_NEAR(imageEntropy(flat.data(), 64, 4), 0, 1e-12);
  // Y half 10, half 200; U and V constant: one bit.
  for (std::size_t i = 0; i < flat.size() / 2; i += 2) flat[i] = 10;
  for (std::size_t i = flat.size() / 2; i < flat.size(); i += 2) flat[i] = 200;
  EXPECT_NEAR(imageEntropy(flat.data(), 64, 4), 1, 1e-12);
  // Y uniform over 256 values: 8 bits.
  std::vector<std::uint8_t> ramp(256 * 2 * 2);
  for (std::size_t i = 0; i < 512; ++i) ramp[2 * i] = static_cast<std::uint8_t>(i);
  EXPECT_NEAR(imageEntropy(ramp.data(), 256, 2), 8, 1e-9);
}

TEST(CameraTuning, TheHillClimbFindsTheBestOfAConcaveScore) {
  std::vector<CameraControl> c = {{"exposure", 0, 510, 32, 250}, {"gain", 0, 255, 16, 64}};
  HillClimb h(c);
  const auto score = [](const std::vector<CameraControl>& s) {
    return -std::pow(s[0].value - 137, 2) - 2 * std::pow(s[1].value - 201, 2);
  };
  int guard = 0;
  while (!h.done() && guard++ < 1000) h.report(score(h.candidate()));
  EXPECT_TRUE(h.done());
  EXPECT_EQ(h.best()[0].value, 137);
  EXPECT_EQ(h.best()[1].value, 201);
  EXPECT_LT(h.trials(), 200);
  // It stays inside a control's range.
  std::vector<CameraControl> edge = {{"hue", -22, 22, 4, 20}};
  HillClimb e(edge);
  while (!e.done()) {
    EXPECT_LE(e.candidate()[0].value, 22);
    e.report(e.candidate()[0].value);  // more is better: up to the top
  }
  EXPECT_EQ(e.best()[0].value, 22);
}

// --- Plots ---

TEST(PlotBuffer, KeepsTheNewestInOrder) {
  PlotBuffer b(3);
  for (int i = 1; i <= 5; ++i) b.push(i, static_cast<float>(i * 10));
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b.value(0), 30);
  EXPECT_EQ(b.value(2), 50);
  EXPECT_EQ(b.us(0), 3);
  EXPECT_EQ(b.min(), 30);
  EXPECT_EQ(b.max(), 50);
  auto groups = sensorPlotGroups(10);
  TouchFrame f;
  f.sensors.sensors[body::Sensors::InertialAccZ] = -9.8f;
  f.sensors.sensors[body::Sensors::RFootFsrRearLeft] = 1.5f;
  f.sensors.sensors[body::Sensors::BatteryCurrent] = -1.2f;
  pushSensors(groups, f);
  ASSERT_EQ(groups.size(), 5u);
  EXPECT_FLOAT_EQ(groups[0].buffers[2].value(0), -9.8f);
  EXPECT_FLOAT_EQ(groups[1].buffers[1].value(0), 1.5f);
  EXPECT_FLOAT_EQ(groups[4].buffers[1].value(0), -1.2f);
}

// --- Remote control (§3.4.3) ---

TEST(RemoteControl, KeysRampTheWalkAndAStopIsAtOnce) {
  RemoteControl r;
  EXPECT_TRUE(r.command().is_null());  // off: nothing goes out
  EXPECT_FALSE(r.keyDown('X'));
  EXPECT_TRUE(r.keyDown('R'));
  EXPECT_TRUE(r.enabled());
  EXPECT_EQ(r.command()["body"], "stand");  // on, no key: stand, held again and again
  EXPECT_TRUE(r.keyDown('w'));
  r.tick(0.1f);
  EXPECT_FLOAT_EQ(r.forward(), 30);  // 300 mm a second, for 0.1 s
  for (int i = 0; i < 20; ++i) r.tick(0.1f);
  EXPECT_FLOAT_EQ(r.forward(), 240);  // capped
  r.keyDown('Q');
  r.tick(0.1f);
  EXPECT_NEAR(r.turn(), 0.15f, 1e-6);
  r.keyUp('W');
  r.tick(0.1f);
  EXPECT_FLOAT_EQ(r.forward(), 210);
  json c = r.command();
  EXPECT_EQ(c["body"], "walk");
  EXPECT_EQ(c["forward"].get<int>(), 210);
  EXPECT_NEAR(c["turn"].get<float>(), 0.3f, 1e-6);
  EXPECT_EQ(c["timeoutMs"].get<int>(), 500);
  r.keyDown('K');
  EXPECT_EQ(r.command()["body"], "kick");
  EXPECT_EQ(r.command()["body"], "walk");  // the kick once
  r.keyDown(' ');
  EXPECT_EQ(r.forward(), 0);
  EXPECT_EQ(r.turn(), 0);
  r.keyDown('R');
  EXPECT_FALSE(r.enabled());
  EXPECT_EQ(r.command()["body"], "release");  // the robot back to its behaviour, once
  EXPECT_TRUE(r.command().is_null());
}

// What the keys and the Camera tab send is what the robot's own parsers take
// (robot/transmitter/README.md: the remote and camera commands).
TEST(RemoteControl, TheRobotsParsersAcceptWhatTheToolSends) {
  RemoteControl r;
  r.keyDown('R');
  std::string why;
  auto stand = offnao::parseRemoteArgs(r.command(), &why);
  ASSERT_TRUE(stand) << why;
  EXPECT_EQ(stand->body.actionType, ActionCommand::Body::STAND);
  r.keyDown('W');
  r.keyDown('A');
  r.keyDown('E');
  for (int i = 0; i < 50; ++i) r.tick(0.1f);  // full speed in every direction
  auto walk = offnao::parseRemoteArgs(r.command(), &why);
  ASSERT_TRUE(walk) << why;
  EXPECT_EQ(walk->body.actionType, ActionCommand::Body::WALK);
  EXPECT_EQ(walk->body.forward, 240);
  EXPECT_EQ(walk->body.left, 120);
  EXPECT_FLOAT_EQ(walk->body.turn, -1.0f);
  r.keyDown('K');
  auto kick = offnao::parseRemoteArgs(r.command(), &why);
  ASSERT_TRUE(kick) << why;
  EXPECT_EQ(kick->body.actionType, ActionCommand::Body::KICK);
  r.keyDown('R');
  auto release = offnao::parseRemoteArgs(r.command(), &why);
  ASSERT_TRUE(release) << why;
  EXPECT_TRUE(release->release);
  for (const CameraControl& c : defaultCameraControls()) {
    for (int v : {c.min, c.value, c.max}) {
      const auto a = offnao::parseCameraArgs({{"camera", "bottom"}, {"control", c.name}, {"value", v}}, &why);
      ASSERT_TRUE(a) << c.name << "=" << v << ": " << why;
      EXPECT_TRUE(a->bottom);
      EXPECT_EQ(a->value, v);
    }
  }
}

// The Kinematic calibration tab's "Send to the robot": the change in degrees, relative, through
// the robot's own parser (roll is not sent: runswift has no roll offset).
TEST(KinematicCalibration, TheRobotsParserAcceptsTheOffsetsTheToolSends) {
  std::array<CameraOffsets, 2> change{};
  change[0].pitch = 2.5f * 3.14159265f / 180;
  change[1].yaw = -1.0f * 3.14159265f / 180;
  change[1].roll = 0.1f;
  const nlohmann::json args = calibrationArgs(change);
  EXPECT_FALSE(args.contains("roll"));
  std::string why;
  const auto a = offnao::parseCalibrationArgs(args, &why);
  ASSERT_TRUE(a) << why;
  EXPECT_TRUE(a->relative);
  EXPECT_TRUE(a->save);
  EXPECT_NEAR(*a->offsetDeg[0], 0, 1e-5);
  EXPECT_NEAR(*a->offsetDeg[1], 2.5, 1e-4);
  EXPECT_NEAR(*a->offsetDeg[2], -1.0, 1e-4);
  EXPECT_NEAR(*a->offsetDeg[3], 0, 1e-5);
}

// --- Calibration (§4.8) ---

TEST(Calibration, TrainingARectangleClassifiesItsColour) {
  offnao::test::Scene s;
  recording::CameraRecord f;
  f.width = 64;
  f.height = 48;
  f.yuyv = offnao::test::uniformFrame(64, 48, 134, 50, 198);
  ColourTraining t;
  EXPECT_EQ(t.addRect(f, 10, 10, 19, 14, vision::Orange), 50);
  EXPECT_EQ(t.addRect(f, -5, -5, 0, 0, vision::Orange), 1);  // clipped to the image
  const vision::ColourTable table = t.compile();
  EXPECT_EQ(table.classify(134, 50, 198), vision::Orange);
  EXPECT_EQ(table.classify(30, 200, 30), vision::Unclassified);
  const std::string path = tempPath("trained.ctable");
  t.saveTable(path);
  EXPECT_EQ(vision::ColourTable::load(path).classify(134, 50, 198), vision::Orange);
  std::filesystem::remove(path);
  const auto cloud = colourCloud(table, 0.3f, 0.2f, 1);
  ASSERT_FALSE(cloud.empty());
  for (const auto& p : cloud) {
    EXPECT_EQ(p.colour, vision::Orange);
    EXPECT_GE(p.x, 0);
    EXPECT_LE(p.x, 1);
  }
}

// Re-running runswift's vision on a recorded frame: an orange disc on green, with the sim colour
// table, is found where it was drawn.
TEST(Calibration, VisionReRunFindsTheBallOfARecordedFrame) {
  const std::string tablePath = std::string(SOURCE_DIR) + "/config/vision/sim.ctable";
  auto table = std::make_shared<const vision::ColourTable>(vision::ColourTable::load(tablePath));
  recording::KinematicsRecord k;
  k.cameraToRobot[1] = offnao::test::cameraPose(0.69f, 460);
  const auto g = geometryFor(k, kinematics::Camera::Bottom, 640, 480);
  const auto centre = g.robotToPixel({500, 40, field::BALL_RADIUS});
  ASSERT_TRUE(centre);
  const float dist = std::hypot(500.f - 50, 40.f, 460.f - field::BALL_RADIUS);
  const float r = kinematics::CameraIntrinsics{}.focalPx() * field::BALL_RADIUS / dist;
  recording::CameraRecord f;
  f.which = kinematics::Camera::Bottom;
  f.width = 640;
  f.height = 480;
  f.yuyv = offnao::test::uniformFrame(640, 480, 114, 90, 86);  // a green of the sim table
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u)
      if (std::hypot(u - centre->u, v - centre->v) <= r) {
        const std::size_t i = (static_cast<std::size_t>(v) * 640 + static_cast<std::size_t>(u & ~1)) * 2;
        f.yuyv[i + (u & 1) * 2] = 134;
        f.yuyv[i + 1] = 50;
        f.yuyv[i + 3] = 198;
      }
  VisionRerun rerun(table);
  const vision::VisionFrame out = rerun.run(f, k);
  ASSERT_TRUE(out.ballSeen) << "a ball of radius " << r << " px at (" << centre->u << ", " << centre->v << ")";
  EXPECT_NEAR(out.ball.centreU, centre->u, 3);
  EXPECT_NEAR(out.ball.centreV, centre->v, 3);
  recording::CameraRecord shortFrame = f;
  shortFrame.yuyv.resize(100);
  EXPECT_THROW(rerun.run(shortFrame, k), std::invalid_argument);
}
