// The Off-Nao transmitter (issue 18; robot/transmitter/OffNaoTransmitter.hpp) with a loopback
// client: the stream the client asks for at its rate, camera frames through the frame slot,
// commands behind the secret and the game state, and hostile input refused and counted.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <thread>

#include "../support/OffNaoClient.hpp"
#include "recording/RecordCodec.hpp"
#include "recording/RecordingFile.hpp"
#include "recording/RecordingFormat.hpp"
#include "recording/ReplayCamera.hpp"
#include "transmitter/OffNaoTransmitter.hpp"

namespace {

using namespace offnao;
using json = nlohmann::json;

// The shared loopback client (tests/support/OffNaoClient.hpp); a send that fails fails the test.
struct Client : testsupport::OffNaoClient {
  using OffNaoClient::OffNaoClient;
  void sendRaw(const std::vector<std::uint8_t>& b) { ASSERT_TRUE(OffNaoClient::sendRaw(b)); }
  void send(const json& j) { sendRaw(frame(j)); }
};

struct Robot {
  Blackboard bb;
  std::shared_ptr<OffNaoFrameSlot> slot = std::make_shared<OffNaoFrameSlot>();
  std::shared_ptr<OffNaoStats> stats = std::make_shared<OffNaoStats>();
  std::shared_ptr<recording::Recorder> recorder;
  std::shared_ptr<RemoteControl> remote = std::make_shared<RemoteControl>();
  std::unique_ptr<OffNaoTransmitter> tx;
  std::atomic<bool> stop{false};
  std::thread thread;
  std::string recordPath;

  explicit Robot(OffNaoConfig c, std::shared_ptr<vision::Camera> camera = nullptr) {
    c.port = 0;
    recording::RecordingConfig rc;
    recordPath = (std::filesystem::temp_directory_path() / ("rs-offnao-" + std::to_string(::getpid()) + ".rsrec")).string();
    rc.path = recordPath;
    recorder = std::make_shared<recording::Recorder>(rc, "test");
    tx = std::make_unique<OffNaoTransmitter>(c, bb, slot, recorder, stats, "test", remote, std::move(camera));
    thread = std::thread([this] {
      while (!stop) tx->tick();
    });
  }
  ~Robot() {
    stop = true;
    thread.join();
    tx.reset();
    recorder->stop();
    std::filesystem::remove(recordPath);
  }
  std::uint16_t port() const { return tx->port(); }
};

// Perception's side of the frame tap: a width x height frame of `fill` handed to the slot every
// `periodMs` on a thread of its own, until stop() (or the end of the scope).
class FramePump {
 public:
  FramePump(Robot& robot, int width, int height, std::uint8_t fill, int periodMs)
      : thread_([this, &robot, width, height, fill, periodMs] {
          std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 2, fill);
          vision::CameraFrame f;
          f.yuyv = pixels.data();
          f.width = width;
          f.height = height;
          MotionBlackboard m;
          PerceptionBlackboard p;
          loc::LocalisationState l;
          ActionCommand::All a;
          gc::GameInfo g;
          teamcomm::TeamData team;
          while (!stop_) {
            f.timestampUs = static_cast<std::int64_t>(++cycles_);
            robot.slot->perceptionTick({f, true, m, p, l, a, g, team, 0});
            std::this_thread::sleep_for(std::chrono::milliseconds(periodMs));
          }
        }) {}
  ~FramePump() { stop(); }
  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  std::uint64_t cycles() const { return cycles_; }

 private:
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> cycles_{0};
  std::thread thread_;  // last: it starts once the counters above exist
};

OffNaoConfig withSecret() {
  OffNaoConfig c;
  c.secret = "s3cret";
  return c;
}

