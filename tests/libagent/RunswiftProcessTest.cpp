// libagent against a real second process (tests/libagent/fake_runswift, built on AgentTouch and
// AgentEffector): SIGKILL mid-motion, restart, a second runswift, crashes that must not block.
// The host runs in lockstep (it waits for the runswift's command each cycle, up to a timeout),
// so the results do not depend on how loaded the machine is.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/mman.h>

#include <cmath>

#include "TestSupport.hpp"
#include "block/AgentBlock.hpp"
#include "core/SafetySit.hpp"

using namespace dcmhost;
using libagent::AgentMode;
using testsupport::Child;
using testsupport::fakeRunswiftArgs;

namespace {
DcmHostConfig lockstep(const std::string& tag) {
  DcmHostConfig c = testsupport::hostConfig(tag, HostClock::Lockstep);
  c.lockstepTimeoutUs = 200'000;  // generous: a live runswift always answers well within this
  return c;
}

// Cycles until `done` or `limit` cycles; true if done.
template <typename F>
bool runUntil(DcmHost& h, int limit, F done) {
  for (int i = 0; i < limit; ++i) {
    if (done()) return true;
    h.cycle();
  }
  return done();
}

// n chest taps (3 cycles pressed, 6 released), then 30 cycles released so the click completes.
void tap(DcmHost& h, int n) {
  for (int i = 0; i < n; ++i) {
    h.sensors().sensors[body::Sensors::ChestBoardButton] = 1.0f;
    h.run(3);
    h.sensors().sensors[body::Sensors::ChestBoardButton] = 0.0f;
    h.run(6);
  }
  h.run(30);
}

int count(const std::vector<std::string>& v, const std::string& s) {
  int n = 0;
  for (const auto& x : v) n += x == s;
  return n;
}
}  // namespace

TEST(RunswiftProcess, KilledMidMotionTheRobotSitsDownSmoothlyEndsLimpAndARestartGetsControlBack) {
  DcmHostConfig cfg = lockstep("kill");
  cfg.agent.sitHoldStiffness = 0;  // the limp ending (agent_host_test checks the default hold)
  DcmHost host(cfg);
  const std::uint64_t N = static_cast<std::uint64_t>(cfg.agent.maxSkips);

  auto first = std::make_unique<Child>(fakeRunswiftArgs(cfg.agent.names), false);
  ASSERT_TRUE(runUntil(host, 500, [&] { return host.status().counters.commandsForwarded > 0; }))
      << "the fake runswift never got control";
  host.run(150);  // 1 s of INITIAL, then swaying
  ASSERT_EQ(host.status().mode, AgentMode::Runswift);
  ASSERT_EQ(host.status().runswiftPid, first->pid());

  // Mid-motion: the head is moving.
  const auto& rec = host.recorded();
  const float headBefore = rec[rec.size() - 10].frame.angles[body::Joints::HeadYaw];
  const float headNow = rec.back().frame.angles[body::Joints::HeadYaw];
  ASSERT_GT(std::fabs(headNow - headBefore), 0.01f);

  const std::uint64_t killCycle = host.cycles() - 1;  // the last cycle it could answer
  const std::size_t fromFrame = rec.size() - 1;
  const auto clampedBefore = host.status().counters.velocityClamped;
  first->kill(SIGKILL);
  EXPECT_EQ(first->wait(), 128 + SIGKILL);
  host.setLockstepTimeout(1000);  // nobody left to wait for

  std::uint64_t sitStart = 0;
  ASSERT_TRUE(runUntil(host, 2000, [&] {
    const auto s = host.status();
    if (!sitStart && s.mode == AgentMode::SafetySit) sitStart = host.cycles() - 1;
    return sitStart && s.mode == AgentMode::NoContact;
  }));
  // The command written just before the kill may still have been taken by the next pre-cycle.
  EXPECT_GE(sitStart, killCycle + N);
  EXPECT_LE(sitStart, killCycle + N + 1) << "safety sit must begin within N+1 cycles of the kill";
  EXPECT_EQ(count(host.spoken(), "lost contact"), 1);
  EXPECT_EQ(host.status().counters.velocityClamped, clampedBefore);

  // Smooth: from the last runswift frame to the end, no stiff joint moves faster than its limit.
  for (std::size_t k = fromFrame + 1; k < rec.size(); ++k) {
    for (std::size_t j = 0; j < body::Joints::NUM; ++j) {
      if (rec[k].frame.stiffnesses[j] > 0.0f) {
        ASSERT_LE(std::fabs(rec[k].frame.angles[j] - rec[k - 1].frame.angles[j]),
                  body::Joints::limits[j].maxVelocity * 0.01f * 1.001f)
            << body::Joints::names[j] << " jumped at cycle " << rec[k].cycle;
      }
    }
  }
  // It really went to the crouch, and ended limp.
  const auto crouch = libagent::crouchPose();
  const auto& reached = rec[rec.size() - 2].frame;
  for (std::size_t j = 0; j < body::Joints::NUM; ++j) EXPECT_NEAR(reached.angles[j], crouch[j], 1e-4);
  for (float s : rec.back().frame.stiffnesses) EXPECT_EQ(s, 0.0f);
  host.run(20);
  for (float s : host.dcm().last()->stiffnesses) EXPECT_EQ(s, 0.0f);
  EXPECT_EQ(host.dcm().last()->leds[body::LEDs::ChestRed], 1.0f);

  // Restarted: control returns to the new runswift.
  host.setLockstepTimeout(cfg.lockstepTimeoutUs);
  Child second(fakeRunswiftArgs(cfg.agent.names), false);
  ASSERT_TRUE(runUntil(host, 500, [&] {
    return host.status().mode == AgentMode::Runswift && host.status().runswiftPid == second.pid();
  }));
  const auto forwarded = host.status().counters.commandsForwarded;
  host.run(50);
  EXPECT_EQ(host.status().mode, AgentMode::Runswift);
  EXPECT_EQ(host.status().counters.grants, 2u);
  EXPECT_GE(host.status().counters.commandsForwarded, forwarded + 45);
  EXPECT_EQ(host.dcm().last()->leds[body::LEDs::ChestBlue], 1.0f) << "the new runswift's LEDs";
  EXPECT_NEAR(host.dcm().last()->stiffnesses[body::Joints::LKneePitch], 0.8f, 1e-6);
}

