#include "motion/MotionAdapter.hpp"

MotionAdapter::MotionAdapter(const Section<BehaviourBlackboard>& behaviour, Section<MotionBlackboard>& motion,
                             Section<ButtonPresses>& buttons, std::unique_ptr<Touch> touch,
                             std::unique_ptr<Generator> generator, std::unique_ptr<Effector> effector)
    : behaviourIn_(behaviour),
      motionOut_(motion),
      buttonsOut_(buttons),
      touch_(std::move(touch)),
      generator_(std::move(generator)),
      effector_(std::move(effector)) {
  // A rebuilt module (after a crash) continues the counts the blackboard already holds.
  state_ = motionOut_.read();
  buttons_ = buttonsOut_.read();
}

void MotionAdapter::tick() {
  const TouchFrame frame = touch_->read();
  ActionCommand::All request = behaviourIn_.read().request;
  if (frame.standing) request.body.actionType = ActionCommand::Body::INITIAL;  // §6.3.2

  Odometry delta;
  const JointValues joints = generator_->makeJoints(request, frame.sensors, delta);
  effector_->actuate(joints, request.leds);

  state_.sensors = frame.sensors;
  state_.sensorTimestamp = frame.timestamp;
  state_.jointHistory.push(frame.timestamp, frame.sensors.jointAngles,
                           frame.sensors.sensors[body::Sensors::InertialAngleX],
                           frame.sensors.sensors[body::Sensors::InertialAngleY]);
  state_.missedFrames += frame.missedFrames;
  ++state_.ticks;
  // What runs: the fall guard's DEAD or get-up while it has the body, else the request. The
  // request alone hid the falls from Perception (localisation's "no updates while down").
  const ActionCommand::Body::ActionType guard = generator_->overriding();
  state_.activeAction = guard != ActionCommand::Body::NONE ? guard : request.body.actionType;
  state_.odometry += delta;
  motionOut_.write(state_);
  if (frame.buttons.chestClicks) {  // a gesture libagent passed on (§6.13), e.g. penalise
    buttons_.chestClicks = frame.buttons.chestClicks;
    buttons_.gestures += frame.buttons.gestures ? frame.buttons.gestures : 1;  // a Touch that does not count: 1
    buttonsOut_.write(buttons_);
  }
}