TEST(OffNao, StreamsWhatTheClientAsksForAtItsRate) {
  Robot robot(withSecret());
  loc::LocalisationState l;
  l.pose.x = 1234;
  robot.bb.localisation.write(l);
  MotionBlackboard m;
  m.sensors.sonar[0] = 0.55f;
  robot.bb.motion.write(m);
  Client c(robot.port());
  ASSERT_TRUE(c.connected());
  const json hello = c.receive();
  ASSERT_EQ(hello.value("type", ""), "hello");
  EXPECT_EQ(hello.value("major", 0), recording::kMajorVersion);
  c.send({{"type", "subscribe"}, {"parts", {"perception", "sensors"}}, {"rateHz", 10}});
  EXPECT_TRUE(c.receiveType("reply").value("ok", false));
  int perception = 0, sensors = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(1000);
  while (std::chrono::steady_clock::now() < until) {
    const json j = c.receive();
    ASSERT_FALSE(j.is_null());
    if (j["type"] == "perception") {
      ++perception;
      EXPECT_FLOAT_EQ(recording::decodePerception(j).localisation.pose.x, 1234);
    }
    if (j["type"] == "sensors") {
      ++sensors;
      EXPECT_FLOAT_EQ(recording::decodeSensors(j).sensors.sonar[0], 0.55f);
    }
    EXPECT_NE(j["type"], "camera");  // not asked for
  }
  std::printf("10 Hz asked: %d perception and %d sensor records in 1 s\n", perception, sensors);
  EXPECT_GE(perception, 5);   // loosely: 10 a second asked, not 1, not 50
  EXPECT_LE(perception, 12);
  EXPECT_NEAR(perception, sensors, 1);  // sent together; the second may fall past the window
  // Rate 0 stops the stream.
  c.send({{"type", "subscribe"}, {"parts", {"perception"}}, {"rateHz", 0}});
  c.receiveType("reply");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(robot.stats->refusedTotal(), 0u);
}

TEST(OffNao, CameraFramesComeThroughTheSlotWithoutHoldingPerception) {
  Robot robot(withSecret());
  FramePump perception(robot, 320, 240, 0x55, 10);  // a frame every 10 ms, through the tap
  Client c(robot.port());
  c.receive();
  c.send({{"type", "subscribe"}, {"parts", {"frames"}}, {"rateHz", 5}});
  int frames = 0;
  for (int i = 0; i < 50 && frames < 3; ++i) {
    const json j = c.receive();
    ASSERT_FALSE(j.is_null());
    if (j["type"] != "camera") continue;
    const recording::CameraRecord r = recording::decodeCamera(j);
    EXPECT_EQ(r.width, 320);
    EXPECT_EQ(r.yuyv.size(), 320u * 240 * 2);
    EXPECT_EQ(r.yuyv[100], 0x55);
    ++frames;
  }
  perception.stop();
  EXPECT_EQ(frames, 3);
  std::printf("Perception cycles %llu, frames it could not hand over (slot busy) %llu\n",
              static_cast<unsigned long long>(perception.cycles()), static_cast<unsigned long long>(robot.slot->busy()));
}

TEST(OffNao, CommandsNeedTheSecretAndAreRefusedWhileTheGameIsOn) {
  Robot robot(withSecret());
  Client c(robot.port());
  c.receive();
  const auto command = [&](const std::string& secret, const std::string& cmd, const json& args) {
    c.send({{"type", "command"}, {"secret", secret}, {"command", cmd}, {"args", args}});
    return c.receiveType("reply");
  };
  json r = command("wrong", "record", {{"action", "start"}});
  EXPECT_FALSE(r.value("ok", true));
  EXPECT_EQ(robot.stats->refusedCount(Rejection::BadSecret), 1u);
  EXPECT_FALSE(robot.recorder->active());

  r = command("s3cret", "record", {{"action", "start"}});
  EXPECT_TRUE(r.value("ok", false)) << r.dump();
  EXPECT_TRUE(robot.recorder->active());
  r = command("s3cret", "record", {{"action", "stop"}});
  EXPECT_TRUE(r.value("ok", false));
  EXPECT_FALSE(robot.recorder->active());
  EXPECT_TRUE(std::filesystem::exists(robot.recordPath));

  gc::GameInfo g;
  g.source = gc::Source::GameController;
  g.state = gc::GameState::Playing;
  robot.bb.game.write(g);
  r = command("s3cret", "record", {{"action", "start"}});
  EXPECT_FALSE(r.value("ok", true));
  EXPECT_NE(r.value("reason", "").find("game on"), std::string::npos) << r.dump();
  EXPECT_EQ(robot.stats->refusedCount(Rejection::GameOn), 1u);
  EXPECT_FALSE(robot.recorder->active());
  g.state = gc::GameState::Finished;
  robot.bb.game.write(g);

  EXPECT_FALSE(command("s3cret", "selfdestruct", json::object()).value("ok", true));
  EXPECT_EQ(robot.stats->refusedCount(Rejection::UnknownCommand), 1u);
  EXPECT_FALSE(command("s3cret", "remote", {{"forward", 100}}).value("ok", true));  // no body
  EXPECT_EQ(robot.stats->refusedCount(Rejection::BadField), 1u);
  EXPECT_EQ(robot.stats->commands.load(), 2u);
}

