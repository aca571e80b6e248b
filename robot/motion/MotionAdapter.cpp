#include "motion/MotionAdapter.hpp"

MotionAdapter::MotionAdapter(Blackboard& bb, std::unique_ptr<Touch> touch,
                             std::unique_ptr<Generator> generator, std::unique_ptr<Effector> effector)
    : bb_(bb), touch_(std::move(touch)), generator_(std::move(generator)), effector_(std::move(effector)) {
  // A rebuilt module (after a crash) continues the counts the blackboard already holds.
  state_ = bb_.motion.read();
  buttons_ = bb_.buttons.read();
}

void MotionAdapter::tick() {
  const TouchFrame frame = touch_->read();
  ActionCommand::All request = bb_.behaviour.read().request;
  if (frame.standing) request.body.actionType = ActionCommand::Body::INITIAL;  // §6.3.2

  Odometry delta;
  const JointValues joints = generator_->makeJoints(request, frame.sensors, delta);
  effector_->actuate(joints, request.leds);

  state_.sensors = frame.sensors;
  state_.sensorTimestamp = frame.timestamp;
  state_.missedFrames += frame.missedFrames;
  ++state_.ticks;
  state_.activeAction = request.body.actionType;
  state_.odometry += delta;
  bb_.motion.write(state_);
  if (frame.buttons.chestClicks) {  // a gesture libagent passed on (§6.13), e.g. penalise
    buttons_.chestClicks = frame.buttons.chestClicks;
    buttons_.gestures += frame.buttons.gestures ? frame.buttons.gestures : 1;  // a Touch that does not count: 1
    bb_.buttons.write(buttons_);
  }
}
