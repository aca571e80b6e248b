#include "thread/ThreadWatcher.hpp"

#include <pthread.h>
#include <sched.h>
#include <setjmp.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <exception>

#include "utils/llog.hpp"
#include "utils/speech.hpp"

namespace {

// The recovery point of the current thread while it is inside tick(); null elsewhere.
// initial-exec TLS: reading it from a signal handler never allocates.
__thread sigjmp_buf* t_recovery __attribute__((tls_model("initial-exec"))) = nullptr;
__thread volatile sig_atomic_t t_faultSignal __attribute__((tls_model("initial-exec"))) = 0;
__thread void* volatile t_faultAddress __attribute__((tls_model("initial-exec"))) = nullptr;

void faultHandler(int sig, siginfo_t* info, void*) {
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

// One tick under a recovery point. Kept in its own small frame (noinline) so that no local of
// the caller lives across sigsetjmp/siglongjmp.
__attribute__((noinline)) Outcome runTick(Module* module, std::string* what) {
  sigjmp_buf recovery;
  // sigsetjmp saves the signal mask (1) so the mask is restored after a fault.
  if (sigsetjmp(recovery, 1) != 0) return Outcome::Crashed;  // from faultHandler
  t_recovery = &recovery;
  volatile Outcome outcome = Outcome::Ok;
  try {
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
  std::thread thread;
  mutable std::mutex statsMutex;
  ThreadStats stats;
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
  ref.thread = std::thread([this, &ref] { run(ref); });
}

void ThreadWatcher::requestStop() { stop_.store(true); }

void ThreadWatcher::join() {
  for (auto& w : threads_)
    if (w->thread.joinable()) w->thread.join();
}

std::vector<ThreadStats> ThreadWatcher::stats() const {
  std::vector<ThreadStats> out;
  for (const auto& w : threads_) {
    std::lock_guard<std::mutex> lock(w->statsMutex);
    out.push_back(w->stats);
  }
  return out;
}

void ThreadWatcher::run(Watched& w) {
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

  std::unique_ptr<Module> module;
  rstime::Microseconds restartDelay = 0;
  rstime::Microseconds next = rstime::nowUs();
  rstime::Microseconds lastSpoken = -60'000'000;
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
      rstime::sleepUntilUs(next);
      next += spec.period;
      const rstime::Microseconds now = rstime::nowUs();
      if (now > next + spec.period) next = now;  // fell far behind: don't try to catch up
    }
    const rstime::Microseconds start = rstime::nowUs();
    std::string what;
    const Outcome outcome = runTick(module.get(), &what);
    const bool threw = outcome == Outcome::Threw, crashed = outcome == Outcome::Crashed;

    const rstime::Microseconds elapsed = rstime::nowUs() - start;
    {
      std::lock_guard<std::mutex> lock(w.statsMutex);
      ++w.stats.ticks;
      w.stats.totalTickUs += elapsed;
      w.stats.maxTickUs = std::max(w.stats.maxTickUs, elapsed);
      if (threw) ++w.stats.exceptions;
      if (crashed) ++w.stats.crashes;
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
    }
    if (threw || crashed) {
      restartDelay = std::min<rstime::Microseconds>(std::max<rstime::Microseconds>(restartDelay * 2, 10'000), 1'000'000);
      rstime::sleepForUs(restartDelay);
    } else {
      restartDelay = 0;
    }
  }
  module.reset();
  llog(INFO) << spec.name << ": stopped";
}
