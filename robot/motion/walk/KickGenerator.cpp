#include "motion/walk/KickGenerator.hpp"

#include <algorithm>
#include <cmath>

#include "motion/walk/WalkMath.hpp"

namespace walk {

namespace J = body::Joints;

namespace {
constexpr double DT = 0.01;
constexpr double DEG = PI / 180;
}  // namespace

KickGenerator::KickGenerator(const KickConfig& config) : c_(config), legs_(config.legBendDeg * DEG) {
  reset();
}

void KickGenerator::reset() {
  phase_ = Phase::Start;
  t_ = 0;
  blend_ = 0;
  stance_ = {};
  rock_ = 0;
  legs_.forgetLast();
}

std::array<double, 2> KickGenerator::ballSpot(Kind k) {
  switch (k) {
    case Kind::ForwardRight: return {135, -60};  // §6.10.1
    case Kind::ForwardLeft: return {135, 60};
    case Kind::SideLeft: return {40, 130};  // beside the left foot's outer edge
    case Kind::SideRight: return {40, -130};
  }
  return {0, 0};
}

double KickGenerator::phaseLength(Phase p) const {
  switch (p) {
    case Phase::Start: return 0;
    case Phase::Rock: case Phase::Unrock: return c_.rockS;
    case Phase::Lift: case Phase::Lower: return c_.liftS;
    case Phase::Draw: case Phase::Replace: return c_.drawS;
    case Phase::Kick: return period_;
    case Phase::Done: return 0;
  }
  return 0;
}

void KickGenerator::place(double t) {
  const bool leftKicks = kind_ == Kind::ForwardLeft || kind_ == Kind::SideLeft;
  const bool side = kind_ == Kind::SideLeft || kind_ == Kind::SideRight;
  const double out = leftKicks ? 1 : -1;  // +y for the left foot
  FootPose& kick = leftKicks ? stance_.left : stance_.right;
  const double L = phaseLength(phase_);
  // The feet shift away from the support foot so the torso comes over it (§6.10: SlowWalk's
  // RockRL puts all the weight on the left foot before the right one lifts).
  const double rockFull = out * c_.rockMm;
  const double draw = side ? out * c_.sideFromMm : c_.forwardFromMm;
  const double far = side ? out * (c_.sideFromMm + c_.sideSwingMm) : c_.forwardFromMm + c_.forwardSwingMm;
  double& swing = side ? kick.y : kick.x;
  switch (phase_) {
    case Phase::Rock:
      rock_ = moveSin(0, rockFull, t, L);
      break;
    case Phase::Lift: kick.z = moveSin(0, c_.liftMm, t, L); break;
    case Phase::Draw: swing = moveSin(0, draw, t, L); break;
    case Phase::Kick: swing = moveSin(draw, far, t, L); break;  // Eq 6.12
    case Phase::Replace: swing = moveSin(far, 0, t, L); break;
    case Phase::Lower: kick.z = moveSin(c_.liftMm, 0, t, L); break;
    case Phase::Unrock:
      rock_ = moveSin(rockFull, 0, t, L);
      break;
    case Phase::Start: case Phase::Done: break;
  }
}

JointValues KickGenerator::makeJoints(const ActionCommand::All& request, const SensorValues& sensors,
                                      Odometry&) {
  if (phase_ == Phase::Start) {
    const ActionCommand::Body& b = request.body;
    const double turn = std::isfinite(b.turn) ? b.turn : 0;
    if (turn >= PI / 4) kind_ = Kind::SideLeft;
    else if (turn <= -PI / 4) kind_ = Kind::SideRight;
    else kind_ = b.left >= 0 ? Kind::ForwardLeft : Kind::ForwardRight;
    const double power = std::clamp(std::isfinite(b.power) ? b.power : 1.0f, 0.01f, 1.0f);
    period_ = c_.periodBase - c_.periodPerPower * power;
    from_ = sensors.jointAngles;
    blend_ = 0;
    phase_ = Phase::Rock;
    t_ = 0;
  }
  if (phase_ != Phase::Done) {
    t_ += DT;
    place(t_);
    if (t_ >= phaseLength(phase_) - 1e-9) {
      if (phase_ == Phase::Kick) ++kicks_;
      phase_ = static_cast<Phase>(static_cast<int>(phase_) + 1);
      t_ = 0;
    }
  }

  Stance ik = stance_;
  ik.torsoPitch = c_.torsoLeanDeg * DEG;
  ik.left.y += rock_;
  ik.right.y += rock_;
  std::array<float, J::NUM> a = sensors.jointAngles;
  legs_.solveOrHoldLast(ik, a);
  const bool leftKicks = kind_ == Kind::ForwardLeft || kind_ == Kind::SideLeft;
  const FootPose& kick = leftKicks ? stance_.left : stance_.right;
  // Arms: the one opposite the kicking leg swings forward with it, the other back (§6.10.1).
  const double counter = c_.armCounter * kick.x;
  a[J::LShoulderPitch] = static_cast<float>(90 * DEG + (leftKicks ? counter : -counter));
  a[J::RShoulderPitch] = static_cast<float>(90 * DEG + (leftKicks ? -counter : counter));
  a[J::LShoulderRoll] = static_cast<float>(10 * DEG + (leftKicks ? 0 : std::abs(rock_) * 0.2 * DEG));
  a[J::RShoulderRoll] = static_cast<float>(-10 * DEG - (leftKicks ? std::abs(rock_) * 0.2 * DEG : 0));
  a[J::LElbowYaw] = a[J::RElbowYaw] = 0;
  a[J::LElbowRoll] = static_cast<float>(-5 * DEG);
  a[J::RElbowRoll] = static_cast<float>(5 * DEG);
  a[J::HeadYaw] = sensors.jointAngles[J::HeadYaw];
  a[J::HeadPitch] = sensors.jointAngles[J::HeadPitch];

  // From wherever the joints were into the kick over the first 0.3 s of the rock.
  blend_ = std::min(1.0, blend_ + DT / 0.3);
  const double e = moveSin(0, 1, blend_, 1);
  for (std::size_t i = 0; i < J::NUM; ++i)
    if (i != J::HeadYaw && i != J::HeadPitch)
      a[i] = static_cast<float>(from_[i] + (a[i] - from_[i]) * e);
  JointValues j;
  j.angles = a;
  j.stiffnesses.fill(1.0f);
  j.stiffnesses[J::HeadYaw] = j.stiffnesses[J::HeadPitch] = 0.6f;
  return j;
}

}  // namespace walk
