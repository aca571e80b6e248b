// The GameController receiver module against the project's own GameController (gc_sender's
// library) over loopback: a game is followed, the chest button's penalise/unpenalise makes the
// round trip through the GameController and back, a second GameController is ignored, and v18
// status packets reach the GameController.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "GameControllerSender.hpp"
#include "NetTestUtil.hpp"
#include "gamecontroller/GameControllerReceiver.hpp"
#include "utils/speech.hpp"

namespace {

using nettest::freeUdpPort;
using nettest::waitFor;

// Runs a module's tick() on its own thread (as the ThreadWatcher would) until destroyed.
class ModuleThread {
 public:
  template <typename Make>
  explicit ModuleThread(Make make) {
    thread_ = std::thread([this, make] {
      auto module = make();
      ready_ = true;
      while (!stop_) module->tick();
    });
    while (!ready_) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ~ModuleThread() {
    stop_ = true;
    thread_.join();
  }

 private:
  std::atomic<bool> stop_{false}, ready_{false};
  std::thread thread_;
};

class SenderThread {
 public:
  SenderThread(const gcsim::SenderOptions& o, const std::string& script)
      : sender_(o, gcsim::parseGameScript(script, "test")) {
    thread_ = std::thread([this] { sender_.run(stop_); });
  }
  ~SenderThread() {
    stop_ = true;
    thread_.join();
  }
  gcsim::GameControllerSender& operator*() { return sender_; }
  gcsim::GameControllerSender* operator->() { return &sender_; }

 private:
  gcsim::GameControllerSender sender_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

struct Rig {
  int version;
  std::uint16_t robotPort = freeUdpPort();
  std::uint16_t returnPort = freeUdpPort();
  Section<gc::GameInfo> game{"game"};
  Section<ButtonPresses> buttons{"buttons"};
  Section<OwnState> own{"own"};

  explicit Rig(int v) : version(v) { speech::configure({speech::Output::None, ""}); }

