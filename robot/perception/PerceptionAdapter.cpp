#include "perception/PerceptionAdapter.hpp"

#include "utils/llog.hpp"
#include "utils/time.hpp"

namespace {
constexpr float kUnknownVarMm2 = 9000.0f * 9000.0f;  // anywhere on the field
constexpr float kUnknownVarRad2 = 4 * 3.15f * 3.15f;  // any heading
}  // namespace

PerceptionAdapter::PerceptionAdapter(Blackboard& bb, const ActionCommand::Body& defaultBody,
                                     const kinematics::KinematicsConfig& kinematicsConfig,
                                     std::shared_ptr<vision::Camera> camera,
                                     std::shared_ptr<const vision::ColourTable> colourTable)
    : bb_(bb),
      defaultBody_(defaultBody),
      kinematics_(kinematicsConfig),
      camera_(std::move(camera)),
      perception_(bb.perception.read()),
      own_(bb.own.read()),
      out_(bb.behaviour.read()) {
  if (camera_ && colourTable) vision_ = std::make_unique<vision::Vision>(std::move(colourTable));
}

void PerceptionAdapter::tick() {
  vision::CameraFrame frame;
  if (camera_) frame = camera_->read();  // blocks until the next frame

  const MotionBlackboard motion = bb_.motion.read();
  if (motion.ticks == lastMotionTicks_ && motion.ticks != 0)
    llog(VERBOSE) << "no new sensor data since the last perception cycle";
  lastMotionTicks_ = motion.ticks;

  // §4.3: the kinematic chain from the support foot to both cameras, for this cycle's joints.
  kinematics_.update(motion.sensors.jointAngles, kinematics::supportFootFromFsrs(motion.sensors),
                     perception_.geometry);
  if (vision_ && frame.yuyv) {
    vision_->process(frame.image(), perception_.geometry.cameraOf(frame.which), perception_.vision);
    ++perception_.frames;
  }
  ++perception_.cycles;
  bb_.perception.write(perception_);

  // What we tell the team (§3.4.2). Without localisation the pose is unknown: its variance
  // says so (a team-mate weighs it by the variance, §5.6.3).
  own_.action = motion.activeAction;
  own_.pose.var = {kUnknownVarMm2, 0, 0, 0, kUnknownVarMm2, 0, 0, 0, kUnknownVarRad2};
  if (frame.yuyv && perception_.vision.ballSeen && perception_.vision.ball.rrValid) {
    own_.ballRr = perception_.vision.ball.rr;
    own_.ballSeenUs = rstime::nowUs();
  }
  bb_.own.write(own_);

  out_.request.body = defaultBody_;
  ++out_.cycles;
  bb_.behaviour.write(out_);
}
