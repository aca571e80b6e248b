// The behaviour stage (§3.3, §7.3): embedded Python 3 (pybind11) running the top-level skill
// of the behaviour folder once per Perception cycle.
//  - One interpreter per process (PythonInterpreter); a Perception module rebuilt after an
//    exception or crash reuses it. The GIL is released between ticks, so the module may be
//    rebuilt on another thread.
//  - Python sees C++ only through the embedded module `robot`, bound from the C++ definitions
//    (ActionCommand, the joint/sensor names, FieldGeometry, the GameController's enums, the
//    snapshot types), never a hand-made copy.
//  - §3.3.1 live reload: the folder is watched with inotify; a changed .py reloads the
//    behaviours at the end of the burst of changes (the next cycle without events), while
//    Motion keeps executing the last command from the blackboard.
//  - A Python error (syntax error on load, exception in a tick, a wrong return type) never
//    leaves this class: it is logged with its traceback, spoken once, and the robot gets the
//    safe command (stand, head still) until a load succeeds again.
//  - Python's time per tick is measured; a tick over behaviour.maxtickms is an overrun,
//    logged (and spoken when badly over) as the thread watcher does for a module.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "perception/behaviour/BehaviourConfig.hpp"
#include "perception/behaviour/BehaviourSnapshot.hpp"
#include "utils/time.hpp"

namespace behaviour {

// The process's Python interpreter. Created once (processInterpreter()); constructing a second
// one throws std::logic_error (pybind11 allows one, and finalising and re-initialising
// CPython leaks and breaks extension modules, so 2010's Py_Finalize/Py_Initialize reload is
// replaced by re-importing the behaviour modules). It is never finalised: threads may still
// hold Python objects while the process exits.
class PythonInterpreter {
 public:
  PythonInterpreter();
  PythonInterpreter(const PythonInterpreter&) = delete;
  PythonInterpreter& operator=(const PythonInterpreter&) = delete;
  static bool exists();
};
PythonInterpreter& processInterpreter();

struct BehaviourStats {
  std::uint64_t ticks = 0;      // Python ticks run
  std::uint64_t loads = 0;      // successful (re)loads, the first included
  std::uint64_t errors = 0;     // load failures and exceptions in ticks
  std::uint64_t safeTicks = 0;  // cycles that got the safe command
  std::uint64_t overruns = 0;
  rstime::Microseconds maxTickUs = 0;
};

class PythonBehaviour {
 public:
  // Loads config.skill from config.path. A Python error here is not thrown: the behaviour
  // starts broken (safe command) and waits for a good file. Throws std::runtime_error only if
  // the folder cannot be watched.
  PythonBehaviour(const BehaviourConfig& config, int playerNumber, int teamNumber);
  ~PythonBehaviour();
  PythonBehaviour(const PythonBehaviour&) = delete;
  PythonBehaviour& operator=(const PythonBehaviour&) = delete;

  // One cycle: reload if the folder changed, run the skill (or the safe command).
  Request tick(const Snapshot& snapshot);

  bool healthy() const { return healthy_; }
  const std::string& lastError() const { return lastError_; }
  const BehaviourStats& stats() const { return stats_; }
  // Python's time of the most recent ticks (up to 65536), microseconds, oldest first.
  std::vector<rstime::Microseconds> recentTickTimesUs() const;

  // The command a broken behaviour gets: stand, head where it is, eyes red.
  static Request safeRequest(kinematics::Camera camera);

 private:
  struct Py;
  void load();
  void fail(const std::string& what, const std::string& detail);

  BehaviourConfig config_;
  int playerNumber_, teamNumber_;
  std::unique_ptr<Py> py_;
  bool healthy_ = false;
  bool errorSpoken_ = false;
  bool reloadPending_ = false;
  std::string lastError_;
  BehaviourStats stats_;
  std::vector<rstime::Microseconds> times_;  // ring buffer
  std::size_t timesNext_ = 0;
  rstime::Microseconds lastSlowSpokenUs_ = 0;
  ActionCommand::Body::ActionType loggedAction_ = ActionCommand::Body::NUMBER_OF_ACTION_TYPES;
  kinematics::Camera camera_ = kinematics::Camera::Top;
};

}  // namespace behaviour
