// The Agent as NaoQi runs it: libagent.so loaded through its C entry point by the DCM host,
// with runswift's AgentTouch/AgentEffector in the test process.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cmath>
#include <limits>

#include "InProcessRunswift.hpp"
#include "TestSupport.hpp"
#include "core/Agent.hpp"
#include "core/SafetySit.hpp"

using namespace dcmhost;
using libagent::AgentMode;
using testsupport::holdPose;
using testsupport::hostConfig;
using testsupport::InProcessRunswift;

namespace {
int count(const std::vector<std::string>& v, const std::string& s) {
  int n = 0;
  for (const auto& x : v) n += x == s;
  return n;
}
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
}  // namespace

TEST(AgentHost, LoadsLibagentThroughItsOneEntryPoint) {
  DcmHost host(hostConfig("entry"));
  EXPECT_EQ(host.entry().entryVersion, libagent::kEntryVersion);
  EXPECT_EQ(host.entry().layoutVersion, agentblock::kLayoutVersion);
  EXPECT_NE(std::string(host.entry().buildInfo).find("NaoQi glue not compiled"), std::string::npos)
      << host.entry().buildInfo;
  try {
    AgentLibrary bad("/nonexistent/libagent.so");
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/libagent.so"), std::string::npos);
  }
}

TEST(AgentHost, ABadConfigIsRefusedWithTheKey) {
  DcmHostConfig c = hostConfig("badcfg");
  c.agent.maxSkips = 0;
  try {
    DcmHost host(c);
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("agent.max_skips"), std::string::npos) << e.what();
  }
}

TEST(AgentHost, BootsLimpChestRedEarsShowTheBattery) {
  DcmHost host(hostConfig("boot"));
  host.sensors().sensors[body::Sensors::BatteryCharge] = 0.7f;
  host.run(5);
  const auto* f = host.dcm().last();
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(host.status().mode, AgentMode::NoContact);
  for (float s : f->stiffnesses) EXPECT_EQ(s, 0.0f);
  EXPECT_EQ(f->leds[body::LEDs::ChestRed], 1.0f);
  for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(f->leds[body::LEDs::LeftEar0 + i], i < 7 ? 1.0f : 0.0f);
  EXPECT_EQ(host.recorded().size(), 4u) << "the first pre-cycle has measured nothing: it commands nothing";
  EXPECT_TRUE(host.spoken().empty());
}

TEST(AgentHost, ControlIsHandedOverWithTheStandingEventAndRunswiftsCommandsArrive) {
  DcmHost host(hostConfig("grant"));
  InProcessRunswift rs(host.config().agent.names);
  host.cycle();
  rs.step(holdPose(host));
  EXPECT_EQ(host.status().mode, AgentMode::NoContact);
  host.cycle();
  EXPECT_EQ(host.status().mode, AgentMode::Runswift);
  EXPECT_EQ(host.status().counters.commandsForwarded, 0u) << "not before runswift saw the standing event";
  JointValues cmd = holdPose(host);
  cmd.angles[body::Joints::HeadYaw] += 0.05f;
  ActionCommand::LED leds;
  leds.chestButton = {false, false, true};
  leds.leftEar = 0;
  const TouchFrame f = rs.step(cmd, leds);
  EXPECT_TRUE(f.standing);
  host.cycle();
  const auto* out = host.dcm().last();
  EXPECT_EQ(host.status().counters.commandsForwarded, 1u);
  EXPECT_EQ(out->angles, cmd.angles);
  EXPECT_EQ(out->stiffnesses, cmd.stiffnesses);
  EXPECT_EQ(out->leds[body::LEDs::ChestBlue], 1.0f) << "runswift's chest colour while it is in control";
  EXPECT_EQ(out->leds[body::LEDs::LeftEar0], 1.0f) << "the ears always show the battery";
  EXPECT_EQ(host.status().runswiftPid, ::getpid());
  EXPECT_FALSE(rs.step(cmd).standing) << "standing is reported once";
}

