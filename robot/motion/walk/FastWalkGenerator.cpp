#include "motion/walk/FastWalkGenerator.hpp"

#include <algorithm>
#include <cmath>

#include "motion/walk/WalkMath.hpp"

namespace walk {

namespace J = body::Joints;

namespace {

constexpr double DT = 0.01;  // s, one DCM cycle
constexpr double DEG = PI / 180;
constexpr double HIP_Y_MM = 50;  // sole centre to the robot's centre line

bool nonZero(double f, double l, double t) {
  return std::abs(f) > 0.5 || std::abs(l) > 0.5 || std::abs(t) > 0.005;
}

// Close enough to the standing stance to put the foot down for good: what is left fades out
// while both feet carry the robot (a re-timed step may end a few millimetres short).
bool atRest(const FootPose& p) {
  return std::abs(p.x) < 6 && std::abs(p.y) < 6 && std::abs(p.yaw) < 0.06 && std::abs(p.z) < 2;
}

}  // namespace

FastWalkGenerator::FastWalkGenerator(const FastWalkConfig& config)
    : c_(config), legs_(config.legBendDeg * DEG) {
  reset();
}

void FastWalkGenerator::reset() {
  mode_ = Mode::Blend;
  stopping_ = false;
  step_ = {};
  stepStartT_ = 0;
  lastFilCopY_ = 0;
  filLow_ = filHigh_ = filAcc_ = 0;
  blendT_ = -1;  // blendFrom_ is taken from the first sensor reading
  legs_.forgetLast();
  detector_.reset();
  s_ = {};
}

bool FastWalkGenerator::isActive() const {
  return mode_ == Mode::Blend || mode_ == Mode::Walking;
}

void FastWalkGenerator::targets(const ActionCommand::Body& b, double& f, double& l,
                                double& t) const {
  // Steps 1-2: the request, or nothing when stopping.
  f = stopping_ ? 0 : b.forward;
  l = stopping_ ? 0 : b.left;
  t = stopping_ ? 0 : b.turn;
  if (!std::isfinite(f)) f = 0;
  if (!std::isfinite(t)) t = 0;
  // Step 3: power caps |forward| (a behaviour's speed knob).
  const double power = std::clamp(std::isfinite(b.power) ? b.power : 1.0f, 0.0f, 1.0f);
  l = std::clamp(l, -static_cast<double>(c_.maxLeftMm), static_cast<double>(c_.maxLeftMm));
  t += c_.turnPerLeft * l;  // cancel the turn a sideways step makes
  t = std::clamp(t, -static_cast<double>(c_.maxTurnRad), static_cast<double>(c_.maxTurnRad));
  // Step 4: the turn has precedence. [C] the safe forward while turning falls linearly with
  // |turn|, power/3 (3.8 - 8 |turn|): here as a fraction of the forward limit, 1 at no turn.
  const double turnFrac = std::clamp((3.8 - 8 * std::abs(t)) / 3.8, 0.0, 1.0);
  f = std::clamp(f, -c_.maxBackwardMm * power * turnFrac, c_.maxForwardMm * power * turnFrac);
  // Step 9: an over-ambitious combination is scaled back in proportion.
  const double fl = f >= 0 ? c_.maxForwardMm : c_.maxBackwardMm;
  const double m = std::sqrt((f / fl) * (f / fl) + (l / c_.maxLeftMm) * (l / c_.maxLeftMm) +
                             (t / c_.maxTurnRad) * (t / c_.maxTurnRad));
  if (m > 1) f /= m, l /= m, t /= m;
}

void FastWalkGenerator::beginStep(bool left, bool synced) {
  if (mode_ == Mode::Walking) {
    const double tau = s_.leftPhase ? s_.t : s_.t - c_.cycleS / 2;
    s_.lastStepS = tau;
    ++s_.steps;
    if (synced) ++s_.syncedSteps;
  }
  s_.leftPhase = left;
  s_.t = left ? 0 : c_.cycleS / 2;
  step_.forward = s_.forward;
  step_.left = s_.left;
  step_.turn = s_.turn;
  step_.left0 = s_.stance.left;
  step_.right0 = s_.stance.right;
  step_.rock0 = rock_;
}

void FastWalkGenerator::stance(double tau) {
  const double T = c_.cycleS, half = T / 2;
  const bool L = s_.leftPhase;
  FootPose& sw = L ? s_.stance.left : s_.stance.right;
  FootPose& st = L ? s_.stance.right : s_.stance.left;
  const FootPose& sw0 = L ? step_.left0 : step_.right0;
  const FootPose& st0 = L ? step_.right0 : step_.left0;

  // Step 10: on a turning arc the inner foot travels less than the outer one.
  const double arc = HIP_Y_MM * step_.turn;
  const double fSw = step_.forward + (L ? -arc : arc);
  const double fSt = step_.forward + (L ? arc : -arc);
  const double movStart = (1 - 2 * c_.movFrac) / 4 * T, movDur = c_.movFrac * T;
  const double pMov = parabolicStep((tau - movStart) / movDur);
  const double uStance = std::clamp(tau / half, 0.0, 1.0);  // constant hip velocity (§6.6)

  // Sagittal: the swing foot from behind to in front, the stance foot back.
  sw.x = sw0.x + (fSw / 2 - sw0.x) * pMov;
  st.x = st0.x + (-fSt / 2 - st0.x) * uStance;
  // Coronal and turn: the leading foot opens on its own step, the other closes on the next.
  const bool openLeft = (step_.left > 0) == L && step_.left != 0;
  const double swY = openLeft ? step_.left : 0, stY = openLeft ? -step_.left : 0;
  sw.y = sw0.y + (swY - sw0.y) * pMov;
  st.y = st0.y + (stY - st0.y) * uStance;
  const bool openTurn = (step_.turn > 0) == L && step_.turn != 0;
  // One motor turns both hips (§6.6.1), so the feet yaw symmetrically, on the same profile.
  const double swYaw = openTurn ? step_.turn : 0, stYaw = openTurn ? -step_.turn : 0;
  sw.yaw = sw0.yaw + (swYaw - sw0.yaw) * pMov;
  st.yaw = st0.yaw + (stYaw - st0.yaw) * pMov;

  // The swing foot goes down on the ground as the IMU sees it; once it carries the robot its
  // tilt fades back to the walk's own frame, which rights the torso gently.
  const double in = moveSin(0, 1, tau, 0.05), out = 1 - in;
  sw.groundPitch = sw0.groundPitch * out + c_.placementGain * s_.tiltPitch * in;
  sw.groundRoll = sw0.groundRoll * out + c_.placementRollGain * s_.tiltRoll * in;
  const double fadeOut = 1 - moveSin(0, 1, tau, 0.1);
  st.groundPitch = st0.groundPitch * fadeOut;
  st.groundRoll = st0.groundRoll * fadeOut;

  // Lift: the swing foot rises and lands gently; a foot still in the air when the step was
  // re-timed (it is carrying weight already) comes down within 40 ms.
  const double liftStart = (1 - 2 * c_.liftFrac) / 4 * T, liftDur = c_.liftFrac * T;
  const double land = 1 - moveSin(0, 1, tau, 0.04);
  sw.z = c_.liftMm * rampIn_ * liftShape((tau - liftStart) / liftDur) + sw0.z * land;
  st.z = st0.z * land;

  // Coronal rock: the torso over the stance foot (feet shifted the other way), a sine of the
  // cycle time so that while waiting for the weight to come over (tau > T/2) it keeps moving
  // towards the landed foot; what is left of the last step's sway fades over T/4.
  const double dir = L ? 1 : -1;
  const double shape = dir * c_.rockMm * rampIn_ * std::sin(2 * PI * std::min(tau, T) / T);
  rock_ = shape + step_.rock0 * (1 - moveSin(0, 1, tau, T / 4));
}

void FastWalkGenerator::feedback(const SensorValues& sensors,
                                 const motion_sensors::CentreOfPressure& cop) {
  // §6.8.4 sagittal stabilisation: three filtered signals on the hip pitches.
  const double zmpf = cop.valid ? cop.cop.x - c_.copTargetMm : 0;
  const double acc = detector_.imu().accX;
  filLow_ = (1 - c_.copLowAlpha) * filLow_ + c_.copLowAlpha * c_.copLowGain * zmpf;
  filHigh_ = (1 - c_.copHighAlpha) * filHigh_ + c_.copHighAlpha * c_.copHighGain * zmpf;
  filAcc_ = (1 - c_.accAlpha) * filAcc_ + c_.accAlpha * c_.accGain * acc;
  const double head = c_.headPitchGain * sensors.jointAngles[J::HeadPitch];
  s_.feedback = std::clamp(filLow_ - filHigh_ - filAcc_ + head,
                           -static_cast<double>(c_.maxFeedbackRad),
                           static_cast<double>(c_.maxFeedbackRad));
  s_.accX = acc;
  // The torso's measured tilt relative to what the walk commands (for foot placement).
  const double pitch = sensors.sensors[body::Sensors::InertialAngleY] - s_.stance.torsoPitch;
  const double roll = sensors.sensors[body::Sensors::InertialAngleX];
  s_.tiltPitch += c_.tiltAlpha * (pitch - s_.tiltPitch);
  s_.tiltRoll += c_.tiltAlpha * (roll - s_.tiltRoll);
}

void FastWalkGenerator::odometry(Odometry& odo, const FootPose& before,
                                 const FootPose& after) const {
  // Step 12: the body moves as the stance foot moves back under it, less the slip.
  odo.forward += static_cast<float>(-(after.x - before.x) * c_.forwardSlip(s_.forward));
  odo.left += static_cast<float>(-(after.y - before.y) * c_.slipLeft);
  // The turn that cancels a sideways step's own turn (turnPerLeft) moves the feet but not the
  // robot: it is not odometry.
  odo.turn += static_cast<float>(-(after.yaw - before.yaw) * c_.turnSlip(std::hypot(s_.forward, s_.left)) +
                                 c_.turnPerLeft * (after.y - before.y));
}

JointValues FastWalkGenerator::makeJoints(const ActionCommand::All& request,
                                          const SensorValues& sensors, Odometry& odo) {
  detector_.update(sensors);

  // Step 17: minimal pressure on the feet — lifted (or fallen): stand at low stiffness, and
  // start again from standing once put down.
  if (detector_.pickedUp()) {
    if (mode_ != Mode::PickedUp) {
      mode_ = Mode::PickedUp;
      s_.walking = false;
      s_.stance = {};
      s_.forward = s_.left = s_.turn = 0;
      rock_ = 0;
    }
    s_.pickedUp = true;
    JointValues j = output(sensors);
    j.stiffnesses.fill(c_.pickupStiffness);
    return j;
  }
  if (mode_ == Mode::PickedUp) {
    mode_ = Mode::Blend;
    blendT_ = -1;
    s_.pickedUp = false;
  }

  // Steps 1-5: targets, then the current values move towards them.
  double tf, tl, tt;
  targets(request.body, tf, tl, tt);
  s_.forward = approach(s_.forward, tf, c_.forwardAccel * DT, c_.forwardDecel * DT);
  s_.left = approach(s_.left, tl, c_.leftAccel * DT, c_.leftAccel * DT);
  // Step 4 (§6.8.5): at full stride forward slows before the turn grows — the turn may only be
  // as large as the current forward allows (the inverse of the safe-forward line).
  const double turnRoom =
      std::max(0.0, 3.8 / 8 * (1 - std::abs(s_.forward) / c_.maxForwardMm));
  const double ttAllowed = std::clamp(tt, -turnRoom, turnRoom);
  s_.turn = approach(s_.turn, ttAllowed, c_.turnAccel * DT, c_.turnAccel * DT);

  // Steps 6-7: centre of pressure where the feet are, and the filters.
  motion_sensors::FeetPlacement feet;
  const auto& nl = legs_.nominalSole(kinematics::Side::Left).translation();
  const auto& nr = legs_.nominalSole(kinematics::Side::Right).translation();
  feet.left = {static_cast<float>(nl.x() + s_.stance.left.x),
               static_cast<float>(nl.y() + s_.stance.left.y + rock_)};
  feet.right = {static_cast<float>(nr.x() + s_.stance.right.x),
                static_cast<float>(nr.y() + s_.stance.right.y + rock_)};
  const motion_sensors::CentreOfPressure cop = motion_sensors::centreOfPressure(sensors, feet);
  // The robot frame's origin is midway between the feet (Appendix A.2), so the coronal CoP
  // is taken relative to their midpoint: negative on the right foot, positive on the left.
  const double mid = (feet.left.y + feet.right.y) / 2;
  const double copY = cop.valid ? cop.cop.y - mid : 0;
  s_.copX = cop.valid ? cop.cop.x : 0;
  s_.copY = copY;
  lastFilCopY_ = s_.filCopY;
  s_.filCopY = (1 - c_.copCoronalAlpha) * s_.filCopY + c_.copCoronalAlpha * copY;
  feedback(sensors, cop);

  const FootPose leftBefore = s_.stance.left, rightBefore = s_.stance.right;

  if (mode_ == Mode::Standing && !stopping_ && nonZero(tf, tl, tt)) {
    // Start walking: the first step is taken by the foot that leads sideways or in the turn.
    mode_ = Mode::Walking;
    s_.walking = true;
    rampIn_ = 0;
    const bool leftFirst = tl > 0.5 || (std::abs(tl) <= 0.5 && tt >= 0);
    beginStep(leftFirst, false);
  }

  if (mode_ == Mode::Walking) {
    rampIn_ = std::min(1.0, rampIn_ + DT / (c_.cycleS / 2));  // lift and sway over one step
    // Step 8: the cycle timer.
    s_.t += DT;
    const double T = c_.cycleS;
    double tau = s_.leftPhase ? s_.t : s_.t - T / 2;
    // Step 11 (§6.8.4): the zero crossing of the filtered coronal CoP re-times the cycle.
    // Weight arriving on the right foot starts the left step, and vice versa.
    const bool toRight = lastFilCopY_ > 0 && s_.filCopY <= 0;
    const bool toLeft = lastFilCopY_ < 0 && s_.filCopY >= 0;
    const bool early = tau < c_.minStepFrac * T / 2;
    bool next = false, nextLeft = s_.leftPhase, synced = false;
    if (s_.leftPhase && toLeft && !early) next = true, nextLeft = false, synced = true;
    else if (!s_.leftPhase && toRight && !early) next = true, nextLeft = true, synced = true;
    else if (tau > T) next = true;  // no crossing for a whole cycle: the same foot again
    if (next) {
      // Step 13: stopped once stopping (or asked for nothing), at zero, feet together.
      const bool quiet = stopping_ || !nonZero(tf, tl, tt);
      if (quiet && !nonZero(s_.forward, s_.left, s_.turn) && atRest(s_.stance.left) &&
          atRest(s_.stance.right)) {
        mode_ = Mode::Standing;
        s_.walking = false;
        ++s_.steps;
        restStart_ = s_.stance;
        restRock_ = rock_;
        restT_ = 0;
      } else {
        beginStep(nextLeft, synced);  // step 14: from where the feet are
        tau = 0;
      }
    }
    if (mode_ == Mode::Walking) stance(tau);
  }
  if (mode_ == Mode::Standing) {
    // Whatever small offset was left when the walk stopped fades out; no foot is lifted.
    restT_ += DT;
    const double k = 1 - moveSin(0, 1, restT_, 0.2);
    auto fade = [k](const FootPose& p) {
      FootPose q;
      q.x = p.x * k, q.y = p.y * k, q.yaw = p.yaw * k, q.z = p.z * k;
      q.groundPitch = p.groundPitch * k, q.groundRoll = p.groundRoll * k;
      return q;
    };
    s_.stance.left = fade(restStart_.left);
    s_.stance.right = fade(restStart_.right);
    rock_ = restRock_ * k;
    s_.forward = s_.left = s_.turn = 0;
    if (stopping_) stopping_ = false;  // stopped: a later request may start the walk again
  }
  s_.stance.torsoPitch = (c_.torsoLeanDeg * DEG + c_.leanPerForward * s_.forward);
  s_.liftL = s_.stance.left.z;
  s_.liftR = s_.stance.right.z;

  if (mode_ == Mode::Walking || mode_ == Mode::Standing) {
    // The foot that carries the robot now (after a switch, the one that just landed).
    if (s_.leftPhase) odometry(odo, rightBefore, s_.stance.right);
    else odometry(odo, leftBefore, s_.stance.left);
  }
  return output(sensors);
}

JointValues FastWalkGenerator::output(const SensorValues& sensors) {
  JointValues j;
  // Leg angles from the stance (step 16), with the sway and the sagittal feedback.
  Stance ik = s_.stance;
  ik.left.y += rock_;
  ik.right.y += rock_;
  std::array<float, J::NUM> a = sensors.jointAngles;
  legs_.solveOrHoldLast(ik, a);  // out of reach: hold the last reachable stance
  a[J::LHipPitch] += static_cast<float>(s_.feedback);
  a[J::RHipPitch] += static_cast<float>(s_.feedback);
  // Arms hang a little out from the hips and swing against the opposite leg.
  const double swing = c_.armSwing;
  a[J::LShoulderPitch] = static_cast<float>(90 * DEG - swing * s_.stance.right.x);
  a[J::RShoulderPitch] = static_cast<float>(90 * DEG - swing * s_.stance.left.x);
  a[J::LShoulderRoll] = static_cast<float>(8 * DEG);
  a[J::RShoulderRoll] = static_cast<float>(-8 * DEG);
  a[J::LElbowYaw] = a[J::RElbowYaw] = 0;
  a[J::LElbowRoll] = static_cast<float>(-0.5 * DEG);
  a[J::RElbowRoll] = static_cast<float>(0.5 * DEG);

  if (mode_ == Mode::Blend) {
    // From wherever the joints were (usually STAND) into the walk's stance.
    if (blendT_ < 0) {
      blendFrom_ = sensors.jointAngles;
      blendT_ = 0;
    }
    blendT_ += DT;
    const double e = moveSin(0, 1, blendT_, c_.blendS);
    for (std::size_t i = 0; i < J::NUM; ++i)
      if (i != J::HeadYaw && i != J::HeadPitch)
        a[i] = static_cast<float>(blendFrom_[i] + (a[i] - blendFrom_[i]) * e);
    if (blendT_ >= c_.blendS) {
      mode_ = Mode::Standing;
      restStart_ = {};
      restRock_ = 0;
      restT_ = 1;
    }
  }
  j.angles = a;
  setWalkStiffness(j, c_.armStiffness, c_.legStiffness);
  return j;
}

}  // namespace walk
