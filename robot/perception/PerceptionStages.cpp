#include "perception/PerceptionStages.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <stdexcept>

#include "blackboard/Blackboard.hpp"
#include "perception/kinematics/ForwardKinematics.hpp"
#include "perception/kinematics/LegChain.hpp"

namespace {
constexpr float kUnknownVarMm2 = 9000.0f * 9000.0f;  // anywhere on the field
constexpr float kUnknownVarRad2 = 4 * 3.15f * 3.15f;  // any heading
}  // namespace

namespace stage {

// §4.3: the kinematic chain from the support foot to both cameras, for the joints as they were
// when the frame was taken (types/JointHistory.hpp): the newest angles are up to a few cycles
// younger than the frame, and a turning head moves them by degrees. Without a frame (no camera),
// the newest. The support foot changes once a step, so the newest FSRs decide it.
// The IMU's torso angles come from the same history, of the same time (kinematics.torso=imu or
// fused, KinematicsConfig.hpp).
Kinematics::Kinematics(const kinematics::KinematicsConfig& config,
                       std::shared_ptr<kinematics::CameraCalibration> calibration)
    : kinematics_(config), calibration_(std::move(calibration)), tiltFilter_(config.imuBlendS) {
  if (config.logFile.empty()) return;
  log_.reset(std::fopen(config.logFile.c_str(), "w"));
  if (!log_) throw std::runtime_error("kinematics.logfile: cannot write " + config.logFile);
  std::fprintf(log_.get(), "frame_us,camera,support");
  for (const char* w : {"legs", "imu", "fused"})
    std::fprintf(log_.get(), ",%s_x_mm,%s_y_mm,%s_z_mm,%s_pitch_rad,%s_roll_rad,%s_yaw_rad", w, w, w, w, w, w);
  std::fprintf(log_.get(), ",imu_angle_x_rad,imu_angle_y_rad\n");
}

void Kinematics::run(PerceptionCycle& c) {
  if (calibration_ && calibration_->pending()) {  // §4.7: offsets sent while running
    kinematics::KinematicsConfig config = kinematics_.config();
    if (calibration_->take(config)) kinematics_ = kinematics::Kinematics(config);
  }
  using kinematics::TorsoTilt;
  const MotionBlackboard& m = c.motion;
  std::array<float, body::Joints::NUM> joints = m.sensors.jointAngles;
  std::array<float, 2> imu = {m.sensors.sensors[body::Sensors::InertialAngleX],
                              m.sensors.sensors[body::Sensors::InertialAngleY]};
  if (c.frame.timestampUs > 0)
    m.jointHistory.at(c.frame.timestampUs + 1000 * std::int64_t{kinematics_.config().jointDelayMs}, joints, imu[0],
                      imu[1]);
  const kinematics::SupportFoot support = kinematics::supportFootFromFsrs(m.sensors);
  const TorsoTilt mode = kinematics_.config().torsoTilt;
  kinematics::RobotGeometry& out = c.perception.geometry;
  // The leg chain once; the cameras once, from the tilt the mode asks for (fused: the legs'
  // tilt through the filter, so the chain comes first).
  const kinematics::LegChain chain = kinematics_.legChain(joints, support);
  if (mode == TorsoTilt::Legs && !log_) {
    kinematics_.geometry(chain, nullptr, out);
    return;
  }
  const std::array<float, 2> legsTilt = kinematics::rollPitchOf(kinematics::toPlain(chain.torsoToRobot));
  const std::int64_t t = c.frame.timestampUs > 0 ? c.frame.timestampUs : m.sensorTimestamp;
  const std::array<float, 2> fused = tiltFilter_.update(t, imu, legsTilt);
  kinematics_.geometry(chain, mode == TorsoTilt::Imu ? &imu : mode == TorsoTilt::Fused ? &fused : nullptr, out);
  if (log_ && c.frame.timestampUs > 0) log(c, chain, imu, fused);
}

// The frame's camera, three ways: pitch of the optical axis below the horizontal, roll about it
// (+: the image's left side up), yaw; the simulator's --camera-truth uses the same angles.
void Kinematics::log(const PerceptionCycle& c, const kinematics::LegChain& chain, const std::array<float, 2>& imu,
                     const std::array<float, 2>& fused) {
  std::fprintf(log_.get(), "%lld,%d,%c", static_cast<long long>(c.frame.timestampUs),
               c.frame.which == kinematics::Camera::Top ? 0 : 1,
               chain.support == kinematics::SupportFoot::Left ? 'L' : 'R');
  for (const std::array<float, 2>* tilt : {static_cast<const std::array<float, 2>*>(nullptr), &imu, &fused}) {
    const kinematics::RigidTransform p = kinematics_.cameraToRobot(chain, c.frame.which, tilt);
    const float pitch = -std::asin(std::clamp(p.R[2][0], -1.0f, 1.0f));
    std::fprintf(log_.get(), ",%.1f,%.1f,%.1f,%.6f,%.6f,%.6f", p.t.x, p.t.y, p.t.z, pitch,
                 std::atan2(p.R[2][1], p.R[2][2]), std::atan2(p.R[1][0], p.R[0][0]));
  }
  std::fprintf(log_.get(), ",%.6f,%.6f\n", imu[0], imu[1]);
}

Vision::Vision(std::shared_ptr<const vision::ColourTable> colourTable, const vision::VisionParams& params) {
  if (colourTable) vision_ = std::make_unique<vision::Vision>(std::move(colourTable), params);
}

void Vision::run(PerceptionCycle& c) {
  if (c.frame.detections) {  // perfect perception (vision.camera=perfect): no pixels, no vision
    c.perception.vision = *c.frame.detections;
    ++c.perception.frames;
    c.newFrame = true;
  } else if (vision_ && c.frame.yuyv) {
    vision_->process(c.frame.image(), c.perception.geometry.cameraOf(c.frame.which), c.perception.vision);
    ++c.perception.frames;
    c.newFrame = true;
  }
}

void PublishPerception::run(PerceptionCycle& c) {
  ++c.perception.cycles;
  out_.write(c.perception);
}

void TeamAndGame::run(PerceptionCycle& c) {
  // A replay: what the robot heard when it saw this frame. Without it for a frame (none
  // recorded), the last cycle's stays: a replay never mixes in what the receivers hear now.
  if (recorded_) {
    recorded_->teamAndGame(c.team, c.game, c.nowUs);
    return;
  }
  c.team = team_.read();
  c.nowUs = clock_.nowUs();
  c.game = game_.read();
}

Localisation::Localisation(const loc::LocalisationConfig& config, Section<loc::LocalisationState>& out)
    : localiser_(config), out_(out) {
  if (!config.logFile.empty()) log_ = std::make_unique<loc::LocalisationLog>(config.logFile);
}

// Chapter 5: odometry, action and feet from Motion, the new frame, the team's balls (§5.6.3)
// with their ages carried onto Motion's clock. The receiver stamps packets with the injected
// clock, which is Motion's sensor clock in the simulator and the same monotonic clock on a robot.
void Localisation::run(PerceptionCycle& c) {
  const MotionBlackboard& motion = c.motion;
  std::array<loc::TeamBall, teamcomm::kMaxPlayer + 1> mates{};
  std::size_t numMates = 0;
  for (const teamcomm::Teammate& m : c.team.mates) {
    const rstime::Microseconds age = m.present ? m.ballAgeUs(c.nowUs) : -1;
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
  in.frame = c.newFrame ? &c.perception.vision : nullptr;
  in.sonarMm = {1000 * motion.sensors.sonar[body::Sonar::index(body::Sonar::Left, 0)],
                1000 * motion.sensors.sonar[body::Sonar::index(body::Sonar::Right, 0)]};
  in.teamBalls = std::span<const loc::TeamBall>(mates.data(), numMates);
  // Which end we attack: the GameController's colour of our goal (v7) says it, and changes
  // at half time; the other goal is the one at +x of our field frame.
  const gc::GoalColour ourGoal = c.game.ourGoalColour;
  in.opponentGoal = ourGoal == gc::GoalColour::Blue     ? vision::Yellow
                    : ourGoal == gc::GoalColour::Yellow ? vision::Blue
                                                        : vision::Unclassified;
  localiser_.tick(in, c.localisation);
  out_.write(c.localisation);
  if (log_) log_->write(motion.sensorTimestamp, in.frame, c.localisation);
}

// What we tell the team (§3.4.2): the pose and its covariance; until the first fix the
// variance says the pose is unknown (a team-mate weighs it by the variance, §5.6.3).
void TeamReport::run(PerceptionCycle& c) {
  const loc::LocalisationState& l = c.localisation;
  own_.action = c.motion.activeAction;
  own_.pose = l.pose;
  if (!l.converged) own_.pose.var = {kUnknownVarMm2, 0, 0, 0, kUnknownVarMm2, 0, 0, 0, kUnknownVarRad2};
  if (l.ballEgo.valid) {
    const loc::BallEstimate& b = l.ballEgo;
    own_.ballAbs.x = b.x;
    own_.ballAbs.y = b.y;
    own_.ballAbs.var = {b.var[0], b.var[1], 0, b.var[2], b.var[3], 0, 0, 0, 0};
  }
  if (c.newFrame && c.perception.vision.ballSeen && c.perception.vision.ball.rrValid) {
    own_.ballRr = c.perception.vision.ball.rr;
    // "Seen at" is the frame's stamp (the camera's clock: DCM time in the simulator), not when
    // this cycle ran; the team transmitter and the GameController compare it with the clock.
    own_.ballSeenUs = c.frame.timestampUs > 0 ? c.frame.timestampUs : c.nowUs;
  }
  out_.write(own_);
}

// §7.3: the top-level skill on this cycle's snapshot; its command goes to Motion through the
// blackboard, its camera choice (§7.5.2) to the camera for the next frame.
void Behaviour::run(PerceptionCycle& c) {
  const ButtonPresses buttons = buttons_.read();
  behaviour::SnapshotInputs in;
  in.motion = &c.motion;
  in.perception = &c.perception;
  in.newFrame = c.newFrame;
  in.localisation = &c.localisation;
  in.game = &c.game;
  in.team = &c.team;
  in.buttons = &buttons;
  in.teamClockNowUs = c.nowUs;
  const behaviour::Request request = behaviour_.tick(in);
  c.request = request.command;
  if (steer_) steer_->steer(c.request, c.game);  // the Off-Nao remote control, while it is on
  if (behaviour_.python()) c.selectCamera = request.camera;
  state_.request = c.request;
  ++state_.cycles;
  out_.write(state_);
}

void Taps::run(PerceptionCycle& c) {
  if (tap_) tap_->perceptionTick({c.frame, c.newFrame, c.motion, c.perception, c.localisation, c.request, c.game, c.team, c.nowUs});
}

}  // namespace stage

namespace {
constexpr std::array<const char*, 8> kStageNames = {"kinematics",   "vision",     "perception", "teamandgame",
                                                    "localisation", "teamreport", "behaviour",  "taps"};
}  // namespace

void checkPerceptionStageNames(const std::vector<std::string>& names) {
  for (const std::string& name : names)
    if (std::find(kStageNames.begin(), kStageNames.end(), name) == kStageNames.end()) {
      std::string all;
      for (const char* n : kStageNames) all += std::string(all.empty() ? "" : ", ") + n;
      throw std::invalid_argument("debug.perception.off: no Perception stage '" + name + "' (" + all + ")");
    }
}

std::vector<std::unique_ptr<PerceptionStage>> makePerceptionStages(Blackboard& bb, const rstime::Clock& clock,
                                                                   const PerceptionStageSettings& s) {
  checkPerceptionStageNames(s.off);
  std::vector<std::unique_ptr<PerceptionStage>> all;
  all.push_back(std::make_unique<stage::Kinematics>(s.kinematics, s.calibration));
  all.push_back(std::make_unique<stage::Vision>(s.colourTable, s.visionParams));
  all.push_back(std::make_unique<stage::PublishPerception>(bb.perception));
  all.push_back(std::make_unique<stage::TeamAndGame>(bb.team, bb.game, clock, s.recordedInputs));
  all.push_back(std::make_unique<stage::Localisation>(s.localisation, bb.localisation));
  all.push_back(std::make_unique<stage::TeamReport>(bb.own));
  all.push_back(std::make_unique<stage::Behaviour>(s.behaviour, s.defaultBody, bb.buttons, bb.behaviour, s.tap));
  all.push_back(std::make_unique<stage::Taps>(s.tap));
  std::erase_if(all, [&](const auto& st) { return std::find(s.off.begin(), s.off.end(), st->name()) != s.off.end(); });
  return all;
}
