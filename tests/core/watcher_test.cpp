// The thread watcher (§3.1.2): a module that throws and one that segfaults (and one that
// divides by zero) are rebuilt while another thread keeps ticking; overruns are counted.
#include <gtest/gtest.h>

#include <atomic>
#include <csignal>
#include <stdexcept>

#include "CountingModule.hpp"
#include "thread/ThreadWatcher.hpp"

namespace {

std::atomic<int> g_constructed{0};

using coretest::Counter;

// Real faults, not raise(). UBSan would report them as undefined behaviour before the CPU
// traps, which is not what this test is about, so these two are exempt from it.
__attribute__((no_sanitize("undefined"))) void writeThroughNull() {
  volatile int* volatile p = nullptr;
  *p = 1;
}
__attribute__((no_sanitize("undefined"))) void divideByZero() {
  // Both operands volatile: GCC turns 1/x into a compare, which never traps.
  volatile int numerator = 7, zero = 0;
  volatile int x = numerator / zero;
  static_cast<void>(x);
}

// Fails on its third tick, in the way given.
enum class Failure { Throw, Segfault, DivideByZero };
class Faulty : public Module {
 public:
  explicit Faulty(Failure f) : f_(f) { ++g_constructed; }
  void tick() override {
    if (++ticks_ < 3) return;
    switch (f_) {
      case Failure::Throw:
        throw std::runtime_error("deliberate");
      case Failure::Segfault:
        writeThroughNull();
        break;
      case Failure::DivideByZero:
        divideByZero();
        break;
    }
  }

 private:
  Failure f_;
  int ticks_ = 0;
};

class Slow : public Module {
 public:
  void tick() override { rstime::sleepForUs(3000); }
};

ThreadStats statsOf(const ThreadWatcher& w, const std::string& name) {
  for (const auto& s : w.stats())
    if (s.name == name) return s;
  return {};
}

void expectRecovery(Failure f) {
  g_constructed = 0;
  std::atomic<long> healthyTicks{0};
  ThreadWatcher w;
  w.start({"healthy", [&] { return std::make_unique<Counter>(healthyTicks); }, 1000, 0, 0});
  w.start({"faulty", [f] { return std::make_unique<Faulty>(f); }, 1000, 0, 0});
  // Wait (bounded) for three rebuilds.
  for (int i = 0; i < 2000 && g_constructed < 4; ++i) rstime::sleepForUs(5000);
  const long before = healthyTicks.load();
  rstime::sleepForUs(50'000);
  w.requestStop();
  w.join();
  EXPECT_GE(g_constructed.load(), 4) << "the module was not rebuilt after each failure";
  EXPECT_GT(healthyTicks.load(), before) << "the other thread stopped ticking";
  const ThreadStats s = statsOf(w, "faulty");
  if (f == Failure::Throw) {
    EXPECT_GE(s.exceptions, 3u);
    EXPECT_EQ(s.crashes, 0u);
  } else {
    EXPECT_GE(s.crashes, 3u);
    EXPECT_EQ(s.exceptions, 0u);
  }
}

}  // namespace

TEST(ThreadWatcher, RebuildsAModuleThatThrows) { expectRecovery(Failure::Throw); }
TEST(ThreadWatcher, RebuildsAModuleThatSegfaults) { expectRecovery(Failure::Segfault); }
TEST(ThreadWatcher, RebuildsAModuleThatDividesByZero) { expectRecovery(Failure::DivideByZero); }

// Issue 23: a module blocked in a wait that gives way to the stop (SimCamera::read() with
// watcher.stopRequested(), as main.cpp passes it) ends its tick with an exception when the stop
// comes. That is the thread stopping, not a failure; it was counted as one (runswift's summary
// showed a perception restart, "exception in perception" was spoken) whenever no camera frame
// came in the last 100 ms before the stop: SimLoop.RunswiftReadsTheSimulatedCameras... under TSan.
namespace {
class GivesWayToTheStop : public Module {
 public:
  GivesWayToTheStop(const ThreadWatcher& w, std::atomic<bool>& waiting) : w_(w), waiting_(waiting) {}
  void tick() override {
    waiting_ = true;
    while (!w_.stopRequested()) rstime::sleepForUs(1000);
    throw std::runtime_error("camera: shutting down");
  }

