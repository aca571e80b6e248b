#include "thread/ThreadWatcher.hpp"

#include <pthread.h>
#include <sched.h>
#include <setjmp.h>
#include <signal.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <stdexcept>

#include "utils/llog.hpp"
#include "utils/speech.hpp"

namespace {

// The recovery point of the current thread while it is inside tick(); null elsewhere.
// initial-exec TLS: reading it from a signal handler never allocates.
__thread sigjmp_buf* t_recovery __attribute__((tls_model("initial-exec"))) = nullptr;
__thread volatile sig_atomic_t t_faultSignal __attribute__((tls_model("initial-exec"))) = 0;
__thread void* volatile t_faultAddress __attribute__((tls_model("initial-exec"))) = nullptr;
// debug.crash: an injected SIGSEGV is armed on this thread (its timer's si_code is SI_TIMER).
__thread volatile sig_atomic_t t_injectArmed __attribute__((tls_model("initial-exec"))) = 0;
__thread volatile sig_atomic_t t_injectLanded __attribute__((tls_model("initial-exec"))) = 0;

void faultHandler(int sig, siginfo_t* info, void*) {
  if (t_injectArmed && info && (info->si_code == SI_TIMER || info->si_code == SI_TKILL)) {
    t_injectArmed = 0;
    // The injected fault came between two ticks: not a fault at all; the next tick gets one.
    if (t_recovery == nullptr) return;
    t_injectLanded = 1;
  }
  if (t_recovery != nullptr) {
    t_faultSignal = sig;
    t_faultAddress = info ? info->si_addr : nullptr;
    sigjmp_buf* target = t_recovery;
    t_recovery = nullptr;
    siglongjmp(*target, 1);
  }
  // Not in a watched tick: behave as if we weren't here (default action, core dump).
  signal(sig, SIG_DFL);
  raise(sig);
}

constexpr int kFaultSignals[] = {SIGSEGV, SIGFPE, SIGBUS, SIGILL};

// Each watched thread gets its own alternate stack so that a stack overflow in a module can
// still run the handler.
class AltStack {
 public:
  AltStack() : size_(std::max<std::size_t>(SIGSTKSZ, 64 * 1024)), mem_(new char[size_]) {
    stack_t ss{};
    ss.ss_sp = mem_.get();
    ss.ss_size = size_;
    sigaltstack(&ss, nullptr);
  }
  ~AltStack() {
    stack_t ss{};
    ss.ss_flags = SS_DISABLE;
    sigaltstack(&ss, nullptr);
  }
  AltStack(const AltStack&) = delete;
  AltStack& operator=(const AltStack&) = delete;

 private:
  std::size_t size_;
  std::unique_ptr<char[]> mem_;
};

const char* signalName(int sig) {
  switch (sig) {
    case SIGSEGV: return "SIGSEGV";
    case SIGFPE: return "SIGFPE";
    case SIGBUS: return "SIGBUS";
    case SIGILL: return "SIGILL";
    default: return "signal";
  }
}

enum class Outcome { Ok, Threw, Crashed };

// A one-shot timer that sends this thread a SIGSEGV (debug.crash=MODULE:signal).
class InjectionTimer {
 public:
  InjectionTimer() {
    sigevent sev{};
    sev.sigev_notify = SIGEV_THREAD_ID;
    sev.sigev_signo = SIGSEGV;
    sev._sigev_un._tid = static_cast<pid_t>(::gettid());
    ok_ = ::timer_create(CLOCK_MONOTONIC, &sev, &timer_) == 0;
  }
  ~InjectionTimer() {
    t_injectArmed = 0;
    if (ok_) ::timer_delete(timer_);
  }
  InjectionTimer(const InjectionTimer&) = delete;
  InjectionTimer& operator=(const InjectionTimer&) = delete;
  // Arms that did not land in a tick (the tick ended first).
  int misses() const { return ok_ ? misses_ : 1 << 20; }
  bool arm(long delayNs) {
    if (!ok_) return false;
    if (armed_) ++misses_;  // armed before and not landed: it missed
    armed_ = true;
    t_injectArmed = 1;
    itimerspec its{};
    its.it_value.tv_nsec = delayNs;
    return ::timer_settime(timer_, 0, &its, nullptr) == 0;
  }

