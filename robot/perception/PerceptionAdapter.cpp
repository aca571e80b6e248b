#include "perception/PerceptionAdapter.hpp"

#include "utils/llog.hpp"

PerceptionAdapter::PerceptionAdapter(Blackboard& bb, const ActionCommand::Body& defaultBody)
    : bb_(bb), defaultBody_(defaultBody), out_(bb.behaviour.read()) {}

void PerceptionAdapter::tick() {
  const MotionBlackboard motion = bb_.motion.read();
  if (motion.ticks == lastMotionTicks_ && motion.ticks != 0)
    llog(VERBOSE) << "no new sensor data since the last perception cycle";
  lastMotionTicks_ = motion.ticks;

  out_.request.body = defaultBody_;
  ++out_.cycles;
  bb_.behaviour.write(out_);
}