// What Perception does with behaviour's command each cycle (PerceptionAdapter: tap->steer()).
ActionCommand::All steered(RemoteControl& remote, const gc::GameInfo& game = {}) {
  ActionCommand::All behaviour;
  behaviour.body.actionType = ActionCommand::Body::GOALIE_SIT;  // what behaviour wanted
  behaviour.head.yaw = 0.7f;
  remote.steer(behaviour, game);
  return behaviour;
}

// Remote control (§3.4.3): the desktop's body replaces behaviour's while it holds, then the robot
// stands (a lost connection stops it); release hands back to behaviour; a game on ends it.
TEST(OffNao, RemoteControlDrivesUntilItLapsesIsReleasedOrTheGameStarts) {
  Robot robot(withSecret());
  const auto command = [&](Client& c, const std::string& secret, const json& args) {
    c.send({{"type", "command"}, {"secret", secret}, {"command", "remote"}, {"args", args}});
    return c.receiveType("reply");
  };
  EXPECT_EQ(steered(*robot.remote).body.actionType, ActionCommand::Body::GOALIE_SIT);  // off: behaviour's
  {
    Client c(robot.port());
    c.receive();
    json r = command(c, "s3cret", {{"body", "walk"}, {"forward", 100}, {"left", -20}, {"turn", 0.25}, {"timeoutMs", 300}});
    ASSERT_TRUE(r.value("ok", false)) << r.dump();
    EXPECT_EQ(r.value("reason", ""), "remote walk forward 100 left -20 turn 0.25 for 300 ms");
    ActionCommand::All a = steered(*robot.remote);
    EXPECT_EQ(a.body.actionType, ActionCommand::Body::WALK);
    EXPECT_EQ(a.body.forward, 100);
    EXPECT_EQ(a.body.left, -20);
    EXPECT_FLOAT_EQ(a.body.turn, 0.25f);
    EXPECT_FLOAT_EQ(a.head.yaw, 0.7f);  // behaviour's head stays

    r = command(c, "s3cret", {{"body", "kick"}, {"forward", 150}, {"left", 40}, {"power", 0.5}});
    ASSERT_TRUE(r.value("ok", false)) << r.dump();
    a = steered(*robot.remote);
    EXPECT_EQ(a.body.actionType, ActionCommand::Body::KICK);
    EXPECT_FLOAT_EQ(a.body.power, 0.5f);

    // Refused: each names what is wrong, and remote control keeps the last good command.
    for (const json& bad : {json{{"body", "fly"}}, json{{"body", "walk"}, {"forward", 1000}},
                            json{{"body", "walk"}, {"turn", "left"}}, json{{"body", "walk"}, {"timeoutMs", 5}},
                            json{{"forward", 10}}}) {
      r = command(c, "s3cret", bad);
      EXPECT_FALSE(r.value("ok", true)) << bad.dump();
      EXPECT_EQ(r.value("reason", "").rfind("bad field: ", 0), 0u) << r.dump();
    }
    EXPECT_FALSE(command(c, "wrong", {{"body", "stand"}}).value("ok", true));
    EXPECT_EQ(steered(*robot.remote).body.actionType, ActionCommand::Body::KICK);

    r = command(c, "s3cret", {{"body", "walk"}, {"forward", 80}, {"timeoutMs", 200}});
    ASSERT_TRUE(r.value("ok", false));
  }  // the connection is lost with the robot walking
  // The hold is the thing under test: after 200 ms of no command the robot must stand.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ActionCommand::All a = steered(*robot.remote);
  EXPECT_EQ(a.body.actionType, ActionCommand::Body::STAND) << "a lost connection stops the robot";
  EXPECT_EQ(a.body.forward, 0);
  EXPECT_TRUE(robot.remote->on());
  EXPECT_GT(robot.remote->lapsed(), 0u);

  Client c(robot.port());
  c.receive();
  EXPECT_TRUE(command(c, "s3cret", {{"body", "release"}}).value("ok", false));
  EXPECT_FALSE(robot.remote->on());
  EXPECT_EQ(steered(*robot.remote).body.actionType, ActionCommand::Body::GOALIE_SIT);  // behaviour again

  // A game that starts ends it at once, in Perception's own cycle; then commands are refused.
  ASSERT_TRUE(command(c, "s3cret", {{"body", "walk"}, {"forward", 50}, {"timeoutMs", 2000}}).value("ok", false));
  gc::GameInfo g;
  g.source = gc::Source::GameController;
  g.state = gc::GameState::Ready;
  EXPECT_EQ(steered(*robot.remote, g).body.actionType, ActionCommand::Body::GOALIE_SIT);
  EXPECT_FALSE(robot.remote->on());
  EXPECT_EQ(robot.remote->endedByGame(), 1u);
  robot.bb.game.write(g);
  const json r = command(c, "s3cret", {{"body", "walk"}});
  EXPECT_FALSE(r.value("ok", true));
  EXPECT_EQ(r.value("reason", "").rfind("game on: ", 0), 0u) << r.dump();
  EXPECT_FALSE(robot.remote->on());
  EXPECT_EQ(robot.remote->received(), 4u);  // walk, kick, walk, walk
}

