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
// 0 walks) SlowWalk comes to a stop with the feet together, then kicks, the request read as
// Appendix A.4's ball position (forward, left), direction (turn) and power; one kick per
// request (power must drop to 0 before the next). Through WALK (motion.walk = Slow) SlowWalk
// only walks: WALK's power is a walk's speed knob (§6.8.1 step 3), never a kick.
//   |turn| < 135 deg  forward and sideways kicks: KickGenerator's routine (levels 2-4 of
//                     Fig 6.22: rock onto the support foot, draw back, kick, replace, rock back);
//   |turn| >= 135 deg the backward kick (§6.10.2), in SlowWalk's own phases (level 2): a step
//                     puts the other foot forward next to the ball (Rock onto the kicking foot,
//                     Lift, Move, Lower), the weight goes onto it (Rock: the hips come forward
//                     over it), and the kicking foot's Lift/Move/Lower are replaced by the kick
//                     routine (level 3): lift over the ball, move in front of it, down, sweep
//                     back with the heel (kickPeriod, §6.10.1), replace beside the support foot;
//                     then Lower and Centre. The CoM stays over the support foot throughout,
//                     forward over its toes while the kicking leg reaches in front of the
//                     ball, and both knees bend kick.backcrouch deeper for the reach; the
//                     sweep is a push (long contact), its period from power with a floor, and
//                     the foot goes down slowly (kick.backlowertime) before the feet come
//                     together and the next request is read.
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
  enum class Phase { Blend, Stand, Rock, Lift, Move, Lower, Centre, Kick,
                     KickLift, KickOver, KickDown, KickSwing, KickReplace };

  explicit SlowWalkGenerator(const SlowWalkConfig& config = {}, double legBendDeg = 30,
                             const KickConfig& kick = {});
  JointValues makeJoints(const ActionCommand::All& request, const SensorValues& sensors,
                         Odometry& odometry) override;
  // Standing with nothing asked for is inactive; standing with a walk or kick about to start
  // is not (the tree must not switch away in between).
  bool isActive() const override { return phase_ != Phase::Stand || pending_; }
  void stop() override { stopping_ = true; }
  void reset() override;

  Phase phase() const { return phase_; }
  bool supportLeft() const { return supportLeft_; }
  std::uint64_t steps() const { return steps_; }  // swing feet put down
  std::uint64_t kicks() const { return kick_.kicks() + backKicks_; }
  bool kickingBackward() const { return back_ != BackStage::None; }
  // Where the backward kick wants the ball (robot frame, mm): in front of the kicking foot, its
  // back clear of the toe (100 mm ahead) at the near end of a +-15 mm placement (at 140 the
  // ball touched the toe, rolled forward and was stepped on), and inwards of the foot's centre
  // (a kicking foot out under its hip leaves the support hip roll no room).
  static Eigen::Vector2d backwardBallSpot(bool rightFoot) { return {150, rightFoot ? -40 : 40}; }
  const Stance& stance() const { return stance_; }
  // The CoM the commanded joints give, in the support sole's frame (mm; both feet: the left).
  const Eigen::Vector2d& comInSupport() const { return comInSole_; }
  const LegStance& legs() const { return legs_; }
  const SlowWalkConfig& config() const { return c_; }

 private:
  enum class BackStage { None, Step, Kick, Done };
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
  // `st` with both soles moved by the CoM shift, the crouch and the hips' yaw: what the IK solves.
  Stance shifted(const Stance& st, const Eigen::Vector2d& shift) const;
  double phaseLength(Phase p) const;
  bool feetTogether() const;
  // makeJoints' parts, in the order it runs them.
  JointValues continueKick(const ActionCommand::All& request, const SensorValues& sensors, Odometry& odo);
  bool leaveStand(const ActionCommand::Body& b, bool slow, bool quiet, double tl, double tt);
  void advancePhase(double tf, double tl, double tt, bool quiet);
  void aimComShift(const SensorValues& sensors);
  void addOdometry(Odometry& odo, const FootPose& supBefore, double yawBefore, bool supLeftBefore) const;
  JointValues jointsFromStance(const SensorValues& sensors);

  SlowWalkConfig c_;
  KickConfig kc_;
  LegStance legs_;
  KickGenerator kick_;
  Phase phase_ = Phase::Blend;
  bool stopping_ = false;
  bool supportLeft_ = true;
  bool kickArmed_ = true;
  bool pending_ = false;
  double t_ = 0;
  Stance stance_, last_;  // now, and at the start of the phase (the last* of §6.7)
  double yaw_ = 0, lastYaw_ = 0;  // the feet open by +-yaw_: left foot +yaw_, right -yaw_
  Step step_;
  Eigen::Vector2d shift_{0, 0}, shiftFrom_{0, 0}, shiftTarget_{0, 0};
  Eigen::Vector2d comInSole_{0, 0};
  std::array<float, body::Joints::NUM> blendFrom_{};
  std::uint64_t steps_ = 0;
  BackStage back_ = BackStage::None;
  double backStep_ = 0, backPeriod_ = 0.5;
  double backInward_ = 0;  // mm the kicking foot moves towards the other to line up on the ball
  double crouch_ = 0, lastCrouch_ = 0;  // mm both feet rise (the hips lower)
  std::uint64_t backKicks_ = 0;
};

}  // namespace walk