  gc::GameControllerConfig robotConfig() const {
    gc::GameControllerConfig c;
    c.version = version;
    c.bindAddress = "127.0.0.1";
    c.port = robotPort;
    c.returnPort = returnPort;
    c.teamNumber = 19;
    c.playerNumber = 2;
    c.statusRateHz = 5;
    return c;
  }
  gcsim::SenderOptions senderOptions(const std::string& from = "127.0.0.1") const {
    gcsim::SenderOptions o;
    o.version = version;
    o.address = "127.0.0.1";
    o.port = robotPort;
    o.returnPort = returnPort;
    o.bindAddress = from;
    o.rateHz = 10;
    o.stopAtEnd = true;
    return o;
  }
  std::unique_ptr<ModuleThread> startRobot() {
    const auto c = robotConfig();
    return std::make_unique<ModuleThread>([this, c] {
      return std::make_unique<gc::GameControllerReceiver>(c, game, &buttons, &own);
    });
  }
  // A chest click as Motion publishes it: the newest gesture and the gesture count.
  void click() {
    buttons.write(ButtonPresses{1, ++gestures});
    std::this_thread::sleep_for(std::chrono::milliseconds(40));
  }
  std::uint32_t gestures = 0;
};

const char* kPlaying = "teams 19 1\nplayers 3\nstate PLAYING\nat 60 end\n";

TEST(GcLoopback, FollowsTheGameController) {
  Rig rig(7);
  auto robot = rig.startRobot();
  SenderThread gc(rig.senderOptions(),
                  "teams 19 1\nplayers 3\nstate READY\nat 0.3 state SET\nat 0.6 state PLAYING\n"
                  "goal 19\nat 60 end\n");
  ASSERT_TRUE(waitFor([&] { return rig.game.read().state == gc::GameState::Playing; }, 5000));
  const gc::GameInfo g = rig.game.read();
  EXPECT_EQ(g.source, gc::Source::GameController);
  EXPECT_EQ(g.ourScore, 1);
  EXPECT_EQ(g.opponentTeam, 1);
  EXPECT_EQ(g.gameControllerAddress, nettest::kLoopback);
  EXPECT_GT(g.accepted, 2u);
}

TEST(GcLoopback, V7PenaliseUnpenaliseRoundTrip) {
  Rig rig(7);
  rig.buttons.write(ButtonPresses{});
  auto robot = rig.startRobot();
  SenderThread gc(rig.senderOptions(), kPlaying);
  ASSERT_TRUE(waitFor([&] { return rig.game.read().state == gc::GameState::Playing; }, 5000));
  ASSERT_FALSE(rig.game.read().penalised);

  rig.click();
  // The GameController took the request ...
  ASSERT_TRUE(waitFor([&] { return gc->game().team(19)->players[1].penalty == 15; }, 3000));
  EXPECT_EQ(gc->game().team(19)->players[0].penalty, 0);  // only player 2
  // ... and its broadcasts now confirm the robot's penalty.
  ASSERT_TRUE(waitFor([&] {
    const auto g = rig.game.read();
    return g.penalised && !g.manualRequestPending && g.penalty == 15;
  }, 3000));

  rig.click();
  ASSERT_TRUE(waitFor([&] { return gc->game().team(19)->players[1].penalty == 0; }, 3000));
  ASSERT_TRUE(waitFor([&] {
    const auto g = rig.game.read();
    return !g.penalised && !g.manualRequestPending;
  }, 3000));
  // ALIVE (5 Hz here) besides the two requests, every one of them received.
  EXPECT_GT(gc->returnsReceived(), 2u);
  EXPECT_TRUE(gc->game().online(19, 2));
  EXPECT_GE(rig.game.read().returnsSent, gc->returnsReceived());
}

// Issue 21 over real sockets: the first chest press of each half penalises (the project's
// GameController acts only on a changed message per slot and swaps the slots at half time, as
// the 2013 one does).
TEST(GcLoopback, V7FirstPressOfEachHalfPenalises) {
  Rig rig(7);
  rig.buttons.write(ButtonPresses{});
  auto robot = rig.startRobot();
  SenderThread gc(rig.senderOptions(),
                  "teams 19 1\nplayers 3\nstate PLAYING\nat 2.5 state READY\nhalf second\n"
                  "unpenalise 19 2\nat 3 state PLAYING\nat 60 end\n");
  ASSERT_TRUE(waitFor([&] { return rig.game.read().state == gc::GameState::Playing; }, 5000));
  rig.click();
  ASSERT_TRUE(waitFor([&] { return rig.game.read().penalised; }, 2000)) << "first half";
  ASSERT_TRUE(waitFor([&] { return !rig.game.read().firstHalf; }, 5000));
  ASSERT_TRUE(waitFor([&] {
    const auto g = rig.game.read();
    return g.state == gc::GameState::Playing && !g.penalised;
  }, 5000));
  rig.click();
  ASSERT_TRUE(waitFor([&] { return rig.game.read().penalised; }, 2000)) << "second half";
  EXPECT_EQ(gc->game().teams[1].number, 19);  // the slots did swap
}

// Issue 21: several runswifts and a GameController on one host. The GameController listens for
// v7 return packets on the port it broadcasts to (3838): runswifts bound to 0.0.0.0 on that
// port would take unicast return packets meant for it. Bound to the loopback broadcast address
// (the simulator's set-up) they hear only broadcasts, and every robot shows online.
TEST(GcLoopback, SingleHostRobotsDoNotSwallowReturnPackets) {
  Rig rig(7);
  rig.returnPort = rig.robotPort;  // one port for everything, as with the real defaults
  Section<gc::GameInfo> game3{"game3"};
  auto c2 = rig.robotConfig(), c3 = rig.robotConfig();
  c2.bindAddress = c3.bindAddress = "127.255.255.255";
  c3.playerNumber = 3;
  ModuleThread r2([&] { return std::make_unique<gc::GameControllerReceiver>(c2, rig.game, nullptr, nullptr); });
  ModuleThread r3([&] { return std::make_unique<gc::GameControllerReceiver>(c3, game3, nullptr, nullptr); });
  auto o = rig.senderOptions("0.0.0.0");
  o.address = "127.255.255.255";
  SenderThread gc(o, kPlaying);
  ASSERT_TRUE(waitFor([&] {
    return rig.game.read().state == gc::GameState::Playing && game3.read().state == gc::GameState::Playing;
  }, 5000));
  ASSERT_TRUE(waitFor([&] { return gc->game().online(19, 2) && gc->game().online(19, 3); }, 3000));
}

TEST(GcLoopback, SecondGameControllerIgnored) {
  Rig rig(7);
  auto robot = rig.startRobot();
  SenderThread first(rig.senderOptions("127.0.0.1"), kPlaying);
  ASSERT_TRUE(waitFor([&] { return rig.game.read().state == gc::GameState::Playing; }, 5000));
  // Another GameController (another address on the loopback network) says the game is over.
  auto second = rig.senderOptions("127.0.0.2");
  second.returnPort = freeUdpPort();
  SenderThread other(second, "teams 19 1\nstate FINISHED\nat 60 end\n");
  ASSERT_TRUE(waitFor([&] {
    return rig.game.read().droppedCount(gc::Rejection::OtherGameController) >= 5;
  }, 5000));
  const gc::GameInfo g = rig.game.read();
  EXPECT_EQ(g.state, gc::GameState::Playing);
  EXPECT_EQ(g.gameControllerAddress, nettest::kLoopback);
}

TEST(GcLoopback, V18StatusPacketsReachTheGameController) {
  Rig rig(18);
  OwnState me;
  me.pose.x = 1500;
  me.pose.y = -250;
  rig.own.write(me);
  auto robot = rig.startRobot();
  SenderThread gc(rig.senderOptions(), "teams 19 1\nplayers 5\nstate PLAYING\nat 60 end\n");
  ASSERT_TRUE(waitFor([&] { return rig.game.read().state == gc::GameState::Playing; }, 5000));
  ASSERT_TRUE(waitFor([&] { return gc->returnsReceived() >= 2; }, 3000));
  // The button does nothing while a v18 GameController decides penalties.
  rig.click();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_FALSE(rig.game.read().penalised);
  EXPECT_EQ(gc->game().team(19)->players[1].penalty, 0);
}

TEST(GcLoopback, NotConnectedPlaysTheFallbackGame) {
  Rig rig(7);
  auto c = rig.robotConfig();
  c.connect = false;
  c.state = gc::GameState::Playing;
  {
    ModuleThread robot([&] {
      return std::make_unique<gc::GameControllerReceiver>(c, rig.game, &rig.buttons, nullptr);
    });
    ASSERT_TRUE(waitFor([&] { return rig.game.version() > 0; }, 2000));
    EXPECT_EQ(rig.game.read().source, gc::Source::Fallback);
    EXPECT_EQ(rig.game.read().state, gc::GameState::Playing);
    rig.click();
    ASSERT_TRUE(waitFor([&] { return rig.game.read().penalised; }, 2000));
  }
}

}  // namespace
