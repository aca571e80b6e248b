#include "Recorder.hpp"

#include <stdexcept>

namespace motiontools {

Recorder::Recorder(const std::string& path) : out_(path) {
  if (!out_) throw std::runtime_error("cannot write the recording " + path);
  out_ << RECORDING_HEADER << '\n';
}

void Recorder::write(SimRig& rig) {
  const sim::ObjectTruth t = rig.truth();
  const walk::FastWalkState& s = rig.fastWalk().state();
  const OdometryTrack& o = rig.track();
  out_ << rig.seconds() << ',' << t.x << ',' << t.y << ',' << t.heading << ',' << t.z << ','
       << (t.fallen ? 1 : 0) << ',' << s.forward << ',' << s.left << ',' << s.turn << ','
       << (s.leftPhase ? 1 : 0) << ',' << s.t << ',' << s.copX << ',' << s.copY << ','
       << s.filCopY << ',' << s.accX << ',' << s.feedback << ',' << s.liftL << ',' << s.liftR
       << ',' << s.lastStepS << ',' << o.x << ',' << o.y << ',' << o.theta << ',' << s.tiltPitch << ','
       << s.tiltRoll << '\n';
}

}  // namespace motiontools