TEST(AgentHost, NaNAndOutOfRangeCommandsNeverReachTheDcm) {
  DcmHost host(hostConfig("nan"));
  InProcessRunswift rs(host.config().agent.names);
  rs.takeControl(host, holdPose(host));
  const std::size_t start = host.recorded().size() - 1;
  const float inf = std::numeric_limits<float>::infinity();
  for (int i = 0; i < 200; ++i) {
    JointValues j = holdPose(host);
    switch (i % 5) {
      case 0: j.angles[i % body::Joints::NUM] = kNaN; break;
      case 1: j.angles[i % body::Joints::NUM] = (i % 2 ? inf : -inf); break;
      case 2: j.angles[i % body::Joints::NUM] = 50.0f; break;             // far out of range
      case 3: j.stiffnesses[i % body::Joints::NUM] = (i % 2 ? kNaN : 7.0f); break;
      case 4: j.angles[i % body::Joints::NUM] += 1.0f; break;              // one-cycle jump
    }
    rs.step(j);
    host.cycle();
  }
  const auto& c = host.status().counters;
  EXPECT_GT(c.nanDropped, 0u);
  EXPECT_GT(c.rangeClamped, 0u);
  EXPECT_GT(c.velocityClamped, 0u);
  EXPECT_GT(c.stiffnessClamped, 0u);
  const auto& rec = host.recorded();
  for (std::size_t k = start; k < rec.size(); ++k) {
    const auto& f = rec[k].frame;
    for (std::size_t j = 0; j < body::Joints::NUM; ++j) {
      const auto& lim = body::Joints::limits[j];
      ASSERT_TRUE(std::isfinite(f.angles[j])) << "cycle " << rec[k].cycle << " joint " << j;
      ASSERT_GE(f.angles[j], lim.min);
      ASSERT_LE(f.angles[j], lim.max);
      ASSERT_GE(f.stiffnesses[j], 0.0f);
      ASSERT_LE(f.stiffnesses[j], 1.0f);
      if (k > start && f.stiffnesses[j] > 0 && rec[k - 1].frame.stiffnesses[j] > 0) {
        ASSERT_LE(std::fabs(f.angles[j] - rec[k - 1].frame.angles[j]), lim.maxVelocity * 0.01f * 1.001f)
            << "joint " << body::Joints::names[j] << " jumped at cycle " << rec[k].cycle;
      }
    }
    for (float l : f.leds) ASSERT_TRUE(l == 0.0f || l == 1.0f);
  }
  EXPECT_EQ(host.status().mode, AgentMode::Runswift) << "bad values are corrected, not a reason to take over";
}

TEST(AgentHost, AJointPassing70DegreesIsAnnouncedExactlyOnce) {
  DcmHost host(hostConfig("hot"));
  auto& t = host.sensors().jointTemperatures;
  for (int i = 0; i < 1200; ++i) {
    // Heats from 60 to 72 over 400 cycles with +-1 degree of sensor noise, then hovers at 70.
    const float base = i < 400 ? 60.0f + 12.0f * static_cast<float>(i) / 400.0f : 70.0f;
    t[body::Joints::RKneePitch] = base + std::sin(static_cast<float>(i) * 2.3f);
    t[body::Joints::LAnklePitch] = 60.0f + std::sin(static_cast<float>(i) * 1.1f);  // warm, never hot
    host.cycle();
  }
  EXPECT_EQ(host.spoken(), std::vector<std::string>{"right knee pitch is hot"});
  // Cooling below 65 re-arms it: the next crossing is announced again.
  t[body::Joints::RKneePitch] = 60.0f;
  host.run(10);
  t[body::Joints::RKneePitch] = 71.0f;
  host.run(10);
  EXPECT_EQ(count(host.spoken(), "right knee pitch is hot"), 2);
}

TEST(AgentHost, LowBatteryIsAnnouncedOncePerCrossing) {
  DcmHost host(hostConfig("battery"));
  auto& charge = host.sensors().sensors[body::Sensors::BatteryCharge];
  for (int i = 0; i < 300; ++i) {
    charge = 0.3f - 0.001f * static_cast<float>(i) + 0.01f * std::sin(static_cast<float>(i));
    host.cycle();
  }
  EXPECT_EQ(count(host.spoken(), "battery low"), 1);
  const auto* f = host.dcm().last();
  EXPECT_EQ(f->leds[body::LEDs::LeftEar0], 0.0f);  // 0.0 left
}

