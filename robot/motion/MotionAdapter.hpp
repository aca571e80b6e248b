// The Motion thread's module (§6.3, Fig 6.4): Touch -> Generator -> Effector, one tick per
// DCM cycle. Touch::read() blocks until the next cycle, so this module is clocked by libagent
// (or by NullTouch's 100 Hz timer offline) rather than by the watcher's period.
// Reads: the behaviour section (behaviour's ActionCommand). Writes: the motion section (sensors,
// action, odometry) and the buttons section (chest gestures libagent passes on). Motion sees no
// Perception type: both payloads are plain data in types/.
#pragma once

#include <memory>

#include "blackboard/Section.hpp"
#include "motion/effector/Effector.hpp"
#include "motion/generator/Generator.hpp"
#include "motion/touch/Touch.hpp"
#include "thread/Module.hpp"
#include "types/BehaviourBlackboard.hpp"
#include "types/ButtonPresses.hpp"
#include "types/MotionBlackboard.hpp"

class MotionAdapter : public Module {
 public:
  MotionAdapter(const Section<BehaviourBlackboard>& behaviour, Section<MotionBlackboard>& motion,
                Section<ButtonPresses>& buttons, std::unique_ptr<Touch> touch, std::unique_ptr<Generator> generator,
                std::unique_ptr<Effector> effector);
  void tick() override;

 private:
  const Section<BehaviourBlackboard>& behaviourIn_;
  Section<MotionBlackboard>& motionOut_;
  Section<ButtonPresses>& buttonsOut_;
  std::unique_ptr<Touch> touch_;
  std::unique_ptr<Generator> generator_;
  std::unique_ptr<Effector> effector_;
  MotionBlackboard state_{};
  ButtonPresses buttons_{};
};
