// The shared block's two endpoints in one process (and in forked children for crashes): names,
// hand-over, refusal reasons, locks that a dead process cannot keep.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <memory>

#include "TestSupport.hpp"
#include "block/AgentClient.hpp"
#include "block/AgentEndpoint.hpp"
#include "block/BlockClock.hpp"
#include "block/LayoutCheck.hpp"
#include "utils/time.hpp"
#include "../support/ErrorText.hpp"

using namespace agentblock;
using testsupport::uniqueNames;

namespace {
AgentClientConfig clientFor(const BlockNames& n, std::int64_t timeoutMs = 1000) {
  AgentClientConfig c;
  c.names = n;
  c.timeoutMs = timeoutMs;
  return c;
}

std::string refusal(const AgentClientConfig& c) {
  return testsupport::errorText<AgentRefused>([&] { AgentClient client(c); }, "");
}

// Runs `f` in a forked child that then dies by SIGKILL; returns once it is dead.
template <typename F>
void inChildThenSigkill(F f) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    f();
    ::raise(SIGKILL);
    ::_exit(0);
  }
  int st = 0;
  ::waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFSIGNALED(st));
}
}  // namespace

TEST(BlockNames, BadNamesAreRejectedWithTheReason) {
  EXPECT_NO_THROW(checkName("x", "/libagent-memory"));
  for (const char* bad : {"", "/", "libagent", "/a/b"}) {
    try {
      checkName("shared-memory name", bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("shared-memory name"), std::string::npos) << e.what();
    }
  }
}

TEST(Block, NoLibagentMeansAClearRefusal) {
  const std::string why = refusal(clientFor(uniqueNames("none")));
  EXPECT_NE(why.find("no shared block"), std::string::npos) << why;
  EXPECT_NE(why.find("libagent is not running"), std::string::npos) << why;
}

TEST(Block, FramesGoAcrossAndTheNewestWins) {
  const BlockNames n = uniqueNames("frames");
  AgentEndpoint agent(n);
  AgentClient client(clientFor(n));
  for (std::uint64_t s = 1; s <= 5; ++s) {
    SensorFrame& f = agent.sensorSlot();
    f.sequence = s;
    f.sensors.jointAngles[0] = static_cast<float>(s);
    agent.publishSensors();
  }
  const SensorFrame& f = client.waitForFrame();
  EXPECT_EQ(f.sequence, 5u);
  EXPECT_EQ(f.sensors.jointAngles[0], 5.0f);
  EXPECT_GT(f.publishedNs, 0u);
  EXPECT_EQ(agent.runswiftLastRead(), 5u);

  CommandFrame& c = client.commandSlot();
  c.joints.angles[3] = 0.25f;
  client.publishCommands();
  const CommandFrame* got = agent.takeCommands();
  ASSERT_NE(got, nullptr);
  EXPECT_EQ(got->joints.angles[3], 0.25f);
  EXPECT_EQ(got->basedOnSequence, 5u);
  EXPECT_EQ(got->writerPid, ::getpid());
  EXPECT_TRUE(got->flags & kRequestControl);
  EXPECT_EQ(agent.takeCommands(), nullptr);  // nothing new
}

// libagent's clock (block/BlockClock.hpp) and runswift's (utils/time.hpp) are two copies, as
// libagent may include nothing of runswift's utils; they must read one clock, since each side
// of the block compares the other's stamps with its own (§3.1): each reading of one lies
// between two readings of the other.
TEST(Block, LibagentAndRunswiftReadTheSameClock) {
  for (int i = 0; i < 100; ++i) {
    const auto us0 = rstime::nowUs();
    const auto us = agentblock::nowUs();
    const auto us1 = rstime::nowUs();
    EXPECT_LE(us0, us);
    EXPECT_LE(us, us1);
    const auto ns0 = agentblock::nowNs();
    const auto ns = rstime::nowNs();
    const auto ns1 = agentblock::nowNs();
    EXPECT_LE(ns0, ns);
    EXPECT_LE(ns, ns1);
  }
  for (const std::int64_t us : {0LL, 999'999LL, 1'000'000LL, 1'234'567'891LL}) {
    const timespec a = rstime::toTimespec(us), b = agentblock::toTimespec(us);
    EXPECT_EQ(a.tv_sec, b.tv_sec);
    EXPECT_EQ(a.tv_nsec, b.tv_nsec);
  }
}

