// Each chest-button gesture (§6.13, digest §1.3.2) gives its action and nothing else: exactly
// one system command (or none), the mode change it should, no click passed to runswift unless
// libagent does not handle that length, nothing spoken.
#include <gtest/gtest.h>
#include <unistd.h>

#include <optional>
#include <string>

#include "InProcessRunswift.hpp"
#include "TestSupport.hpp"

using namespace dcmhost;
using libagent::AgentMode;
using libagent::SystemCommand;
using testsupport::hostConfig;

namespace {
void press(DcmHost& h, bool chest, bool bumper) {
  h.sensors().sensors[body::Sensors::ChestBoardButton] = chest ? 1.0f : 0.0f;
  h.sensors().sensors[body::Sensors::RFootBumperLeft] = bumper ? 1.0f : 0.0f;
}

// n taps (3 cycles pressed, 6 released), then 30 cycles released so the click completes.
void tap(DcmHost& h, int n, bool bumper = false) {
  for (int i = 0; i < n; ++i) {
    press(h, true, bumper);
    h.run(3);
    press(h, false, bumper);
    h.run(6);
  }
  press(h, false, false);
  h.run(30);
}

// tap() with a runswift attached that keeps sending `pose`: whether libagent told it "standing"
// (control given back) in the 30 released cycles.
bool tapWithRunswift(DcmHost& h, testsupport::InProcessRunswift& rs, const JointValues& pose, int n,
                     bool bumper = false) {
  for (int i = 0; i < 9 * n; ++i) {
    press(h, i % 9 < 3, bumper);
    rs.step(pose);
    h.cycle();
  }
  bool standing = false;
  for (int i = 0; i < 30; ++i) {
    press(h, false, false);
    standing |= rs.step(pose).standing;
    h.cycle();
  }
  return standing;
}

void hold(DcmHost& h, int cycles, bool bumper = false) {
  press(h, true, bumper);
  h.run(static_cast<std::uint64_t>(cycles));
  press(h, false, false);
  h.run(30);
}

// A host with a runswift attached that has read its first touch frame: the clicks that follow
// are the test's.
struct AttachedRunswift {
  explicit AttachedRunswift(const std::string& tag) : host(hostConfig(tag)), runswift(host.config().agent.names) {
    host.cycle();
    runswift.touch.read();
  }
  DcmHost host;
  testsupport::InProcessRunswift runswift;
};

struct Expect {
  std::optional<SystemCommand> command;
  AgentMode mode = AgentMode::NoContact;
  bool headLimp = false;
  std::uint64_t passed = 0;
};

void check(const DcmHost& h, const Expect& e, const char* what) {
  SCOPED_TRACE(what);
  const auto s = h.status();
  if (e.command) {
    ASSERT_EQ(h.commands().size(), 1u);
    EXPECT_EQ(h.commands()[0].command, *e.command) << libagent::name(h.commands()[0].command);
  } else {
    EXPECT_TRUE(h.commands().empty());
  }
  EXPECT_EQ(s.mode, e.mode) << libagent::name(s.mode);
  EXPECT_EQ(s.headLimp, e.headLimp);
  EXPECT_EQ(s.counters.passedClicks, e.passed);
  EXPECT_TRUE(h.spoken().empty());
}
}  // namespace

TEST(Buttons, TwoClicksToggleStiffness) {
  DcmHost h(hostConfig("b2"));
  h.run(5);
  tap(h, 2);
  check(h, {std::nullopt, AgentMode::Limp}, "2 clicks");
  // Limp blinks the chest green.
  bool green = false, red = false;
  for (int i = 0; i < 100; ++i) {
    h.cycle();
    green |= h.dcm().last()->leds[body::LEDs::ChestGreen] == 1.0f;
    red |= h.dcm().last()->leds[body::LEDs::ChestRed] == 1.0f;
  }
  EXPECT_TRUE(green);
  EXPECT_FALSE(red);
  tap(h, 2);
  check(h, {std::nullopt, AgentMode::NoContact}, "2 more clicks: no runswift is asking, so no contact");
}

TEST(Buttons, TwoClicksTakeStiffnessFromRunswiftAndGiveItBack) {
  DcmHost h(hostConfig("b2rs"));
  testsupport::InProcessRunswift rs(h.config().agent.names);
  const JointValues pose = testsupport::holdPose(h);
  rs.takeControl(h, pose);
  ASSERT_EQ(h.status().mode, AgentMode::Runswift);
  EXPECT_FALSE(tapWithRunswift(h, rs, pose, 2));
  EXPECT_EQ(h.status().mode, AgentMode::Limp);
  for (float s : h.dcm().last()->stiffnesses) EXPECT_EQ(s, 0.0f);
  // Stiffness back: runswift is asking, so it gets control with a new standing event.
  EXPECT_TRUE(tapWithRunswift(h, rs, pose, 2));
  EXPECT_EQ(h.status().mode, AgentMode::Runswift);
  EXPECT_GT(h.dcm().last()->stiffnesses[body::Joints::LKneePitch], 0.0f);
  EXPECT_TRUE(h.commands().empty());
  EXPECT_EQ(h.status().counters.passedClicks, 0u);
}