TEST(RunswiftProcess, ASecondRunswiftIsRefusedAndSaysWhy) {
  DcmHostConfig cfg = lockstep("second");
  DcmHost host(cfg);
  Child first(fakeRunswiftArgs(cfg.agent.names), false);
  ASSERT_TRUE(runUntil(host, 500, [&] { return host.status().runswiftPid == first.pid(); }));
  Child second(fakeRunswiftArgs(cfg.agent.names), true);
  // The DCM keeps cycling while the second one starts and is refused: blocked in wait(), the
  // first one got no frame, and on a loaded machine (a slow start of the second, or a sanitizer
  // build) its 3 s timeout could end it before the checks below (the test's flake under load).
  // Up to 60 s of the first one's cycles.
  ASSERT_TRUE(runUntil(host, 6000, [&] { return !second.running(); })) << "the second runswift did not end";
  EXPECT_EQ(second.wait(), 3);
  const std::string err = second.stderrText();
  EXPECT_NE(err.find("another runswift (pid " + std::to_string(first.pid()) + ")"), std::string::npos) << err;
  host.run(20);
  EXPECT_EQ(host.status().runswiftPid, first.pid());
  EXPECT_EQ(host.status().mode, AgentMode::Runswift) << "the first one keeps control";
  EXPECT_TRUE(first.running());
}

TEST(RunswiftProcess, ACrashedRunswiftNeverBlocksTheNext) {
  DcmHostConfig cfg = lockstep("crash");
  cfg.lockstepTimeoutUs = 50'000;
  DcmHost host(cfg);
  // Killed at different moments: before attaching, right after, and while in control.
  const int settle[] = {0, 1, 3, 10, 40};
  for (int cycles : settle) {
    Child c(fakeRunswiftArgs(cfg.agent.names), true);
    if (cycles > 0) {
      ASSERT_TRUE(runUntil(host, 500, [&] { return host.status().runswiftPid == c.pid(); }));
    }
    host.run(static_cast<std::uint64_t>(cycles));
    c.kill(SIGKILL);
    c.wait();
    EXPECT_EQ(host.status().runswiftPid, 0) << "a dead runswift holds nothing";
  }
  Child last(fakeRunswiftArgs(cfg.agent.names), true);
  ASSERT_TRUE(runUntil(host, 1000, [&] {
    return host.status().mode == AgentMode::Runswift && host.status().runswiftPid == last.pid() &&
           host.status().counters.commandsForwarded > 0;
  })) << last.stderrText();
  EXPECT_TRUE(last.running());
}

