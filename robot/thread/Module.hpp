// What a thread runs (§3.1.2): a module with one tick(). The ThreadWatcher calls tick() in a
// loop at the thread's cycle and rebuilds the module from its factory after an exception or
// a crash, so a module keeps its state in itself and takes its dependencies (blackboard
// sections, seams) in its constructor.
#pragma once

class Module {
 public:
  virtual ~Module() = default;
  virtual void tick() = 0;
};