TEST(AgentHost, AfterTheSafetySitTheHipsAndAnkleRollsHoldTheCrouch) {
  DcmHostConfig cfg = hostConfig("sithold");
  DcmHost host(cfg);
  {
    InProcessRunswift rs(cfg.agent.names);
    rs.takeControl(host, holdPose(host));
    for (int i = 0; i < 20; ++i) {
      rs.step(holdPose(host));
      host.cycle();
    }
  }  // runswift gone
  host.run(static_cast<std::uint64_t>(cfg.agent.maxSkips) + 600);  // the sit, the relaxing, then holding
  EXPECT_EQ(host.status().mode, AgentMode::SafetySit);
  const auto crouch = libagent::crouchPose(libagent::kHoldTorsoLean);
  for (int k = 0; k < 2; ++k) {  // the same hold on consecutive cycles
    const auto* f = host.dcm().last();
    for (std::size_t j = 0; j < body::Joints::NUM; ++j) {
      EXPECT_NEAR(f->angles[j], crouch[j], 1e-4) << body::Joints::names[j];
      EXPECT_FLOAT_EQ(f->stiffnesses[j], libagent::heldAfterSit(j) ? cfg.agent.sitHoldStiffness : 0.0f)
          << body::Joints::names[j];
    }
    host.cycle();
  }
  EXPECT_EQ(host.status().counters.safetySits, 1u);
}

TEST(AgentHost, ARunswiftThatStopsWritingIsSatDownSmoothlyThenLimp) {
  DcmHostConfig cfg = hostConfig("stop");
  cfg.agent.sitHoldStiffness = 0;  // the limp ending (the default holds: next test)
  DcmHost host(cfg);
  InProcessRunswift rs(cfg.agent.names);
  rs.takeControl(host, holdPose(host));
  JointValues arms = holdPose(host);
  for (int i = 0; i < 50; ++i) {  // moving when it stops
    arms.angles[body::Joints::LShoulderPitch] -= 0.02f;
    rs.step(arms);
    host.cycle();
  }
  const std::uint64_t lastCommandCycle = host.cycles() - 1;
  const auto clampedBefore = host.status().counters.velocityClamped;
  std::uint64_t sitStart = 0;
  for (int i = 0; i < 1000 && host.status().mode != AgentMode::NoContact; ++i) {
    host.cycle();
    if (!sitStart && host.status().mode == AgentMode::SafetySit) sitStart = host.cycles() - 1;
  }
  EXPECT_EQ(sitStart, lastCommandCycle + static_cast<std::uint64_t>(cfg.agent.maxSkips));
  EXPECT_EQ(host.status().mode, AgentMode::NoContact);
  EXPECT_EQ(host.status().counters.velocityClamped, clampedBefore) << "the sit itself is within the limits";
  EXPECT_EQ(count(host.spoken(), "lost contact"), 1);
  const auto& rec = host.recorded();
  const auto& last = rec.back().frame;
  for (float s : last.stiffnesses) EXPECT_EQ(s, 0.0f);
  const auto crouch = libagent::crouchPose();
  const auto& relaxed = rec[rec.size() - 2].frame;
  for (std::size_t j = 0; j < body::Joints::NUM; ++j) EXPECT_NEAR(relaxed.angles[j], crouch[j], 1e-5);
}

TEST(AgentHost, TheSecondClientOfAProcessIsRefusedLikeASecondRunswift) {
  DcmHost host(hostConfig("second"));
  InProcessRunswift first(host.config().agent.names);
  EXPECT_THROW(InProcessRunswift second(host.config().agent.names), agentblock::AgentRefused);
}

TEST(AgentHost, AgentTouchReturnsTheNewestFrameAndCountsWhatItMissed) {
  DcmHost host(hostConfig("missed"));
  InProcessRunswift rs(host.config().agent.names);
  host.run(3);
  TouchFrame f = rs.touch.read();
  EXPECT_EQ(f.sequence, 3u);
  host.run(5);
  f = rs.touch.read();
  EXPECT_EQ(f.sequence, 8u);
  EXPECT_EQ(f.missedFrames, 4u);
  EXPECT_EQ(rs.touch.totalMissed(), 4u);
  host.cycle();
  f = rs.touch.read();
  EXPECT_EQ(f.missedFrames, 0u);
  EXPECT_EQ(f.sensors.jointAngles, host.sensors().jointAngles);
}

