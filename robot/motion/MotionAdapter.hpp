// The Motion thread's module (§6.3, Fig 6.4): Touch -> Generator -> Effector, one tick per
// DCM cycle. Touch::read() blocks until the next cycle, so this module is clocked by libagent
// (or by NullTouch's 100 Hz timer offline) rather than by the watcher's period.
// Reads: behaviour's ActionCommand. Writes: the motion section (sensors, action, odometry)
// and the buttons section (chest gestures libagent passes on).
#pragma once

#include <memory>

#include "blackboard/Blackboard.hpp"
#include "motion/effector/Effector.hpp"
#include "motion/generator/Generator.hpp"
#include "motion/touch/Touch.hpp"
#include "thread/Module.hpp"

class MotionAdapter : public Module {
 public:
  MotionAdapter(Blackboard& bb, std::unique_ptr<Touch> touch, std::unique_ptr<Generator> generator,
                std::unique_ptr<Effector> effector);
  void tick() override;

 private:
  Blackboard& bb_;
  std::unique_ptr<Touch> touch_;
  std::unique_ptr<Generator> generator_;
  std::unique_ptr<Effector> effector_;
  MotionBlackboard state_{};
  ButtonPresses buttons_{};
};