// A camera with controls as the transmitter sees one: what it was asked to set.
class ControlledCamera final : public vision::Camera {
 public:
  vision::CameraFrame read() override { return {}; }
  void select(kinematics::Camera) override {}
  // The transmitter's thread (the test reads what it set after the reply: a lock, as TCP is no
  // synchronisation a thread sanitizer sees).
  std::string setControl(kinematics::Camera which, std::uint32_t id, std::int32_t value) override {
    if (value == 9999) return "camera /dev/video0: VIDIOC_S_CTRL id 0x980911 = 9999: Numerical result out of range";
    std::lock_guard<std::mutex> lock(mutex_);
    set_.push_back({which, id, value});
    return "";
  }
  bool hasControls() const override { return true; }
  struct Set {
    kinematics::Camera which;
    std::uint32_t id;
    std::int32_t value;
  };
  std::vector<Set> set() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return set_;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<Set> set_;
};

TEST(OffNao, CameraCommandsSetOneControlOnTheCameraOrSayWhyNot) {
  auto camera = std::make_shared<ControlledCamera>();
  Robot robot(withSecret(), camera);
  Client c(robot.port());
  c.receive();
  const auto command = [&](const json& args) {
    c.send({{"type", "command"}, {"secret", "s3cret"}, {"command", "camera"}, {"args", args}});
    return c.receiveType("reply");
  };
  json r = command({{"control", "exposure"}, {"value", 40}});
  ASSERT_TRUE(r.value("ok", false)) << r.dump();
  EXPECT_EQ(r.value("reason", ""), "camera top exposure=40");
  r = command({{"control", "autowhitebalance"}, {"value", 1}, {"camera", "bottom"}});
  ASSERT_TRUE(r.value("ok", false)) << r.dump();
  r = command({{"control", 19}, {"value", -3}});  // V4L2_CID_BASE + 19: V4L2_CID_GAIN
  ASSERT_TRUE(r.value("ok", false)) << r.dump();
  const auto set = camera->set();
  ASSERT_EQ(set.size(), 3u);
  EXPECT_EQ(set[0].which, kinematics::Camera::Top);
  EXPECT_EQ(set[0].id, 0x00980911u);  // V4L2_CID_EXPOSURE
  EXPECT_EQ(set[0].value, 40);
  EXPECT_EQ(set[1].which, kinematics::Camera::Bottom);
  EXPECT_EQ(set[1].id, 0x0098090Cu);  // V4L2_CID_AUTO_WHITE_BALANCE
  EXPECT_EQ(set[2].id, 0x00980913u);
  EXPECT_EQ(set[2].value, -3);

  r = command({{"control", "exposure"}, {"value", 9999}});  // the driver refuses it
  EXPECT_FALSE(r.value("ok", true));
  EXPECT_EQ(r.value("reason", "").rfind("command failed: camera top exposure=9999: camera /dev/video0", 0), 0u)
      << r.dump();
  for (const json& bad : {json{{"control", "focus"}, {"value", 1}}, json{{"control", "gain"}},
                          json{{"control", "gain"}, {"value", 1.5}}, json{{"control", 70000}, {"value", 1}},
                          json{{"control", "gain"}, {"value", 1}, {"camera", "left"}}}) {
    r = command(bad);
    EXPECT_FALSE(r.value("ok", true)) << bad.dump();
    EXPECT_EQ(r.value("reason", "").rfind("bad field: ", 0), 0u) << r.dump();
  }
  EXPECT_EQ(camera->set().size(), 3u);
  EXPECT_EQ(robot.stats->commands.load(), 3u);
}

