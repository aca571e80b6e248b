#include "perception/PerceptionAdapter.hpp"

#include "utils/llog.hpp"

namespace {
constexpr float kUnknownVarMm2 = 9000.0f * 9000.0f;  // anywhere on the field
constexpr float kUnknownVarRad2 = 4 * 3.15f * 3.15f;  // any heading
}  // namespace

PerceptionAdapter::PerceptionAdapter(Blackboard& bb, const rstime::Clock& clock, const ActionCommand::Body& defaultBody,
                                     const kinematics::KinematicsConfig& kinematicsConfig,
                                     std::shared_ptr<vision::Camera> camera,
                                     std::shared_ptr<const vision::ColourTable> colourTable,
                                     const loc::LocalisationConfig& localisationConfig,
                                     const behaviour::StageSettings& behaviourSettings,
                                     std::shared_ptr<recording::PerceptionTap> tap)
    : bb_(bb),
      clock_(clock),
      defaultBody_(defaultBody),
      kinematics_(kinematicsConfig),
      camera_(std::move(camera)),
      localiser_(localisationConfig),
      perception_(bb.perception.read()),
      own_(bb.own.read()),
      out_(bb.behaviour.read()),
      behaviour_(behaviourSettings, defaultBody),
      tap_(std::move(tap)) {
  if (camera_ && colourTable) vision_ = std::make_unique<vision::Vision>(std::move(colourTable));
  if (!localisationConfig.logFile.empty())
    localisationLog_ = std::make_unique<loc::LocalisationLog>(localisationConfig.logFile);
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
  bool newFrame = false;
  if (frame.detections) {  // perfect perception (vision.camera=perfect): no pixels, no vision
    perception_.vision = *frame.detections;
    ++perception_.frames;
    newFrame = true;
  } else if (vision_ && frame.yuyv) {
    vision_->process(frame.image(), perception_.geometry.cameraOf(frame.which), perception_.vision);
    ++perception_.frames;
    newFrame = true;
  }
  ++perception_.cycles;
  bb_.perception.write(perception_);

  // Chapter 5: odometry, action and feet from Motion, the new frame, the team's balls (§5.6.3)
  // with their ages carried onto Motion's clock. The receiver stamps packets with the injected
  // clock, which is Motion's sensor clock in the simulator and the same monotonic clock on a robot.
  const teamcomm::TeamData team = bb_.team.read();
  const rstime::Microseconds now = clock_.nowUs();
  std::array<loc::TeamBall, teamcomm::kMaxPlayer + 1> mates{};
  std::size_t numMates = 0;
  for (const teamcomm::Teammate& m : team.mates) {
    const rstime::Microseconds age = m.present ? m.ballAgeUs(now) : -1;
    if (age < 0) continue;
    const teamcomm::TeamPacket& p = m.packet;
    mates[numMates++] = {p.ball[0], p.ball[1], {p.ballVar[0], p.ballVar[1], p.ballVar[1], p.ballVar[2]},
                         motion.sensorTimestamp - age};
  }
  loc::LocalisationInput in;
  in.nowUs = motion.sensorTimestamp;
  in.odometry = motion.odometry;
  in.action = motion.activeAction;
  in.footPressureKg = motion.ticks ? motion.sensors.totalFootWeight() : -1;
  in.frame = newFrame ? &perception_.vision : nullptr;
  in.sonarMm = {1000 * motion.sensors.sonar[body::Sonar::index(body::Sonar::Left, 0)],
                1000 * motion.sensors.sonar[body::Sonar::index(body::Sonar::Right, 0)]};
  in.teamBalls = std::span<const loc::TeamBall>(mates.data(), numMates);
  // Which end we attack: the GameController's colour of our goal (v7) says it, and changes
  // at half time; the other goal is the one at +x of our field frame.
  const gc::GameInfo game = bb_.game.read();
  const gc::GoalColour ourGoal = game.ourGoalColour;
  in.opponentGoal = ourGoal == gc::GoalColour::Blue     ? vision::Yellow
                    : ourGoal == gc::GoalColour::Yellow ? vision::Blue
                                                        : vision::Unclassified;
  localiser_.tick(in, localisation_);
  bb_.localisation.write(localisation_);
  if (localisationLog_) localisationLog_->write(motion.sensorTimestamp, in.frame, localisation_);

  // What we tell the team (§3.4.2): the pose and its covariance; until the first fix the
  // variance says the pose is unknown (a team-mate weighs it by the variance, §5.6.3).
  own_.action = motion.activeAction;
  own_.pose = localisation_.pose;
  if (!localisation_.converged)
    own_.pose.var = {kUnknownVarMm2, 0, 0, 0, kUnknownVarMm2, 0, 0, 0, kUnknownVarRad2};
  if (localisation_.ballEgo.valid) {
    const loc::BallEstimate& b = localisation_.ballEgo;
    own_.ballAbs.x = b.x;
    own_.ballAbs.y = b.y;
    own_.ballAbs.var = {b.var[0], b.var[1], 0, b.var[2], b.var[3], 0, 0, 0, 0};
  }
  if (newFrame && perception_.vision.ballSeen && perception_.vision.ball.rrValid) {
    own_.ballRr = perception_.vision.ball.rr;
    // "Seen at" is the frame's stamp (the camera's clock: DCM time in the simulator), not when
    // this cycle ran; the team transmitter and the GameController compare it with the clock.
    own_.ballSeenUs = frame.timestampUs > 0 ? frame.timestampUs : now;
  }
  bb_.own.write(own_);

  // §7.3: the top-level skill on this cycle's snapshot; its command goes to Motion through the
  // blackboard, its camera choice (§7.5.2) to the camera for the next frame.
  const ButtonPresses buttons = bb_.buttons.read();
  behaviour::SnapshotInputs bin;
  bin.motion = &motion;
  bin.perception = &perception_;
  bin.newFrame = newFrame;
  bin.localisation = &localisation_;
  bin.game = &game;
  bin.team = &team;
  bin.buttons = &buttons;
  bin.teamClockNowUs = now;
  const behaviour::Request request = behaviour_.tick(bin);
  out_.request = request.command;
  if (tap_) tap_->steer(out_.request, game);  // the Off-Nao remote control, while it is on
  ++out_.cycles;
  bb_.behaviour.write(out_);
  if (tap_) tap_->perceptionTick({frame, newFrame, motion, perception_, localisation_, out_.request, game});
  if (camera_ && behaviour_.python()) camera_->select(request.camera);
}