 private:
  const ThreadWatcher& w_;
  std::atomic<bool>& waiting_;
};
}  // namespace

TEST(ThreadWatcher, AnExceptionThatGivesWayToTheStopIsNotAFailure) {
  std::atomic<bool> waiting{false};
  std::atomic<int> built{0};
  ThreadWatcher w;
  w.start({"waiter",
           [&] {
             ++built;
             return std::make_unique<GivesWayToTheStop>(w, waiting);
           },
           0, 1000, 0});
  for (int i = 0; i < 5000 && !waiting; ++i) rstime::sleepForUs(1000);
  ASSERT_TRUE(waiting.load());
  rstime::sleepForUs(5000);  // the tick is over its 1 ms budget: still no overrun
  w.requestStop();
  w.join();
  const ThreadStats s = statsOf(w, "waiter");
  EXPECT_EQ(s.ticks, 1u);
  EXPECT_EQ(s.exceptions, 0u);
  EXPECT_EQ(s.overruns, 0u);
  EXPECT_EQ(built.load(), 1) << "nothing is rebuilt after the stop";
}

TEST(ThreadWatcher, CountsOverruns) {
  ThreadWatcher w;
  w.start({"slow", [] { return std::make_unique<Slow>(); }, 0, 1000, 0});
  rstime::sleepForUs(50'000);
  w.requestStop();
  w.join();
  const ThreadStats s = statsOf(w, "slow");
  EXPECT_GT(s.ticks, 0u);
  EXPECT_EQ(s.overruns, s.ticks);  // every 3 ms tick is over its 1 ms budget
}

TEST(ThreadWatcher, PeriodicThreadTicksAtItsPeriod) {
  std::atomic<long> n{0};
  ThreadWatcher w;
  w.start({"periodic", [&] { return std::make_unique<Counter>(n); }, 10'000, 0, 0});
  rstime::sleepForUs(500'000);
  w.requestStop();
  w.join();
  // 50 ticks expected; a loose bound (shared machine).
  EXPECT_GE(n.load(), 35);
  EXPECT_LE(n.load(), 55);
}

TEST(ThreadWatcher, ConstructorFailureIsRetried) {
  std::atomic<int> attempts{0};
  std::atomic<long> n{0};
  ThreadWatcher w;
  w.start({"flaky",
           [&]() -> std::unique_ptr<Module> {
             if (++attempts < 3) throw std::runtime_error("not yet");
             return std::make_unique<Counter>(n);
           },
           1000, 0, 0});
  for (int i = 0; i < 400 && n == 0; ++i) rstime::sleepForUs(5000);
  w.requestStop();
  w.join();
  EXPECT_GE(attempts.load(), 3);
  EXPECT_GT(n.load(), 0);
}

// debug.crash (issue 20): an injected exception or signal breaks the module once, at the tick
// asked for; the rebuilt module is left alone.
namespace {
class Blocking : public Module {
 public:
  explicit Blocking(std::atomic<long>& n) : n_(n) {}
  void tick() override {
    rstime::sleepForUs(20'000);  // like a module waiting in its socket or semaphore
    ++n_;
  }

 private:
  std::atomic<long>& n_;
};

ThreadStats runUntilTicks(ThreadSpec spec, long ticks) {
  std::atomic<long> n{0};
  ThreadWatcher w;
  const std::string name = spec.name;
  spec.factory = [&] { return std::make_unique<Blocking>(n); };
  w.start(std::move(spec));
  for (int i = 0; i < 2000 && n < ticks; ++i) rstime::sleepForUs(5000);
  w.requestStop();
  w.join();
  return statsOf(w, name);
}
}  // namespace

TEST(ThreadWatcher, InjectsOneExceptionOrSignalAtTheTickAsked) {
  ThreadSpec spec{"injected", {}, 0, 0, 0};
  spec.inject = {FaultInjection::Kind::Exception, 5};
  ThreadStats s = runUntilTicks(spec, 20);
  EXPECT_EQ(s.exceptions, 1u);
  EXPECT_EQ(s.crashes, 0u);
  EXPECT_GE(s.ticks, 20u);

  spec.inject = {FaultInjection::Kind::Signal, 5};
  s = runUntilTicks(spec, 20);
  EXPECT_EQ(s.crashes, 1u);
  EXPECT_EQ(s.exceptions, 0u);
  EXPECT_GE(s.ticks, 20u);
}

TEST(ThreadWatcher, ParsesDebugCrash) {
  const auto all = {"motion", "gamecontroller"};
  const auto m = parseFaultInjections("motion:signal:7,gamecontroller:exception", all);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m.at("motion").kind, FaultInjection::Kind::Signal);
  EXPECT_EQ(m.at("motion").afterTicks, 7u);
  EXPECT_EQ(m.at("gamecontroller").kind, FaultInjection::Kind::Exception);
  EXPECT_EQ(m.at("gamecontroller").afterTicks, 10u);
  EXPECT_TRUE(parseFaultInjections("", all).empty());
  for (const char* bad : {"vision:signal", "motion", "motion:boom", "motion:signal:-1", "motion:signal:x",
                          "motion:signal,motion:exception"})
    EXPECT_THROW(parseFaultInjections(bad, all), std::invalid_argument) << bad;
}

// A model of Boost.Asio's thread-local call stack (issue 20 item 1): while "inside the
// library" a thread_local points at a frame on the stack; the library trusts it to be null
// when it is entered. A crash in there leaves it dangling, so a module rebuilt on the same
// thread crashes at once, for ever. freshThreadAfterCrash moves the module to a new thread.
namespace {
thread_local int* t_libraryTop = nullptr;
std::atomic<long> g_libTicks{0};
class LibraryUser : public Module {
 public:
  void tick() override {
    if (t_libraryTop != nullptr) writeThroughNull();  // the library meets its dangling state
    int frame = 0;
    t_libraryTop = &frame;
    rstime::sleepForUs(20'000);  // inside the library's wait: where the signal lands
    t_libraryTop = nullptr;
    ++g_libTicks;
  }
};

ThreadStats runLibraryUser(bool fresh, long ticksWanted) {
  g_libTicks = 0;
  ThreadWatcher w;
  ThreadSpec spec{"library", [] { return std::make_unique<LibraryUser>(); }, 0, 0, 0};
  spec.inject = {FaultInjection::Kind::Signal, 3};
  spec.freshThreadAfterCrash = fresh;
  w.start(std::move(spec));
  for (int i = 0; i < 1000 && g_libTicks < ticksWanted; ++i) rstime::sleepForUs(5000);
  w.requestStop();
  w.join();
  return statsOf(w, "library");
}
}  // namespace

TEST(ThreadWatcher, AModuleInALibraryWithThreadLocalStateRecoversOnAFreshThread) {
  const ThreadStats fresh = runLibraryUser(true, 20);
  EXPECT_EQ(fresh.crashes, 1u) << "rebuilt on a fresh thread, it stays up";
  EXPECT_EQ(fresh.freshThreads, 1u);
  EXPECT_GE(g_libTicks.load(), 20);

  // The same module rebuilt on its own thread: it never ticks again (the bug).
  const ThreadStats same = runLibraryUser(false, 10);
  EXPECT_GE(same.crashes, 3u);
  EXPECT_EQ(same.freshThreads, 0u);
  EXPECT_LT(g_libTicks.load(), 10);
}