TEST(RunswiftProcess, AFrozenRunswiftIsSatDownAndTakesOverAgainWhenItResumes) {
  DcmHostConfig cfg = lockstep("frozen");
  cfg.lockstepTimeoutUs = 20'000;
  DcmHost host(cfg);
  Child rs(fakeRunswiftArgs(cfg.agent.names), false);
  ASSERT_TRUE(runUntil(host, 500, [&] { return host.status().counters.commandsForwarded > 0; }));
  rs.kill(SIGSTOP);
  ASSERT_TRUE(runUntil(host, 200, [&] { return host.status().mode == AgentMode::SafetySit; }));
  EXPECT_EQ(host.status().runswiftPid, rs.pid()) << "still attached: frozen, not dead";
  rs.kill(SIGCONT);
  ASSERT_TRUE(runUntil(host, 500, [&] { return host.status().mode == AgentMode::Runswift; }));
  EXPECT_EQ(host.status().counters.grants, 2u);
  EXPECT_EQ(host.status().counters.safetySits, 1u);
}

TEST(RunswiftProcess, ARunswiftOfAnotherLayoutRefusesAndSaysWhy) {
  // runswift's half of the mismatch test in a separate process: a block left by a libagent of
  // another layout (hand-made here; libagent's half is in agent_host_test).
  const agentblock::BlockNames n = testsupport::uniqueNames("procmismatch");
  const int fd = ::shm_open(n.shm.c_str(), O_RDWR | O_CREAT | O_EXCL, 0600);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::ftruncate(fd, 4096), 0);
  auto* h = static_cast<agentblock::BlockHeader*>(::mmap(nullptr, 4096, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0));
  h->layoutVersion = 7;
  h->blockSize = 4096;
  h->magic = agentblock::kMagic;
  Child rs(fakeRunswiftArgs(n), true);
  EXPECT_EQ(rs.wait(), 3);
  const std::string err = rs.stderrText();
  EXPECT_NE(err.find("libagent uses shared-block layout v7 (4096 bytes)"), std::string::npos) << err;
  EXPECT_EQ(h->helloPid.load(), rs.pid()) << "it said hello first, so a libagent would know why";
  ::munmap(h, 4096);
  ::close(fd);
  ::shm_unlink(n.shm.c_str());
}

// Issue 20: 3 clicks ran "kill {pid}" with the pid read from the shared block, which any
// process mapping it can write: -1 became "kill -1", 0 "kill 0". Only the lock holder's pid is
// ever signalled.
TEST(RunswiftProcess, ThreeClicksStopOnlyThePidThatHoldsTheRunswiftLock) {
  const DcmHostConfig cfg = lockstep("stoppid");
  DcmHost host(cfg);
  Child rs(fakeRunswiftArgs(cfg.agent.names), false);
  ASSERT_TRUE(runUntil(host, 500, [&] { return host.status().counters.commandsForwarded > 0; }));

  const int fd = ::shm_open(cfg.agent.names.shm.c_str(), O_RDWR, 0);
  ASSERT_GE(fd, 0);
  auto* h = static_cast<agentblock::BlockHeader*>(
      ::mmap(nullptr, sizeof(agentblock::BlockHeader), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0));
  ::close(fd);
  ASSERT_NE(h, MAP_FAILED);
  ASSERT_EQ(h->ownerPid.load(), rs.pid());

  Child bystander({"/bin/sleep", "30"}, false);  // alive, but holds no lock on the block
  for (const std::int32_t forged : {-1, 0, static_cast<std::int32_t>(::getpid()),
                                    static_cast<std::int32_t>(bystander.pid())}) {
    SCOPED_TRACE("ownerPid " + std::to_string(forged));
    const auto refusedBefore = host.status().counters.refusedSignals;
    h->ownerPid.store(forged);
    tap(host, 3);
    EXPECT_TRUE(host.commands().empty()) << libagent::name(host.commands().front().command);
    EXPECT_EQ(host.status().counters.refusedSignals, refusedBefore + 1);
    EXPECT_EQ(host.status().runswiftPid, 0) << "status() reports no pid it could not verify";
  }
  EXPECT_TRUE(bystander.running());

  h->ownerPid.store(rs.pid());
  tap(host, 3);
  ASSERT_EQ(host.commands().size(), 1u);
  EXPECT_EQ(host.commands()[0].command, libagent::SystemCommand::StopRunswift);
  EXPECT_EQ(host.commands()[0].runswiftPid, rs.pid());
  ::munmap(h, sizeof(agentblock::BlockHeader));
}