TEST(Buttons, TwoClicksWithABumperToggleTheHeadOnly) {
  DcmHost h(hostConfig("b2b"));
  testsupport::InProcessRunswift rs(h.config().agent.names);
  const JointValues pose = testsupport::holdPose(h);
  rs.takeControl(h, pose);
  tapWithRunswift(h, rs, pose, 2, true);
  check(h, {std::nullopt, AgentMode::Runswift, true}, "2 clicks + bumper");
  const auto* f = h.dcm().last();
  EXPECT_EQ(f->stiffnesses[body::Joints::HeadYaw], 0.0f);
  EXPECT_EQ(f->stiffnesses[body::Joints::HeadPitch], 0.0f);
  EXPECT_EQ(f->stiffnesses[body::Joints::LKneePitch], 0.8f) << "the body stays runswift's";
  EXPECT_EQ(f->leds[body::LEDs::LeftEyeRed0], 1.0f) << "top eye segment shows the limp head";
  EXPECT_EQ(f->leds[body::LEDs::RightEyeRed0], 1.0f);
}

// The gestures that ask for one system command and change nothing else (runswift not
// attached): one row each, taps or a hold, with or without a foot bumper.
struct CommandGesture {
  const char* name;  // the test's name and the host's
  int taps;          // 0: a hold of holdCycles
  int holdCycles;
  bool bumper;
  SystemCommand command;
};

class CommandGestures : public ::testing::TestWithParam<CommandGesture> {};

TEST_P(CommandGestures, GiveTheirCommandAndNothingElse) {
  const CommandGesture& g = GetParam();
  DcmHost h(hostConfig(g.name));
  if (g.taps > 0)
    tap(h, g.taps, g.bumper);
  else
    hold(h, g.holdCycles, g.bumper);
  check(h, {g.command}, g.name);
}

INSTANTIATE_TEST_SUITE_P(
    Buttons, CommandGestures,
    ::testing::Values(CommandGesture{"ThreeClicksStartRunswift", 3, 0, false, SystemCommand::StartRunswift},
                      CommandGesture{"ThreeClicksWithABumperRestartNaoqi", 3, 0, true, SystemCommand::RestartNaoqi},
                      CommandGesture{"FourClicksRestartNetworking", 4, 0, false, SystemCommand::RestartNetworking},
                      CommandGesture{"FourClicksWithABumperFlashTheChestBoard", 4, 0, true,
                                     SystemCommand::FlashChestBoard},
                      CommandGesture{"HoldingThreeAndAHalfSecondsHalts", 0, 350, false, SystemCommand::Halt},
                      CommandGesture{"HoldingWithABumperFlashesAll", 0, 350, true, SystemCommand::FlashAll}),
    [](const ::testing::TestParamInfo<CommandGesture>& row) { return std::string(row.param.name); });

// The runswift attached here is this process, which is libagent's host (NaoQi on a robot):
// "kill {pid}" would kill libagent itself, so it is refused (runswift_process_test has the
// stop of a real second process, and the refusals of a forged pid).
TEST(Buttons, ThreeClicksNeverStopLibagentsOwnProcess) {
  DcmHost h(hostConfig("b3stop"));
  testsupport::InProcessRunswift rs(h.config().agent.names);
  tap(h, 3);
  check(h, {std::nullopt}, "3 clicks, runswift attached in libagent's process");
  EXPECT_EQ(h.status().counters.refusedSignals, 1u);
  EXPECT_EQ(h.status().counters.systemCommands, 0u);
}

TEST(Buttons, OtherClicksGoToRunswiftExactlyOnce) {
  DcmHost h(hostConfig("pass"));
  testsupport::InProcessRunswift rs(h.config().agent.names);
  std::vector<int> seen;
  auto cycleAndRead = [&] {
    h.cycle();
    const TouchFrame f = rs.touch.read();
    if (f.buttons.chestClicks) seen.push_back(f.buttons.chestClicks);
  };
  for (int n : {1, 5}) {
    for (int i = 0; i < n; ++i) {
      press(h, true, false);
      for (int k = 0; k < 3; ++k) cycleAndRead();
      press(h, false, false);
      for (int k = 0; k < 6; ++k) cycleAndRead();
    }
    for (int k = 0; k < 30; ++k) cycleAndRead();
  }
  EXPECT_EQ(seen, (std::vector<int>{1, 5}));
  check(h, {std::nullopt, AgentMode::NoContact, false, 2}, "1 and 5 clicks");
}

TEST(Buttons, AClickRunswiftWasTooSlowToSeeIsStillDeliveredOnce) {
  AttachedRunswift attached("passlate");
  DcmHost& h = attached.host;
  testsupport::InProcessRunswift& rs = attached.runswift;
  tap(h, 1);  // runswift reads nothing meanwhile
  const TouchFrame late = rs.touch.read();
  EXPECT_EQ(late.buttons.chestClicks, 1);
  EXPECT_EQ(late.buttons.gestures, 1u);
  h.cycle();
  EXPECT_EQ(rs.touch.read().buttons.chestClicks, 0);
}

TEST(Buttons, TwoGesturesInOneGapAreBothCounted) {
  AttachedRunswift attached("passtwo");
  DcmHost& h = attached.host;
  testsupport::InProcessRunswift& rs = attached.runswift;
  tap(h, 1);
  tap(h, 5);  // runswift reads nothing meanwhile: both gestures land in one gap
  const TouchFrame f = rs.touch.read();
  EXPECT_EQ(f.buttons.chestClicks, 5);  // the newest
  EXPECT_EQ(f.buttons.gestures, 2u);
}

TEST(Buttons, LibagentsClicksNeverReachRunswift) {
  AttachedRunswift attached("nopass");
  DcmHost& h = attached.host;
  testsupport::InProcessRunswift& rs = attached.runswift;
  tap(h, 3);
  tap(h, 4);
  h.cycle();
  EXPECT_EQ(rs.touch.read().buttons.chestClicks, 0);
  EXPECT_EQ(h.status().counters.passedClicks, 0u);
}