 private:
  timer_t timer_{};
  bool ok_ = false;
  bool armed_ = false;
  int misses_ = 0;
};

// One tick under a recovery point. Kept in its own small frame (noinline) so that no local of
// the caller lives across sigsetjmp/siglongjmp.
__attribute__((noinline)) Outcome runTick(Module* module, std::string* what, FaultInjection::Kind inject,
                                          InjectionTimer* timer) {
  sigjmp_buf recovery;
  // sigsetjmp saves the signal mask (1) so the mask is restored after a fault.
  if (sigsetjmp(recovery, 1) != 0) return Outcome::Crashed;  // from faultHandler
  t_recovery = &recovery;
  volatile Outcome outcome = Outcome::Ok;
  try {
    if (inject == FaultInjection::Kind::Exception) throw std::runtime_error("debug.crash: injected exception");
    // 5 ms in: a module that blocks (sockets, the DCM's semaphore, a camera) is inside its wait.
    // A module whose ticks are shorter than that never meets the timer: after a few misses the
    // signal comes at once, from the tick's own thread.
    if (inject == FaultInjection::Kind::Signal && timer) {
      if (timer->misses() < 3) {
        timer->arm(5'000'000);
      } else {
        t_injectArmed = 1;
        ::pthread_kill(::pthread_self(), SIGSEGV);
      }
    }
    module->tick();
  } catch (const std::exception& e) {
    outcome = Outcome::Threw;
    *what = e.what();
  } catch (...) {
    outcome = Outcome::Threw;
    *what = "unknown exception";
  }
  t_recovery = nullptr;
  return outcome;
}

}  // namespace

struct ThreadWatcher::Watched {
  ThreadSpec spec;
  // Every OS thread this module has run on, in order: one, plus one per crash of a module
  // with freshThreadAfterCrash (a crashed thread starts its successor, then ends).
  std::mutex threadsMutex;
  std::vector<std::thread> threads;
  mutable std::mutex statsMutex;
  ThreadStats stats;
  // Owned by whichever thread runs the module now (one at a time).
  bool injected = false;  // debug.crash done
  rstime::Microseconds restartDelay = 0;
  rstime::Microseconds lastSpoken = -60'000'000;
};

namespace {
// Modules abandoned after a crash: never destroyed (their destructors could fault again),
// but kept reachable so leak checkers report real leaks, not these.
void bury(std::unique_ptr<Module> m) {
  static std::mutex mutex;
  static auto* graveyard = new std::vector<Module*>();
  std::lock_guard<std::mutex> lock(mutex);
  graveyard->push_back(m.release());
}
}  // namespace

ThreadWatcher::ThreadWatcher() { installFaultHandlers(); }

ThreadWatcher::~ThreadWatcher() {
  requestStop();
  join();
}

void ThreadWatcher::installFaultHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct sigaction sa{};
    sa.sa_sigaction = faultHandler;
    sa.sa_flags = SA_SIGINFO | SA_ONSTACK | SA_NODEFER;
    sigemptyset(&sa.sa_mask);
    for (int sig : kFaultSignals) sigaction(sig, &sa, nullptr);
  });
}

void ThreadWatcher::start(ThreadSpec spec) {
  auto w = std::make_unique<Watched>();
  w->spec = std::move(spec);
  w->stats.name = w->spec.name;
  Watched& ref = *w;
  threads_.push_back(std::move(w));
  std::lock_guard<std::mutex> lock(ref.threadsMutex);
  ref.threads.emplace_back([this, &ref] { run(ref, false); });
}

void ThreadWatcher::requestStop() { stop_.store(true); }

void ThreadWatcher::join() {
  // In order: a thread that crashed has appended its successor before it ends, so when thread
  // i is joined every thread it started is already in the list.
  for (auto& w : threads_) {
    for (std::size_t i = 0;; ++i) {
      std::thread t;
      {
        std::lock_guard<std::mutex> lock(w->threadsMutex);
        if (i >= w->threads.size()) break;
        t = std::move(w->threads[i]);
      }
      if (t.joinable()) t.join();
    }
  }
}

std::vector<ThreadStats> ThreadWatcher::stats() const {
  std::vector<ThreadStats> out;
  for (const auto& w : threads_) {
    std::lock_guard<std::mutex> lock(w->statsMutex);
    out.push_back(w->stats);
  }
  return out;
}

