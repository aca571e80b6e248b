// The thread watcher (report §3.1.2, "SafelyRun"): every runswift thread runs its module's
// tick() in a loop under a watcher that
//   1. times each tick and logs one that overruns its expected maximum (and says so aloud
//      when it is badly over: more than twice the maximum);
//   2. catches an exception out of tick(), logs it and rebuilds the module from its factory
//      (one thrown once the stop has been asked for is the tick giving way to the stop, e.g.
//      SimCamera::read() asking stopRequested(): logged at INFO, not counted, the thread ends);
//   3. catches SIGSEGV / SIGFPE / SIGBUS / SIGILL raised inside tick(), logs it, says "crash
//      detected in <thread>", abandons the module and rebuilds it, while the other threads keep
//      running.
//
// How crash recovery works: before each tick the watcher records a sigsetjmp() point in a
// thread-local slot. The process-wide fault handler (on an alternate signal stack, so a stack
// overflow can be caught too) siglongjmp()s back to that point when the fault happened on a
// watched thread inside tick(); anywhere else it restores the default action and re-raises,
// so a crash outside a module still produces a core dump.
//
// Limits, stated plainly: the crashed module is leaked, not destroyed (its destructor could
// fault again; the report also leaks it). Its stack is unwound without destructors, so any
// lock it held stays held, and if it faulted inside malloc or another library the heap or that
// library may be corrupt. A fault in a module that shares state with other threads through
// anything but the blackboard can therefore still bring the process down or hang a thread;
// the watcher counts restarts and a module that keeps crashing is rebuilt with a growing delay
// (up to 1 s) instead of spinning. It is a way to finish a game, not a substitute for fixing
// the bug: every recovery is logged with the signal and the faulting address.
//
// Modules inside a library with thread-local state (ThreadSpec::freshThreadAfterCrash; the
// network threads, which spend nearly all their time inside Boost.Asio): the siglongjmp leaves
// that state pointing into the abandoned stack (Asio's per-thread call stack and handler-memory
// cache), so a module rebuilt on the same thread crashed again at once, for ever, or corrupted
// the heap (issue 20). For these, the crashed thread never runs the module again: it starts a
// fresh thread, which builds a fresh module (with its own io_context), and ends. Guaranteed:
// the new module starts from clean thread-local state, and a crash is recovered like any
// other. Not guaranteed: the abandoned module's objects (its io_context, its socket, which
// stays bound and open) are leaked with it, and a lock it held inside the library stays held,
// which matters only if something else shares that lock (the modules share nothing but the
// blackboard).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "thread/FaultInjection.hpp"
#include "thread/Module.hpp"
#include "utils/Clock.hpp"
#include "utils/llog.hpp"
#include "utils/time.hpp"

struct ThreadSpec {
  std::string name;                                  // "perception", "motion", ...
  std::function<std::unique_ptr<Module>()> factory;  // builds (and rebuilds) the module
  rstime::Microseconds period = 0;       // 0: tick back to back (the module blocks itself)
  rstime::Microseconds expectedMax = 0;  // a tick longer than this is an overrun; 0: unchecked
  int realtimePriority = 0;              // SCHED_FIFO priority if > 0 (Motion on the robot)
  rslog::Level maxLogLevel = rslog::Level::DEBUG3;  // cap on this thread's logging
  FaultInjection inject{};                          // debug.crash
  // After a crash, continue on a fresh OS thread instead of this one (see the header comment:
  // for modules inside a library with thread-local state, Boost.Asio for the network threads).
  bool freshThreadAfterCrash = false;
  // Run on the fresh thread before it builds its module: hands over what the crashed thread
  // owned (the blackboard sections it writes: Section::releaseWriter()).
  std::function<void()> handOver{};
  // The clock `period` is measured on (null: the monotonic clock): the injected clock, so that a
  // thread without a camera ticks at 30 Hz of simulated time in the simulator. A tick's duration
  // and expectedMax are always wall time (the robot's CPU budget; utils/Clock.hpp).
  std::shared_ptr<const rstime::Clock> clock{};
};

struct ThreadStats {
  std::string name;
  std::uint64_t ticks = 0;
  std::uint64_t overruns = 0;
  std::uint64_t exceptions = 0;
  std::uint64_t crashes = 0;
  std::uint64_t freshThreads = 0;  // crashes after which the module moved to a fresh thread
  rstime::Microseconds totalTickUs = 0;
  rstime::Microseconds maxTickUs = 0;
};

class ThreadWatcher {
 public:
  ThreadWatcher();
  ~ThreadWatcher();  // stops and joins every thread
  ThreadWatcher(const ThreadWatcher&) = delete;
  ThreadWatcher& operator=(const ThreadWatcher&) = delete;

  void start(ThreadSpec spec);
  // Asks every thread to finish its current tick and stop; join() waits for them.
  void requestStop();
  void join();
  bool stopRequested() const { return stop_.load(); }

  std::vector<ThreadStats> stats() const;

  // Installs the process-wide fault handlers (idempotent; start() calls it).
  static void installFaultHandlers();

 private:
  struct Watched;
  void run(Watched& w, bool successor);

  std::atomic<bool> stop_{false};
  std::vector<std::unique_ptr<Watched>> threads_;
};