TEST(OffNao, CamerasWithoutControlsRefuseTheCameraCommandSayingWhy) {
  const auto ask = [](std::shared_ptr<vision::Camera> camera) {
    Robot robot(withSecret(), std::move(camera));
    Client c(robot.port());
    c.receive();
    c.send({{"type", "command"}, {"secret", "s3cret"}, {"command", "camera"},
            {"args", {{"control", "gain"}, {"value", 10}}}});
    json r = c.receiveType("reply");
    EXPECT_EQ(robot.stats->refusedCount(Rejection::Unsupported), 1u);
    return r;
  };
  json r = ask(nullptr);
  EXPECT_FALSE(r.value("ok", true));
  EXPECT_NE(r.value("reason", "").find("there is no camera"), std::string::npos) << r.dump();

  // A replay's camera: its frames are a recording's.
  const std::string path =
      (std::filesystem::temp_directory_path() / ("rs-offnao-replay-" + std::to_string(::getpid()) + ".rsrec")).string();
  { recording::RecordingWriter w(path, 1 << 20, recording::header("test", "camera command")); }
  recording::ReplaySource::Settings rs;
  rs.path = path;
  auto source = std::make_shared<recording::ReplaySource>(rs);
  r = ask(std::make_shared<recording::ReplayCamera>(source, [] { return false; }));
  EXPECT_FALSE(r.value("ok", true));
  EXPECT_EQ(r.value("reason", "").rfind("unsupported: camera top gain=10: the camera is a replay of " + path, 0), 0u)
      << r.dump();
  std::filesystem::remove(path);
}

TEST(OffNao, WithoutASecretConfiguredNoCommandIsTaken) {
  Robot robot(OffNaoConfig{});
  Client c(robot.port());
  c.receive();
  c.send({{"type", "command"}, {"secret", ""}, {"command", "record"}, {"args", {{"action", "start"}}}});
  EXPECT_FALSE(c.receiveType("reply").value("ok", true));
  EXPECT_FALSE(robot.recorder->active());
  EXPECT_EQ(robot.stats->refusedCount(Rejection::BadSecret), 1u);
}