void ThreadWatcher::run(Watched& w, bool successor) {
  const ThreadSpec& spec = w.spec;
  pthread_setname_np(pthread_self(), spec.name.substr(0, 15).c_str());
  rslog::setThreadMaxLevel(spec.maxLogLevel);
  if (spec.realtimePriority > 0) {
    sched_param p{};
    p.sched_priority = spec.realtimePriority;
    if (pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) != 0)
      llog(WARNING) << spec.name << ": cannot get SCHED_FIFO priority " << spec.realtimePriority
                    << " (not root?); running at normal priority";
  }
  AltStack altStack;
  // Fault signals must not be blocked in this thread (a blocked SIGSEGV kills the process).
  sigset_t faults;
  sigemptyset(&faults);
  for (int sig : kFaultSignals) sigaddset(&faults, sig);
  pthread_sigmask(SIG_UNBLOCK, &faults, nullptr);

  std::unique_ptr<InjectionTimer> injectionTimer;
  if (spec.inject.kind == FaultInjection::Kind::Signal) injectionTimer = std::make_unique<InjectionTimer>();

  if (successor && spec.handOver) spec.handOver();  // the crashed thread is gone for good

  std::unique_ptr<Module> module;
  rstime::Microseconds& restartDelay = w.restartDelay;
  rstime::Microseconds& lastSpoken = w.lastSpoken;
  const rstime::Clock& clock = spec.clock ? *spec.clock : rstime::monotonicClock();
  rstime::Microseconds next = clock.nowUs();
  while (!stop_.load()) {
    if (!module) {
      try {
        module = spec.factory();
        llog(INFO) << spec.name << ": module constructed";
      } catch (const std::exception& e) {
        llog(ERROR) << spec.name << ": constructing the module threw: " << e.what();
      }
      if (!module) {
        restartDelay = std::min<rstime::Microseconds>(std::max<rstime::Microseconds>(restartDelay * 2, 10'000), 1'000'000);
        rstime::sleepForUs(restartDelay);
        continue;
      }
    }
    if (spec.period > 0) {
      // In slices, so a stop is seen within 100 ms of wall time even while an injected clock
      // stands still (the simulator paused or gone).
      if (!clock.waitForTickUs(next, 100'000)) continue;
      next += spec.period;
      const rstime::Microseconds now = clock.nowUs();
      if (now > next + spec.period) next = now;  // fell far behind: don't try to catch up
    }
    const rstime::Microseconds start = rstime::nowUs();
    std::string what;
    const FaultInjection::Kind inject =
        !w.injected && w.stats.ticks >= spec.inject.afterTicks ? spec.inject.kind : FaultInjection::Kind::None;
    t_injectLanded = 0;
    const Outcome outcome = runTick(module.get(), &what, inject, injectionTimer.get());
    // An exception once the stop has been asked for is the tick giving way to it (a wait that
    // ends with the stop: SimCamera::read() asks watcher.stopRequested()), not a failure: not
    // counted, not spoken, nothing rebuilt; the thread ends (issue 23).
    const bool gaveWay = outcome == Outcome::Threw && inject == FaultInjection::Kind::None && stop_.load();
    const bool threw = outcome == Outcome::Threw && !gaveWay, crashed = outcome == Outcome::Crashed;
    const bool injectedNow = (inject == FaultInjection::Kind::Exception && threw) ||
                             (inject == FaultInjection::Kind::Signal && crashed && t_injectLanded);
    if (injectedNow) {
      w.injected = true;
      llog(WARNING) << spec.name << ": debug.crash: " << (threw ? "exception" : "SIGSEGV")
                    << " injected at tick " << w.stats.ticks;
    }

    const rstime::Microseconds elapsed = rstime::nowUs() - start;
    {
      std::lock_guard<std::mutex> lock(w.statsMutex);
      ++w.stats.ticks;
      w.stats.totalTickUs += elapsed;
      w.stats.maxTickUs = std::max(w.stats.maxTickUs, elapsed);
      if (threw) ++w.stats.exceptions;
      if (crashed) ++w.stats.crashes;
    }
    if (gaveWay) {
      llog(INFO) << spec.name << ": the tick gave way to the stop: " << what;
      break;
    }
    if (spec.expectedMax > 0 && elapsed > spec.expectedMax && !crashed && !threw) {
      {
        std::lock_guard<std::mutex> lock(w.statsMutex);
        ++w.stats.overruns;
      }
      llog(WARNING) << spec.name << ": tick took " << elapsed << " us, expected at most "
                    << spec.expectedMax << " us";
      if (elapsed > 2 * spec.expectedMax && start - lastSpoken > 10'000'000) {
        SAY(spec.name + " is running slow");
        lastSpoken = start;
      }
    }
    if (threw) {
      llog(ERROR) << spec.name << ": exception out of the module: " << what << "; rebuilding it";
      SAY("exception in " + spec.name);
      module.reset();
    } else if (crashed) {
      llog(ERROR) << spec.name << ": " << signalName(t_faultSignal) << " at address "
                  << const_cast<void*>(t_faultAddress) << "; abandoning the module and rebuilding it";
      SAY("crash detected in " + spec.name);
      bury(std::move(module));  // see the header: leaked on purpose
      if (spec.freshThreadAfterCrash) {
        // This thread's library state (Asio's thread-local call stack, its recycled handler
        // memory) may point into the stack frames the fault abandoned: it never runs the
        // module again. A fresh thread builds a fresh module; this one ends.
        restartDelay = std::min<rstime::Microseconds>(std::max<rstime::Microseconds>(restartDelay * 2, 10'000), 1'000'000);
        rstime::sleepForUs(restartDelay);
        if (stop_.load()) break;
        llog(INFO) << spec.name << ": continuing on a fresh thread";
        {
          std::lock_guard<std::mutex> lock(w.statsMutex);
          ++w.stats.freshThreads;
        }
        std::lock_guard<std::mutex> lock(w.threadsMutex);
        w.threads.emplace_back([this, &w] { run(w, true); });
        return;  // the AltStack and the injection timer of this thread go with it
      }
    }
    if (threw || crashed) {
      clock.ticksEnded();  // a lockstep clock does not wait for us while the module is rebuilt
      restartDelay = std::min<rstime::Microseconds>(std::max<rstime::Microseconds>(restartDelay * 2, 10'000), 1'000'000);
      rstime::sleepForUs(restartDelay);
    } else {
      restartDelay = 0;
    }
  }
  clock.ticksEnded();
  module.reset();
  llog(INFO) << spec.name << ": stopped";
}
