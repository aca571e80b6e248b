// SlowWalk (§6.7): a slow, statically balanced, open-loop omni-directional walk. Statically
// balanced: the centre of mass stays over the support foot (or between both feet) at every
// tick, so the gait would hold if slowed to any speed; open-loop: no sensor enters the gait.
//
// The abstract walk phases (Fig 6.7), each a temporally extended action made of moveSin moves
// (Fig 6.9) that start where the last one ended (the report's last* variables):
//   Rock   (double support, rockS) the weight onto the support foot: the hips come over it,
//          which takes the feet's forward/left/turn offsets with them (§6.7 oRockRL: the
//          support foot's forward -> 0, the other's -> -lastForward of the support foot), and
//          the coronal/sagittal shift puts the CoM over the support foot;
//   Lift, Move, Lower (single support, liftS + moveS + lowerS) the other foot rises, moves
//          omni-directionally to its new place (Appendix A.3) and is replaced;
// then the same mirrored. A half cycle is a step: the robot travels `forward` (the swing foot
// goes from -forward to +forward under the hips); a sideways or turning step opens the feet
// with the leading foot and closes them with the other, as FastWalk's.
//
// "CoM over the support foot": the shift of the hips over the foot is not a tuned rock
// amplitude; every tick the commanded joints go through the forward kinematics and the mass
// model (perception/kinematics, centreOfMass) and the shift is corrected until the CoM
// projects onto comForwardMm/comInwardMm in the support sole's frame. During the rock it is
// blended from where it was to that target; on one foot it keeps tracking it as the swing
// leg moves.
//
// Each 10 ms (§6.7 steps 1-6): clamp the request; reduce the lift with left and turn; odometry
// from the support foot's move; the stance for the phase; leg IK (LegStance); the joints.
//
// Kicks (§6.10): on a SLOW request with power > 0.01 (the report's SlowWalk interface; power
// 0 walks) SlowWalk comes to a stop with the feet together, then runs the kick routine of
// KickGenerator (levels 2-4 of Fig 6.22: rock onto the support foot, the kick's foot moves,
// rock back) with the request read as Appendix A.4's ball position, direction and power; one
// kick per request (power must drop to 0 before the next). Through WALK (motion.walk = Slow)
// SlowWalk only walks: WALK's power is a walk's speed knob (§6.8.1 step 3), never a kick.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "motion/generator/Generator.hpp"
#include "motion/walk/KickGenerator.hpp"
#include "motion/walk/LegStance.hpp"
#include "motion/walk/SlowWalkConfig.hpp"

namespace walk {

class SlowWalkGenerator : public Generator {
 public:
  enum class Phase { Blend, Stand, Rock, Lift, Move, Lower, Centre, Kick };

  explicit SlowWalkGenerator(const SlowWalkConfig& config = {}, double legBendDeg = 30,
                             const KickConfig& kick = {});
  JointValues makeJoints(const ActionCommand::All& request, const SensorValues& sensors,
                         Odometry& odometry) override;
  bool isActive() const override { return phase_ != Phase::Stand; }
  void stop() override { stopping_ = true; }
  void reset() override;

  Phase phase() const { return phase_; }
  bool supportLeft() const { return supportLeft_; }
  std::uint64_t steps() const { return steps_; }  // swing feet put down
  std::uint64_t kicks() const { return kick_.kicks(); }
  const Stance& stance() const { return stance_; }
  // The CoM the commanded joints give, in the support sole's frame (mm; both feet: the left).
  const Eigen::Vector2d& comInSupport() const { return comInSole_; }
  const LegStance& legs() const { return legs_; }
  const SlowWalkConfig& config() const { return c_; }

 private:
  struct Step {  // what a step does, fixed as its swing begins
    double forward = 0, left = 0, turn = 0, lift = 0;
  };
  void targets(const ActionCommand::Body& b, double& f, double& l, double& t) const;
  void beginPhase(Phase p);
  void place(double u);
  // The coronal and sagittal shift of both feet that puts the CoM over the support foot for
  // the current stance (two fixed-point iterations from the last answer).
  Eigen::Vector2d comShift(bool supportLeft, const Stance& stance, const SensorValues& sensors);
  void solve(const Eigen::Vector2d& shift, const SensorValues& sensors, kinematics::JointAngles& a);
  double phaseLength(Phase p) const;
  bool feetTogether() const;

  SlowWalkConfig c_;
  LegStance legs_;
  KickGenerator kick_;
  Phase phase_ = Phase::Blend;
  bool stopping_ = false;
  bool supportLeft_ = true;
  bool kickArmed_ = true;
  double t_ = 0;
  Stance stance_, last_;  // now, and at the start of the phase (the last* of §6.7)
  double yaw_ = 0, lastYaw_ = 0;  // the feet open by +-yaw_: left foot +yaw_, right -yaw_
  Step step_;
  Eigen::Vector2d shift_{0, 0}, shiftFrom_{0, 0}, shiftTarget_{0, 0};
  Eigen::Vector2d comInSole_{0, 0};
  std::array<float, body::Joints::NUM> blendFrom_{};
  std::uint64_t steps_ = 0;
};

}  // namespace walk