TEST(OffNao, HostileInputIsRefusedAndCounted) {
  OffNaoConfig cfg = withSecret();
  cfg.maxClients = 2;
  Robot robot(cfg);
  Client c(robot.port());
  ASSERT_EQ(c.receive().value("type", ""), "hello");
  c.send({{"type", "teleport"}});
  EXPECT_FALSE(c.receiveType("reply").value("ok", true));
  c.sendRaw(frame(std::vector<std::uint8_t>{0xFF, 0x00, 0x13}));  // not CBOR
  EXPECT_FALSE(c.receiveType("reply").value("ok", true));
  c.send({{"type", "subscribe"}, {"parts", {"everything"}}});
  EXPECT_FALSE(c.receiveType("reply").value("ok", true));
  c.send({{"type", "subscribe"}, {"rateHz", 1e9}});
  EXPECT_FALSE(c.receiveType("reply").value("ok", true));
  c.send(json::array({1, 2}));
  EXPECT_FALSE(c.receiveType("reply").value("ok", true));
  EXPECT_EQ(robot.stats->refusedCount(Rejection::UnknownType), 1u);
  EXPECT_EQ(robot.stats->refusedCount(Rejection::BadCbor), 2u);
  EXPECT_EQ(robot.stats->refusedCount(Rejection::UnknownPart), 1u);
  EXPECT_EQ(robot.stats->refusedCount(Rejection::BadField), 1u);
  // The connection still works after all that.
  c.send({{"type", "ping"}});
  EXPECT_TRUE(c.receiveType("reply").value("ok", false));

  // A flood of connections: beyond maxclients each is closed at once; the client stays served.
  {
    Client second(robot.port());
    ASSERT_EQ(second.receive().value("type", ""), "hello");
    std::vector<std::unique_ptr<Client>> flood;
    for (int i = 0; i < 8; ++i) flood.push_back(std::make_unique<Client>(robot.port()));
    for (auto& f : flood) EXPECT_TRUE(f->closedByPeer());
    EXPECT_EQ(robot.stats->refusedCount(Rejection::TooManyClients), 8u);
    c.send({{"type", "ping"}});
    EXPECT_TRUE(c.receiveType("reply").value("ok", false));
  }

  // A half-sent message, then the client goes: nothing taken, nothing crashes.
  {
    Client cut(robot.port());
    cut.receive();
    std::vector<std::uint8_t> m = frame(json{{"type", "ping"}});
    m.resize(m.size() - 2);
    cut.sendRaw(m);
  }
  // A huge length ends the connection.
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  Client huge(robot.port());
  ASSERT_EQ(huge.receive().value("type", ""), "hello");
  huge.sendRaw({0xFF, 0xFF, 0xFF, 0x7F, 1, 2, 3});
  EXPECT_TRUE(huge.closedByPeer());
  EXPECT_EQ(robot.stats->refusedCount(Rejection::TooLong), 1u);
  c.send({{"type", "ping"}});
  EXPECT_TRUE(c.receiveType("reply").value("ok", false));
}

TEST(OffNao, ConnectionsFromOutsideTheAllowedNetworksAreClosed) {
  OffNaoConfig cfg = withSecret();
  cfg.allow = parseNetworks("10.0.0.0/8, 192.168.7.0/24", "offnao.allow");
  Robot robot(cfg);
  Client c(robot.port());
  EXPECT_TRUE(c.closedByPeer());
  EXPECT_EQ(robot.stats->refusedCount(Rejection::NotAllowed), 1u);
  EXPECT_THROW(parseNetworks("10.0.0.0/33", "offnao.allow"), std::invalid_argument);
  EXPECT_THROW(parseNetworks("ten.0.0.1", "offnao.allow"), std::invalid_argument);
}