TEST(Block, WaitingTimesOutWhenLibagentStops) {
  const BlockNames n = uniqueNames("timeout");
  AgentEndpoint agent(n);
  AgentClient client(clientFor(n, 50));
  const auto t0 = rstime::nowUs();
  EXPECT_THROW(client.waitForFrame(), AgentTimeout);
  EXPECT_GE(rstime::nowUs() - t0, 45'000);
}

TEST(Block, LockstepWaitWakesOnACommand) {
  const BlockNames n = uniqueNames("futex");
  AgentEndpoint agent(n);
  AgentClient client(clientFor(n));
  EXPECT_FALSE(agent.waitForCommands(2000));
  std::thread t([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    client.publishCommands();
  });
  const auto t0 = rstime::nowUs();
  EXPECT_TRUE(agent.waitForCommands(2'000'000));
  EXPECT_LT(rstime::nowUs() - t0, 1'000'000);
  t.join();
}

TEST(Block, ASecondRunswiftIsRefusedNamingTheFirst) {
  const BlockNames n = uniqueNames("second");
  AgentEndpoint agent(n);
  auto first = std::make_unique<AgentClient>(clientFor(n));
  EXPECT_TRUE(agent.runswiftAttached());
  EXPECT_EQ(agent.ownerPid(), ::getpid());
  const std::string why = refusal(clientFor(n));
  EXPECT_NE(why.find("another runswift (pid " + std::to_string(::getpid()) + ")"), std::string::npos) << why;
  first.reset();
  EXPECT_FALSE(agent.runswiftAttached());
  EXPECT_NO_THROW(AgentClient again(clientFor(n)));
}

TEST(Block, ARunswiftKilledWhileAttachedLeavesNoLockBehind) {
  const BlockNames n = uniqueNames("crash");
  AgentEndpoint agent(n);
  for (int i = 0; i < 3; ++i) {
    inChildThenSigkill([&] {
      AgentClient c(clientFor(n));
      c.commandSlot().joints.angles[0] = 1.0f;  // killed mid-write: never published
    });
    EXPECT_FALSE(agent.runswiftAttached());
  }
  AgentClient next(clientFor(n));
  EXPECT_TRUE(agent.runswiftAttached());
}

TEST(Block, OneLibagentPerNameAndADeadOnesBlockIsReplaced) {
  const BlockNames n = uniqueNames("twoagents");
  {
    AgentEndpoint first(n);
    try {
      AgentEndpoint second(n);
      ADD_FAILURE() << "two libagents on one block";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("already served by a running libagent"), std::string::npos) << e.what();
    }
  }
  inChildThenSigkill([&] { AgentEndpoint dying(n); });  // leaves its names behind
  AgentEndpoint fresh(n);
  AgentClient c(clientFor(n));
  EXPECT_TRUE(fresh.runswiftAttached());
}

namespace {
// A block as a libagent of another layout version would leave it.
struct ForeignBlock {
  explicit ForeignBlock(const BlockNames& n, std::uint64_t magic, std::uint32_t version) : names(n) {
    ::shm_unlink(n.shm.c_str());
    fd = ::shm_open(n.shm.c_str(), O_RDWR | O_CREAT | O_EXCL, 0600);
    EXPECT_GE(fd, 0);
    EXPECT_EQ(::ftruncate(fd, sizeof(Block)), 0);
    map = ::mmap(nullptr, sizeof(Block), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
    auto* h = static_cast<BlockHeader*>(map);
    h->layoutVersion = version;
    h->blockSize = sizeof(Block) + 64;
    h->magic = magic;
  }
  ~ForeignBlock() {
    ::munmap(map, sizeof(Block));
    ::close(fd);
    ::shm_unlink(names.shm.c_str());
  }
  BlockHeader& header() { return *static_cast<BlockHeader*>(map); }
  BlockNames names;
  int fd = -1;
  void* map = nullptr;
};
}  // namespace

TEST(Block, RunswiftRefusesAnotherLayoutAndSaysHelloSoLibagentCanSayWhy) {
  const BlockNames n = uniqueNames("layout");
  ForeignBlock foreign(n, kMagic, kLayoutVersion + 1);
  const std::string why = refusal(clientFor(n));
  EXPECT_NE(why.find("libagent uses shared-block layout v" + std::to_string(kLayoutVersion + 1)), std::string::npos)
      << why;
  EXPECT_NE(why.find("this runswift uses v" + std::to_string(kLayoutVersion)), std::string::npos) << why;
  EXPECT_NE(why.find("rebuild and upload both"), std::string::npos) << why;
  EXPECT_EQ(foreign.header().helloCount.load(), 1u);
  EXPECT_EQ(foreign.header().helloLayoutVersion.load(), kLayoutVersion);
  EXPECT_EQ(foreign.header().helloPid.load(), ::getpid());
  EXPECT_EQ(foreign.header().ownerPid.load(), 0) << "a refused runswift must not take the block";
}

TEST(Block, WrongMagicIsNotALibagentBlock) {
  const BlockNames n = uniqueNames("magic");
  ForeignBlock foreign(n, 0x1234, kLayoutVersion);
  const std::string why = refusal(clientFor(n));
  EXPECT_NE(why.find("not a libagent block"), std::string::npos) << why;
  EXPECT_EQ(foreign.header().helloCount.load(), 0u);
}

TEST(LayoutCheck, SameVersionDifferentSizeIsCalledOut) {
  const LayoutId ours = thisLayout();
  EXPECT_FALSE(layoutMismatch(ours, "runswift", "libagent"));
  const auto why = layoutMismatch({ours.magic, ours.version, ours.size + 8}, "runswift", "libagent");
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("without bumping"), std::string::npos) << *why;
}
