#include "motion/walk/SlowWalkGenerator.hpp"

#include <algorithm>
#include <cmath>

#include "motion/walk/WalkMath.hpp"
#include "perception/kinematics/ForwardKinematics.hpp"

namespace walk {

namespace J = body::Joints;
using kinematics::Side;

namespace {

constexpr double DT = 0.01;  // s, one DCM cycle (§6.7: base-level transitions every 0.01 s)
constexpr double DEG = PI / 180;
constexpr double MAX_SHIFT_MM = 100;  // the CoM shift's bound (a foot is 160 x 88 mm)

bool nonZero(double f, double l, double t) {
  return std::abs(f) > 0.5 || std::abs(l) > 0.5 || std::abs(t) > 0.005;
}

// The arms as the kicks hold them: hanging, a little out from the hips.
void arms(std::array<float, J::NUM>& a) {
  a[J::LShoulderPitch] = a[J::RShoulderPitch] = static_cast<float>(90 * DEG);
  a[J::LShoulderRoll] = static_cast<float>(10 * DEG);
  a[J::RShoulderRoll] = static_cast<float>(-10 * DEG);
  a[J::LElbowYaw] = a[J::RElbowYaw] = 0;
  a[J::LElbowRoll] = static_cast<float>(-5 * DEG);
  a[J::RElbowRoll] = static_cast<float>(5 * DEG);
}

}  // namespace

SlowWalkGenerator::SlowWalkGenerator(const SlowWalkConfig& config, double legBendDeg,
                                     const KickConfig& kick)
    : c_(config), kc_(kick), legs_(legBendDeg * DEG), kick_(kick) {
  reset();
}

void SlowWalkGenerator::reset() {
  phase_ = Phase::Blend;
  stopping_ = false;
  kickArmed_ = true;
  pending_ = false;
  t_ = -1;  // blendFrom_ is taken from the first sensor reading
  stance_ = last_ = {};
  yaw_ = lastYaw_ = 0;
  step_ = {};
  shift_ = shiftFrom_ = shiftTarget_ = Eigen::Vector2d::Zero();
  legs_.forgetLast();
  kick_.reset();
  back_ = BackStage::None;
  crouch_ = lastCrouch_ = 0;
}

double SlowWalkGenerator::phaseLength(Phase p) const {
  switch (p) {
    case Phase::Rock: return c_.rockS;
    case Phase::Lift: return c_.liftS;
    case Phase::Move: return c_.moveS;
    // The kicking foot comes down slowly: put down fast, it lands hard beside a support foot
    // whose hip roll is at its limit, and the robot rolls off that foot's outer edge.
    case Phase::Lower: return back_ == BackStage::Done ? kc_.backLowerS : c_.lowerS;
    case Phase::Centre: return c_.rockS / 2;
    case Phase::Blend: return c_.blendS;
    case Phase::Stand: case Phase::Kick: return 0;
    case Phase::KickLift: case Phase::KickDown: case Phase::KickReplace: return kc_.backLiftS;
    case Phase::KickOver: return 2 * kc_.backLiftS;
    case Phase::KickSwing: return backPeriod_;
  }
  return 0;
}

void SlowWalkGenerator::targets(const ActionCommand::Body& b, double& f, double& l, double& t) const {
  // §6.7 step 1: scale back ambitious requests; a kick request (power > 0.01 on SLOW) walks
  // nowhere: the walk comes to a stop first.
  const bool kick = b.actionType == ActionCommand::Body::SLOW && b.power > 0.01f;
  f = stopping_ || kick ? 0 : b.forward;
  l = stopping_ || kick ? 0 : b.left;
  t = stopping_ || kick || !std::isfinite(b.turn) ? 0 : b.turn;
  f = std::clamp(f, -static_cast<double>(c_.maxBackwardMm), static_cast<double>(c_.maxForwardMm));
  l = std::clamp(l, -static_cast<double>(c_.maxLeftMm), static_cast<double>(c_.maxLeftMm));
  t = std::clamp(t, -static_cast<double>(c_.maxTurnRad), static_cast<double>(c_.maxTurnRad));
  const double fl = f >= 0 ? c_.maxForwardMm : c_.maxBackwardMm;
  const double m = std::sqrt((f / fl) * (f / fl) + (l / c_.maxLeftMm) * (l / c_.maxLeftMm) +
                             (t / c_.maxTurnRad) * (t / c_.maxTurnRad));
  if (m > 1) f /= m, l /= m, t /= m;
}

bool SlowWalkGenerator::feetTogether() const {
  auto near = [](const FootPose& p) { return std::abs(p.x) < 3 && std::abs(p.y) < 3 && std::abs(p.z) < 1; };
  return near(stance_.left) && near(stance_.right) && std::abs(yaw_) < 0.02;
}

void SlowWalkGenerator::beginPhase(Phase p) {
  phase_ = p;
  t_ = 0;
  last_ = stance_;
  lastYaw_ = yaw_;
  lastCrouch_ = crouch_;
  shiftFrom_ = shift_;
}

void SlowWalkGenerator::place(double t) {
  FootPose& sup = supportLeft_ ? stance_.left : stance_.right;
  FootPose& sw = supportLeft_ ? stance_.right : stance_.left;
  const FootPose& sup0 = supportLeft_ ? last_.left : last_.right;
  const FootPose& sw0 = supportLeft_ ? last_.right : last_.left;
  const double L = phaseLength(phase_);
  const double e = moveSin(0, 1, t, L);
  switch (phase_) {
    case Phase::Rock:
      // §6.7 oRockRL: the hips travel over the support foot, whose offsets go to 0; the other
      // foot, on the ground too, moves with it (forwardR -> -lastForwardL).
      sup.x = moveSin(sup0.x, 0, t, L);
      sup.y = moveSin(sup0.y, 0, t, L);
      sw.x = moveSin(sw0.x, sw0.x - sup0.x, t, L);
      sw.y = moveSin(sw0.y, sw0.y - sup0.y, t, L);
      shift_ = shiftFrom_ * (1 - e) + shiftTarget_ * e;
      break;
    case Phase::Lift:
      sw.z = moveSin(0, step_.lift, t, L);
      shift_ = shiftTarget_;
      break;
    case Phase::Move: {
      // Appendix A.3: the swing foot's new place; the foot leading sideways or in the turn
      // opens the feet, the other closes them.
      const bool swingLeft = !supportLeft_;
      const bool leadsLeft = step_.left != 0 && (step_.left > 0) == swingLeft;
      const bool leadsTurn = step_.turn != 0 && (step_.turn > 0) == swingLeft;
      sw.x = moveSin(sw0.x, step_.forward, t, L);
      sw.y = moveSin(sw0.y, leadsLeft ? step_.left : 0, t, L);
      yaw_ = moveSin(lastYaw_, leadsTurn ? std::abs(step_.turn) : 0, t, L);
      shift_ = shiftTarget_;
      break;
    }
    case Phase::Lower:
      sw.z = moveSin(step_.lift, 0, t, L);
      shift_ = shiftTarget_;
      break;
    case Phase::Centre: {
      // Both feet carry the robot again; what is left of the offsets fades out with the shift.
      auto fade = [&](const FootPose& p0, FootPose& p) {
        p.x = p0.x * (1 - e), p.y = p0.y * (1 - e), p.z = p0.z * (1 - e);
      };
      fade(last_.left, stance_.left);
      fade(last_.right, stance_.right);
      yaw_ = lastYaw_ * (1 - e);
      shift_ = shiftFrom_ * (1 - e);
      crouch_ = lastCrouch_ * (1 - e);
      break;
    }
    // §6.10.2 the backward kick's routine, in place of the kicking foot's Lift/Move/Lower.
    case Phase::KickLift:  // the support leg stretches so the foot clears the ball
      sw.z = moveSin(0, kc_.backOverMm, t, L);
      sw.x = moveSin(sw0.x, sw0.x - 20, t, L);  // and back: the toe was 12 mm behind the ball
      crouch_ = moveSin(0, -kc_.backRiseMm, t, L);
      shift_ = shiftTarget_;
      break;
    case Phase::KickOver:
      sw.x = moveSin(sw0.x, kc_.backFrontMm, t, L);
      // The leg held out in front sags on its servos: higher the further forward it is.
      sw.z = kc_.backOverMm + kc_.backSagPerMm * std::max(0.0, sw.x);
      shift_ = shiftTarget_;
      break;
    case Phase::KickDown:  // and crouch: over the ball the hips had to be high, now reach
      sw.z = moveSin(kc_.backOverMm + kc_.backSagPerMm * kc_.backFrontMm, kc_.backKickZMm, t, L);
      crouch_ = moveSin(-kc_.backRiseMm, kc_.backCrouchMm, t, L);
      sw.y = moveSin(sw0.y, supportLeft_ ? backInward_ : -backInward_, t, L);
      shift_ = shiftTarget_;
      break;
    case Phase::KickSwing:  // the heel meets the ball on the way back (Eq 6.12's cosine)
      sw.x = moveSin(kc_.backFrontMm, kc_.backFrontMm - kc_.backSwingMm, t, L);
      // Past the ball, up off the carpet: a heel still low behind would catch the ground.
      sw.z = kc_.backKickZMm + (step_.lift - kc_.backKickZMm) * std::max(0.0, 2 * e - 1);
      shift_ = shiftTarget_;
      break;
    case Phase::KickReplace:  // and up out of the crouch, which leaves the hip roll no room
      sw.x = moveSin(sw0.x, 0, t, L);
      sw.y = moveSin(sw0.y, 0, t, L);
      crouch_ = moveSin(lastCrouch_, 0, t, L);

      shift_ = shiftTarget_;
      break;
    case Phase::Blend: case Phase::Stand: case Phase::Kick: break;
  }
}

Stance SlowWalkGenerator::shifted(const Stance& st, const Eigen::Vector2d& shift) const {
  Stance ik = st;
  ik.left.x += shift.x(), ik.right.x += shift.x();
  ik.left.y += shift.y(), ik.right.y += shift.y();
  ik.left.z += crouch_, ik.right.z += crouch_;
  // One motor yaws both hips (§6.6.1): the feet open symmetrically.
  ik.left.yaw = yaw_;
  ik.right.yaw = -yaw_;
  return ik;
}

void SlowWalkGenerator::solve(const Eigen::Vector2d& shift, const SensorValues& sensors,
                              kinematics::JointAngles& a) {
  a = sensors.jointAngles;
  legs_.solveOrHoldLast(shifted(stance_, shift), a);
  arms(a);
}

Eigen::Vector2d SlowWalkGenerator::comShift(bool supportLeft, const Stance& st, const SensorValues& sensors) {
  // §6.6: "maintains balance by keeping the center-of-mass over the support polygon of the
  // stance foot". The shift moves the soles under the CoM: moving both feet by d moves the
  // CoM relative to them by about -d (less the legs' own share), so a fixed-point step of the
  // error converges in a few iterations; two per tick, each starting from the last answer.
  Eigen::Vector2d s = shiftTarget_;
  const Side side = supportLeft ? Side::Left : Side::Right;
  const double spread = std::abs(st.left.y - st.right.y);
  const double inward = back_ != BackStage::None ? kc_.backComInwardMm
                                                : c_.comInwardMm + c_.comInwardPerSpread * spread;
  // The kicking leg reaches furthest when the hips are over the support foot's toes: the CoM
  // moves forward while the foot passes over the ball and back while it is replaced.
  double forward = c_.comForwardMm;
  if (phase_ == Phase::KickOver)
    forward = moveSin(c_.comForwardMm, kc_.backComForwardMm, t_, phaseLength(phase_));
  else if (phase_ == Phase::KickDown || phase_ == Phase::KickSwing)
    forward = kc_.backComForwardMm;
  else if (phase_ == Phase::KickReplace)
    forward = moveSin(kc_.backComForwardMm, c_.comForwardMm, t_, phaseLength(phase_));
  for (int i = 0; i < 2; ++i) {
    kinematics::JointAngles a = sensors.jointAngles;
    const Stance ik = shifted(st, s);
    // Out of reach: keep the last answer (a held solution would not show the shift's effect).
    if (!legs_.solve(ik, a)) break;
    arms(a);
    const kinematics::BodyPose pose = kinematics::forwardKinematics(a);
    const Eigen::Vector3d com = kinematics::centreOfMass(pose);
    const Eigen::Isometry3d& sole = pose.soleOf(side);
    const Eigen::Vector3d want =
        sole * Eigen::Vector3d(forward, supportLeft ? -inward : inward, 0);
    const Eigen::Vector3d local = sole.inverse() * com;
    comInSole_ = local.head<2>();
    s += (com - want).head<2>();
    // On one foot in the backward kick the support hip roll is near its limit: beyond it the
    // shift only twists the legs (the ankle roll away from the hip's), so it stops there.
    const double maxY =
        back_ != BackStage::None && phase_ >= Phase::KickLift ? kc_.backMaxShiftMm : MAX_SHIFT_MM;
    s = s.cwiseMax(Eigen::Vector2d(-MAX_SHIFT_MM, -maxY)).cwiseMin(Eigen::Vector2d(MAX_SHIFT_MM, maxY));
  }
  return s;
}

// §6.10 level 1: the forward kick runs until it is done, then the robot stands.
JointValues SlowWalkGenerator::continueKick(const ActionCommand::All& request, const SensorValues& sensors,
                                            Odometry& odo) {
  JointValues j = kick_.makeJoints(request, sensors, odo);
  if (!kick_.isActive()) {
    phase_ = Phase::Stand;
    kickArmed_ = false;  // one kick per request
    stance_ = {};
    yaw_ = 0;
    shift_ = shiftTarget_ = Eigen::Vector2d::Zero();
  }
  return j;
}

// Standing: a kick request starts a kick (true: the forward one, which the caller runs now),
// a walk request starts the first step's rock.
bool SlowWalkGenerator::leaveStand(const ActionCommand::Body& b, bool slow, bool quiet, double tl, double tt) {
  if (stopping_) stopping_ = false;  // stopped: a later request may start again
  if (slow && b.power > 0.01f && kickArmed_) {
    // §6.10 level 1: a kick, from standing with the feet together.
    const double turn = std::isfinite(b.turn) ? b.turn : 0;
    if (std::abs(turn) < 3 * PI / 4) {
      phase_ = Phase::Kick;
      kick_.reset();
      return true;  // the caller runs its first tick
    }
    // Backward (§6.10.2): the kicking foot is the one on the ball's side; the other steps
    // forward until the ball is beside it.
    back_ = BackStage::Step;
    const bool kickLeft = b.left >= 0;
    supportLeft_ = kickLeft;  // the weight onto the kicking foot for the step
    backStep_ = std::clamp(static_cast<double>(b.forward) - kc_.backBallMm, 40.0,
                           static_cast<double>(kc_.backStepMaxMm));
    // The kicking foot lines up on the ball's line: inwards of its own place by as much as
    // the ball is (its nominal place is half the feet's 100 mm spacing out), within the room
    // the other foot leaves.
    const double ballLeft = std::abs(static_cast<double>(b.left));
    backInward_ = std::clamp(ballLeft < 1 ? 0.0 : 50.0 - ballLeft, -20.0,
                             static_cast<double>(kc_.backInwardMaxMm));
    // Power maps to the sweep's period with a floor: shorter sweeps spin the robot on its
    // support foot and topple it (§6.10.1 kickPeriod, the backward kick's own figures).
    const double power = std::clamp(b.power, 0.01f, 1.0f);
    backPeriod_ = std::max(static_cast<double>(kc_.backPeriodMin),
                           kc_.backPeriodBase - kc_.backPeriodPerPower * power);
    beginPhase(Phase::Rock);
  }
  if (!quiet) {
    // The first swing is the foot that leads sideways or in the turn (the left one for
    // straight walking), so the weight goes onto the other foot first.
    const bool swingLeft = tl > 0.5 || (std::abs(tl) <= 0.5 && tt >= -0.005);
    supportLeft_ = !swingLeft;
    beginPhase(Phase::Rock);
  }
  return false;
}

// One 10 ms tick of the current phase; at its end, the next phase (§6.7 step 2, §6.10.2).
void SlowWalkGenerator::advancePhase(double tf, double tl, double tt, bool quiet) {
  t_ += DT;
  if (phase_ != Phase::Blend) place(t_);
  if (t_ >= phaseLength(phase_) - 1e-9) {
    switch (phase_) {
      case Phase::Blend: phase_ = Phase::Stand; break;
      case Phase::Rock:
        if (back_ == BackStage::Step) {
          step_ = {backStep_, 0, 0, kc_.liftMm};
          beginPhase(Phase::Lift);
        } else if (back_ == BackStage::Kick) {
          step_ = {0, 0, 0, kc_.liftMm};
          beginPhase(Phase::KickLift);
        } else if (quiet && feetTogether()) {
          beginPhase(Phase::Centre);
        } else {
          // §6.7 step 2: the lift drops with left and turn; the step is fixed now.
          step_.forward = tf, step_.left = tl, step_.turn = tt;
          step_.lift = c_.liftMm * std::max(0.2, 1 - c_.liftDropLeft * std::abs(tl) / c_.maxLeftMm -
                                                     c_.liftDropTurn * std::abs(tt) / c_.maxTurnRad);
          beginPhase(Phase::Lift);
        }
        break;
      case Phase::Lift: beginPhase(Phase::Move); break;
      case Phase::Move: beginPhase(Phase::Lower); break;
      case Phase::Lower:
        ++steps_;
        if (back_ == BackStage::Step) {
          back_ = BackStage::Kick;  // the support foot is next to the ball: onto it
          supportLeft_ = !supportLeft_;
          beginPhase(Phase::Rock);
        } else if (back_ == BackStage::Done) {
          back_ = BackStage::None;
          ++backKicks_;
          kickArmed_ = false;  // one kick per request
          beginPhase(Phase::Centre);
        } else if (quiet && feetTogether()) {
          beginPhase(Phase::Centre);
        } else {
          supportLeft_ = !supportLeft_;  // the foot just put down takes the weight
          beginPhase(Phase::Rock);
        }
        break;
      case Phase::Centre:
        phase_ = Phase::Stand;
        stance_ = {};
        yaw_ = 0;
        crouch_ = 0;
        shift_ = shiftTarget_ = Eigen::Vector2d::Zero();
        break;
      case Phase::KickLift: beginPhase(Phase::KickOver); break;
      case Phase::KickOver: beginPhase(Phase::KickDown); break;
      case Phase::KickDown: beginPhase(Phase::KickSwing); break;
      case Phase::KickSwing: beginPhase(Phase::KickReplace); break;
      case Phase::KickReplace:
        back_ = BackStage::Done;
        beginPhase(Phase::Lower);
        break;
      case Phase::Stand: case Phase::Kick: break;
    }
  }
}

// The CoM shift the feet move towards this tick.
void SlowWalkGenerator::aimComShift(const SensorValues& sensors) {
  // The CoM over the foot that carries (or is about to carry) the robot.
  // During the rock, over the foot as it will be at the rock's end: the rock's own move of the
  // feet (the support foot's offsets to 0) carries the hips most of the way.
  if (phase_ == Phase::Rock) {
    Stance end = stance_;
    FootPose& sup = supportLeft_ ? end.left : end.right;
    FootPose& sw = supportLeft_ ? end.right : end.left;
    const FootPose& sup0 = supportLeft_ ? last_.left : last_.right;
    const FootPose& sw0 = supportLeft_ ? last_.right : last_.left;
    sup.x = 0, sup.y = 0;
    sw.x = sw0.x - sup0.x, sw.y = sw0.y - sup0.y;
    shiftTarget_ = comShift(supportLeft_, end, sensors);
  } else if (phase_ != Phase::Blend && phase_ != Phase::Stand && phase_ != Phase::Centre) {
    shiftTarget_ = comShift(supportLeft_, stance_, sensors);
  }
}

// §6.7 step 3: odometry from the support foot's move under the hips (the CoM shift swings
// back and forth and is left out); the hips yaw over it as the feet open and close.
void SlowWalkGenerator::addOdometry(Odometry& odo, const FootPose& supBefore, double yawBefore,
                                    bool supLeftBefore) const {
  const FootPose& supAfter = supLeftBefore ? stance_.left : stance_.right;
  odo.forward += static_cast<float>(-(supAfter.x - supBefore.x) * c_.slipForward);
  odo.left += static_cast<float>(-(supAfter.y - supBefore.y) * c_.slipLeft);
  odo.turn += static_cast<float>((supLeftBefore ? -1 : 1) * (yaw_ - yawBefore) * c_.slipTurn);
}

// §6.7 steps 5-6: the joints from the stance.
JointValues SlowWalkGenerator::jointsFromStance(const SensorValues& sensors) {
  kinematics::JointAngles a;
  solve(shift_, sensors, a);
  if (back_ == BackStage::Kick || back_ == BackStage::Done) {
    // §6.10.1: the arms counter-balance the kicking leg, the opposite one swinging with it (a
    // heel sweep otherwise spins the robot on its support foot).
    const bool kickLeft = !supportLeft_;
    const double counter = kc_.armCounter * (kickLeft ? stance_.left.x : stance_.right.x);
    a[J::LShoulderPitch] = static_cast<float>(90 * DEG + (kickLeft ? counter : -counter));
    a[J::RShoulderPitch] = static_cast<float>(90 * DEG + (kickLeft ? -counter : counter));
  }
  if (phase_ == Phase::Blend) {
    const double e = moveSin(0, 1, t_, c_.blendS);
    for (std::size_t i = 0; i < J::NUM; ++i)
      if (i != J::HeadYaw && i != J::HeadPitch)
        a[i] = static_cast<float>(blendFrom_[i] + (a[i] - blendFrom_[i]) * e);
  }
  JointValues j;
  j.angles = a;
  setWalkStiffness(j, c_.armStiffness, c_.legStiffness);
  return j;
}

JointValues SlowWalkGenerator::makeJoints(const ActionCommand::All& request, const SensorValues& sensors,
                                          Odometry& odo) {
  const ActionCommand::Body& b = request.body;
  const bool slow = b.actionType == ActionCommand::Body::SLOW;
  if (slow && b.power <= 0.01f) kickArmed_ = true;
  if (phase_ == Phase::Kick) return continueKick(request, sensors, odo);

  double tf, tl, tt;
  targets(b, tf, tl, tt);
  const bool quiet = !nonZero(tf, tl, tt);

  const FootPose supBefore = supportLeft_ ? stance_.left : stance_.right;
  const double yawBefore = yaw_;
  const bool supLeftBefore = supportLeft_;

  if (phase_ == Phase::Blend && t_ < 0) {
    blendFrom_ = sensors.jointAngles;
    t_ = 0;
  }
  if (phase_ == Phase::Stand && leaveStand(b, slow, quiet, tl, tt)) return kick_.makeJoints(request, sensors, odo);
  if (phase_ != Phase::Stand) advancePhase(tf, tl, tt, quiet);
  aimComShift(sensors);

  pending_ = !stopping_ && ((slow && b.power > 0.01f && kickArmed_) || !quiet);
  addOdometry(odo, supBefore, yawBefore, supLeftBefore);
  return jointsFromStance(sensors);
}

}  // namespace walk