TEST(AgentHost, LibagentRefusesARunswiftOfAnotherLayoutAndSaysWhy) {
  DcmHost host(hostConfig("mismatch"));
  host.cycle();
  // What a runswift of layout v+1 leaves in the frozen header (and, were it not to check the
  // layout itself, the command frames it would then write).
  const auto& names = host.config().agent.names;
  const int fd = ::shm_open(names.shm.c_str(), O_RDWR, 0);
  ASSERT_GE(fd, 0);
  auto* block = static_cast<agentblock::Block*>(
      ::mmap(nullptr, sizeof(agentblock::Block), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0));
  ::close(fd);
  auto& h = block->header;
  const std::int32_t strangerPid = 999999;
  h.helloLayoutVersion = agentblock::kLayoutVersion + 1;
  h.helloBlockSize = sizeof(agentblock::Block) + 16;
  h.helloPid = strangerPid;
  h.helloCount.fetch_add(1);
  h.ownerPid = strangerPid;
  for (int i = 0; i < 20; ++i) {
    auto& c = block->commands.writeSlot();
    c.writerPid = strangerPid;
    c.flags = agentblock::kRequestControl;
    c.basedOnSequence = host.status().sequence;
    c.joints.stiffnesses.fill(1.0f);
    block->commands.publish();
    host.cycle();
  }
  const auto s = host.status();
  EXPECT_EQ(s.mode, AgentMode::NoContact) << "never hands control to it";
  EXPECT_EQ(s.counters.refusedClients, 1u);
  EXPECT_EQ(s.counters.commandsForwarded, 0u);
  EXPECT_EQ(s.counters.ignoredCommands, 20u);
  const std::string why = s.lastRefusal.data();
  EXPECT_NE(why.find("runswift pid 999999"), std::string::npos) << why;
  EXPECT_NE(why.find("runswift uses shared-block layout v" + std::to_string(agentblock::kLayoutVersion + 1)),
            std::string::npos)
      << why;
  EXPECT_NE(why.find("this libagent uses v" + std::to_string(agentblock::kLayoutVersion)), std::string::npos) << why;
  EXPECT_EQ(count(host.spoken(), "runswift version mismatch"), 1);
  for (float st : host.dcm().last()->stiffnesses) EXPECT_EQ(st, 0.0f);
  ::munmap(block, sizeof(agentblock::Block));

  // A runswift of the right layout is still welcome.
  InProcessRunswift rs(names);
  rs.takeControl(host, holdPose(host));
  EXPECT_EQ(host.status().mode, AgentMode::Runswift);
  EXPECT_EQ(host.status().counters.commandsForwarded, 1u);
}

// Two Agents linked into one process (as the simulator hosts one per robot): no shared state.
namespace {
struct NullRunner final : libagent::CommandRunner {
  void run(const libagent::SystemRequest&) override { ++runs; }
  int runs = 0;
};
}  // namespace

TEST(AgentInProcess, TwoAgentsInOneProcessAreIndependent) {
  ScriptedDcm dcmA, dcmB;
  NullRunner runner;
  std::vector<std::string> saidA, saidB;
  libagent::AgentConfig ca, cb;
  ca.names = testsupport::uniqueNames("robotA");
  cb.names = testsupport::uniqueNames("robotB");
  libagent::Agent a(dcmA, runner, [&](std::string_view t) { saidA.emplace_back(t); }, ca,
                    [](libagent::LogLevel, std::string_view) {});
  libagent::Agent b(dcmB, runner, [&](std::string_view t) { saidB.emplace_back(t); }, cb,
                    [](libagent::LogLevel, std::string_view) {});
  standingRobot(dcmA.sensors());
  standingRobot(dcmB.sensors());
  dcmA.sensors().jointTemperatures[0] = 80.0f;
  for (int i = 0; i < 60; ++i) {
    dcmA.sensors().sensors[body::Sensors::ChestBoardButton] = (i % 8 < 3 && i < 16) ? 1.0f : 0.0f;  // 2 clicks
    for (libagent::Agent* x : {&a, &b}) {
      x->preCycle();
      x->postCycle();
    }
  }
  EXPECT_EQ(a.status().mode, AgentMode::Limp);
  EXPECT_EQ(b.status().mode, AgentMode::NoContact);
  EXPECT_EQ(saidA, std::vector<std::string>{"head yaw is hot"});
  EXPECT_TRUE(saidB.empty());
  EXPECT_EQ(a.status().sequence, 60u);
  EXPECT_EQ(b.status().sequence, 60u);
}