TEST(OffNao, ASlowClientLosesMessagesNotTheRobot) {
  OffNaoConfig cfg = withSecret();
  cfg.queueKb = 64;
  Robot robot(cfg);
  FramePump perception(robot, 640, 480, 0x10, 5);
  {
    Client c(robot.port());
    c.receive();
    c.send({{"type", "subscribe"}, {"parts", {"frames", "perception"}}, {"rateHz", 30}});
    // ...and never reads again.
    for (int i = 0; i < 40 && robot.stats->dropped.load() == 0; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  perception.stop();
  EXPECT_GT(robot.stats->dropped.load(), 0u);
}

// A robot with a 64 KiB queue per client, Perception handing it 640x480 frames every 5 ms, and
// a client subscribed to 30 frames a second that reads nothing after its hello: its queue is
// full (a frame, 600 KiB, goes in whole; what comes behind it is dropped).
struct BehindClient {
  static OffNaoConfig smallQueue() {
    OffNaoConfig c = withSecret();
    c.queueKb = 64;
    return c;
  }
  Robot robot{smallQueue()};
  FramePump perception{robot, 640, 480, 0x10, 5};
  Client c{robot.port()};
  BehindClient() {
    c.receive();
    c.send({{"type", "subscribe"}, {"parts", {"frames"}}, {"rateHz", 30}});
  }
  // True once `more` further stream messages were dropped (within 2 s).
  bool dropped(std::uint64_t more) {
    const std::uint64_t from = robot.stats->dropped.load();
    for (int i = 0; i < 100 && robot.stats->dropped.load() < from + more; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    return robot.stats->dropped.load() >= from + more;
  }
};

// A client behind on the stream still gets every answer: the commands it sends are answered past
// the full queue (Off-Nao's Auto Tune waits for each camera command's reply; one dropped reply
// stalled it for good in a TSan run, the queue full of frames). Without that rule this fails.
TEST(OffNao, ASlowClientLosesStreamMessagesButNotItsAnswers) {
  BehindClient b;
  ASSERT_TRUE(b.dropped(1));  // not reading: the queue is full
  b.c.send({{"type", "command"}, {"secret", "wrong"}, {"command", "record"}, {"args", {{"action", "start"}}}});
  for (int i = 0; i < 100 && b.robot.stats->refusedCount(Rejection::BadSecret) == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_EQ(b.robot.stats->refusedCount(Rejection::BadSecret), 1u);
  ASSERT_TRUE(b.dropped(2));  // the queue was still full when the refusal was answered
  json answer;
  for (int i = 0; i < 200 && answer.is_null(); ++i) {
    const json j = b.c.receive();
    ASSERT_FALSE(j.is_null()) << "the robot stopped sending after " << i << " messages";
    if (j.value("type", "") == "reply" && j.value("to", "") == "command") answer = j;
  }
  ASSERT_FALSE(answer.is_null()) << "no answer to the command in 200 messages";
  EXPECT_FALSE(answer.value("ok", true));
  EXPECT_NE(answer.value("reason", "").find("wrong secret"), std::string::npos) << answer.dump();
}

// ...but a client that reads not even its answers is not given memory without end: past 64 KiB
// of them behind the full queue it is closed.
TEST(OffNao, AClientThatLeavesItsAnswersUnreadIsClosed) {
  BehindClient b;
  ASSERT_TRUE(b.dropped(1));
  // A ping's answer is about 40 bytes: 4000 of them are well past the slack.
  std::vector<std::uint8_t> pings;
  for (int i = 0; i < 4000; ++i) {
    const std::vector<std::uint8_t> one = frame(json{{"type", "ping"}});
    pings.insert(pings.end(), one.begin(), one.end());
  }
  b.c.sendRaw(pings);
  for (int i = 0; i < 150 && b.robot.stats->clients.load() > 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(b.robot.stats->clients.load(), 0u);  // (closed with unread input: a reset, not an end of stream)
}

}  // namespace

namespace {

TEST(OffNao, APortAnotherProcessHoldsIsToldAndTriedAgainWithoutAThrow) {
  Robot first(withSecret());
  OffNaoConfig c = withSecret();
  c.port = first.port();
  Blackboard bb;
  auto stats = std::make_shared<OffNaoStats>();
  offnao::OffNaoTransmitter second(c, bb, nullptr, nullptr, stats, "second");
  EXPECT_EQ(second.port(), 0);
  second.tick();  // idles, does not throw
  Client client(first.port());
  EXPECT_EQ(client.receive().value("robot", ""), "test");  // the first one still serves
}

}  // namespace
