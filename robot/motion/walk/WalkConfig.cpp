#include "motion/walk/WalkConfig.hpp"

#include <boost/program_options.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

#include "utils/OptionTable.hpp"

namespace walk {

namespace po = boost::program_options;

namespace {

// One float parameter of a config struct C: its option name, field, allowed range and help.
template <typename C>
using FloatKey = options::RangeKey<C, float>;
using FastKey = FloatKey<FastWalkConfig>;
using SlowKey = FloatKey<SlowWalkConfig>;
using KickKey = FloatKey<KickConfig>;
using StandKey = FloatKey<StandConfig>;

// Every FastWalk parameter as walk.* (the 2010 walk.b is the leg bend of every walk).
constexpr FastKey FAST_KEYS[] = {
    {"walk.b", &FastWalkConfig::legBendDeg, 10, 50, "leg bend (crouch) of the walks, deg (§6.6.1)"},
    {"walk.fast.cycle", &FastWalkConfig::cycleS, 0.2f, 1.0f, "FastWalk cycle time T, s (§6.8.4: 0.38)"},
    {"walk.fast.liftfrac", &FastWalkConfig::liftFrac, 0.1f, 0.5f, "fraction of T lifting each foot (§6.8.2)"},
    {"walk.fast.movfrac", &FastWalkConfig::movFrac, 0.1f, 0.5f, "fraction of T placing each foot (§6.8.2)"},
    {"walk.fast.lift", &FastWalkConfig::liftMm, 0, 50, "swing foot lift, mm"},
    {"walk.fast.rock", &FastWalkConfig::rockMm, 0, 40, "coronal sway of the torso over the stance foot, mm"},
    {"walk.fast.lean", &FastWalkConfig::torsoLeanDeg, -15, 15, "constant forward lean of the torso, deg"},
    {"walk.fast.leanperforward", &FastWalkConfig::leanPerForward, -0.01f, 0.01f,
     "extra forward lean per mm/step of forward, rad"},
    {"walk.fast.maxforward", &FastWalkConfig::maxForwardMm, 0, 100, "forward limit, mm/step ([C] limForwardPatter 60)"},
    {"walk.fast.maxbackward", &FastWalkConfig::maxBackwardMm, 0, 100, "backward limit, mm/step"},
    {"walk.fast.maxleft", &FastWalkConfig::maxLeftMm, 0, 60, "sideways limit, mm/step ([C] limLeftPatter 30)"},
    {"walk.fast.maxturn", &FastWalkConfig::maxTurnRad, 0, 0.8f, "turn limit, rad/step ([C] limTurnPatter 0.35)"},
    {"walk.fast.turnperleft", &FastWalkConfig::turnPerLeft, -0.01f, 0.01f,
     "turn added per mm/step of left, rad/step (cancels the turn of sideways steps)"},
    {"walk.fast.forwardaccel", &FastWalkConfig::forwardAccel, 1, 500, "forward speed-up, mm/step per s"},
    {"walk.fast.forwarddecel", &FastWalkConfig::forwardDecel, 1, 500, "forward slow-down, mm/step per s"},
    {"walk.fast.leftaccel", &FastWalkConfig::leftAccel, 1, 500, "sideways change, mm/step per s"},
    {"walk.fast.turnaccel", &FastWalkConfig::turnAccel, 0.01f, 10, "turn change, rad/step per s"},
    {"walk.fast.copalpha", &FastWalkConfig::copCoronalAlpha, 0.01f, 1, "coronal CoP filter coefficient (§6.8.4)"},
    {"walk.fast.minstep", &FastWalkConfig::minStepFrac, 0, 1, "earliest CoP re-timing, fraction of T/2"},
    {"walk.fast.lowalpha", &FastWalkConfig::copLowAlpha, 0, 1, "low-frequency CoP filter coefficient (§6.8.4: 0.01)"},
    {"walk.fast.lowgain", &FastWalkConfig::copLowGain, -0.01f, 0.01f, "low-frequency CoP gain, rad/mm"},
    {"walk.fast.highalpha", &FastWalkConfig::copHighAlpha, 0, 1, "high-frequency CoP filter coefficient (§6.8.4: 0.2)"},
    {"walk.fast.highgain", &FastWalkConfig::copHighGain, -0.01f, 0.01f, "high-frequency CoP gain, rad/mm"},
    {"walk.fast.accalpha", &FastWalkConfig::accAlpha, 0, 1, "accelerometer filter coefficient (§6.8.4: 0.5)"},
    {"walk.fast.accgain", &FastWalkConfig::accGain, -0.2f, 0.2f, "accelerometer gain, rad per m/s^2"},
    {"walk.fast.coptarget", &FastWalkConfig::copTargetMm, -50, 50, "sagittal CoP the feedback steers to, mm"},
    {"walk.fast.maxfeedback", &FastWalkConfig::maxFeedbackRad, 0, 0.5f, "limit of the sagittal correction, rad"},
    {"walk.fast.headpitchgain", &FastWalkConfig::headPitchGain, -1, 1, "hip pitch per head pitch ([C] 1/30)"},
    {"walk.fast.placement", &FastWalkConfig::placementGain, 0, 1.5f,
     "swing foot placed on the measured ground: fraction of the torso's pitch"},
    {"walk.fast.placementroll", &FastWalkConfig::placementRollGain, 0, 1.5f,
     "swing foot placed on the measured ground: fraction of the torso's roll"},
    {"walk.fast.tiltalpha", &FastWalkConfig::tiltAlpha, 0.01f, 1, "filter coefficient of the measured torso tilt"},
    {"walk.fast.slipforward", &FastWalkConfig::slipForward, 0.1f, 2, "odometry slip factor, forward (§6.8.1: 0.9)"},
    {"walk.fast.slipleft", &FastWalkConfig::slipLeft, 0.1f, 2, "odometry slip factor, left (§6.8.1: 0.9)"},
    {"walk.fast.slipturn", &FastWalkConfig::slipTurn, 0.1f, 2, "odometry slip factor, turn (§6.8.1: 0.9)"},
    {"walk.fast.slipturnspot", &FastWalkConfig::slipTurnSpot, 0, 2,
     "odometry slip factor, turning on the spot (0: slipturn); blends into slipturn with the step"},
    {"walk.fast.slipturnwalkmm", &FastWalkConfig::slipTurnWalkMm, 1, 100,
     "step (mm/step, forward and left) from which a turn slips as slipturn, not slipturnspot"},
    {"walk.fast.slipbackward", &FastWalkConfig::slipBackward, 0, 2,
     "odometry slip factor, forward travel while walking backwards (0: slipforward)"},
    {"walk.fast.armswing", &FastWalkConfig::armSwing, -0.05f, 0.05f, "shoulder pitch per mm of the other foot, rad"},
    {"walk.fast.legstiffness", &FastWalkConfig::legStiffness, 0.1f, 1, "leg stiffness while walking"},
    {"walk.fast.armstiffness", &FastWalkConfig::armStiffness, 0, 1, "arm and head stiffness while walking"},
    {"walk.fast.pickupstiffness", &FastWalkConfig::pickupStiffness, 0, 1, "stiffness while picked up (§6.8.1 step 17)"},
    {"walk.fast.blend", &FastWalkConfig::blendS, 0.05f, 3, "time to blend into the walk's stance, s"},
};

// SlowWalk's parameters (§6.7) as walk.slow.*.
constexpr SlowKey SLOW_KEYS[] = {
    {"walk.slow.rock", &SlowWalkConfig::rockS, 0.2f, 5, "SlowWalk: weight from foot to foot, s (§6.7: 2 x 1.2 of 4.2 s)"},
    {"walk.slow.lifttime", &SlowWalkConfig::liftS, 0.05f, 2, "SlowWalk: swing foot up, s"},
    {"walk.slow.movetime", &SlowWalkConfig::moveS, 0.05f, 3, "SlowWalk: swing foot to its place, s"},
    {"walk.slow.lowertime", &SlowWalkConfig::lowerS, 0.05f, 2, "SlowWalk: swing foot down, s"},
    {"walk.slow.lift", &SlowWalkConfig::liftMm, 0, 60, "SlowWalk: swing foot lift, mm"},
    {"walk.slow.liftdropleft", &SlowWalkConfig::liftDropLeft, 0, 0.8f, "SlowWalk: lift dropped at full left (§6.7 step 2)"},
    {"walk.slow.liftdropturn", &SlowWalkConfig::liftDropTurn, 0, 0.8f, "SlowWalk: lift dropped at full turn (§6.7 step 2)"},
    {"walk.slow.maxforward", &SlowWalkConfig::maxForwardMm, 0, 120, "SlowWalk: forward limit, mm/step"},
    {"walk.slow.maxbackward", &SlowWalkConfig::maxBackwardMm, 0, 100, "SlowWalk: backward limit, mm/step"},
    {"walk.slow.maxleft", &SlowWalkConfig::maxLeftMm, 0, 80, "SlowWalk: sideways limit, mm/step"},
    {"walk.slow.maxturn", &SlowWalkConfig::maxTurnRad, 0, 0.5f, "SlowWalk: turn limit, rad/step"},
    {"walk.slow.comforward", &SlowWalkConfig::comForwardMm, -40, 60, "SlowWalk: CoM over the support sole, mm ahead of the ankle"},
    {"walk.slow.cominward", &SlowWalkConfig::comInwardMm, -30, 30, "SlowWalk: CoM over the support sole, mm inwards"},
    {"walk.slow.cominwardperspread", &SlowWalkConfig::comInwardPerSpread, 0, 1,
     "SlowWalk: CoM target inwards per mm the feet are apart sideways"},
    {"walk.slow.slipforward", &SlowWalkConfig::slipForward, 0.1f, 2, "SlowWalk: odometry slip factor, forward"},
    {"walk.slow.slipleft", &SlowWalkConfig::slipLeft, 0.1f, 2, "SlowWalk: odometry slip factor, left"},
    {"walk.slow.slipturn", &SlowWalkConfig::slipTurn, 0.1f, 2, "SlowWalk: odometry slip factor, turn"},
    {"walk.slow.legstiffness", &SlowWalkConfig::legStiffness, 0.1f, 1, "SlowWalk: leg stiffness"},
    {"walk.slow.armstiffness", &SlowWalkConfig::armStiffness, 0, 1, "SlowWalk: arm and head stiffness"},
    {"walk.slow.blend", &SlowWalkConfig::blendS, 0.05f, 3, "SlowWalk: time to blend into its stance, s"},
};

// The kicks' parameters (§6.10) as kick.*.
constexpr KickKey KICK_KEYS[] = {
    {"kick.rock", &KickConfig::rockMm, 0, 80, "sideways shift of the torso over the support foot, mm"},
    {"kick.rocktime", &KickConfig::rockS, 0.2f, 3, "time to rock over (and back), s"},
    {"kick.lift", &KickConfig::liftMm, 5, 60, "kicking foot's lift, mm"},
    {"kick.lifttime", &KickConfig::liftS, 0.1f, 2, "time to lift (and lower) the foot, s"},
    {"kick.drawtime", &KickConfig::drawS, 0.05f, 1, "draw back and replace, s each (§6.10.1: 0.14)"},
    {"kick.forwardfrom", &KickConfig::forwardFromMm, -120, 0, "forward kick: swing start, mm (§6.10.1: -60)"},
    {"kick.forwardswing", &KickConfig::forwardSwingMm, 20, 250, "forward kick: swing length, mm"},
    {"kick.sidefrom", &KickConfig::sideFromMm, -40, 20, "sideways kick: swing start, mm outwards"},
    {"kick.sideswing", &KickConfig::sideSwingMm, 20, 160, "sideways kick: swing length, mm"},
    {"kick.periodbase", &KickConfig::periodBase, 0.1f, 2, "kickPeriod at power 0, s (§6.10.1: 0.9)"},
    {"kick.periodperpower", &KickConfig::periodPerPower, 0, 1.5f, "kickPeriod shortening per power, s (§6.10.1: 0.5)"},
    {"kick.lean", &KickConfig::torsoLeanDeg, -15, 15, "forward lean of the torso while kicking, deg"},
    {"kick.armcounter", &KickConfig::armCounter, -0.02f, 0.02f, "shoulder pitch per mm of the kicking foot, rad"},
    {"kick.backball", &KickConfig::backBallMm, -40, 60, "backward kick: the ball this far ahead of the hips after the step, mm"},
    {"kick.backstep", &KickConfig::backStepMaxMm, 40, 140, "backward kick: longest step of the other foot, mm (§6.10.2)"},
    {"kick.backover", &KickConfig::backOverMm, 40, 110, "backward kick: lift to step over the ball, mm"},
    {"kick.backfront", &KickConfig::backFrontMm, 60, 220, "backward kick: swing start ahead of the support ankle, mm"},
    {"kick.backswing", &KickConfig::backSwingMm, 60, 340, "backward kick: swing length, mm"},
    {"kick.backz", &KickConfig::backKickZMm, 0, 40, "backward kick: sole height during the swing, mm"},
    {"kick.backcrouch", &KickConfig::backCrouchMm, 0, 60, "backward kick: extra crouch for reach, mm"},
    {"kick.backrise", &KickConfig::backRiseMm, 0, 25, "backward kick: stretch taller over the ball, mm"},
    {"kick.backsag", &KickConfig::backSagPerMm, 0, 0.4f, "backward kick: extra lift per mm ahead of the hips"},
    {"kick.backcominward", &KickConfig::backComInwardMm, -20, 35, "backward kick: CoM inwards of the support sole, mm"},
    {"kick.backinward", &KickConfig::backInwardMaxMm, -20, 40,
     "backward kick: most the kicking foot moves inwards to the ball's line, mm"},
    {"kick.backmaxshift", &KickConfig::backMaxShiftMm, 20, 100,
     "backward kick: most sideways shift of the hips on one foot, mm"},
    {"kick.backlifttime", &KickConfig::backLiftS, 0.1f, 2, "backward kick: lift, come down and replace, s each"},
    {"kick.backperiodbase", &KickConfig::backPeriodBase, 0.1f, 2, "backward kick: heel sweep at power 0, s"},
    {"kick.backperiodperpower", &KickConfig::backPeriodPerPower, 0, 1.5f, "backward kick: sweep shortening per power, s"},
    {"kick.backperiodmin", &KickConfig::backPeriodMin, 0.1f, 2, "backward kick: shortest sweep, s"},
    {"kick.backlowertime", &KickConfig::backLowerS, 0.1f, 2, "backward kick: kicking foot down afterwards, s"},
    {"kick.backcomforward", &KickConfig::backComForwardMm, -50, 80,
     "backward kick: CoM ahead of the support ankle during the swing, mm"},
};

// The stand moves (StandGenerator.hpp): at least min_ms, at most `speed` of each joint's maximum
// velocity, holding `stiffness`.
constexpr StandKey STAND_KEYS[] = {
    {"motion.stand.min_ms", &StandConfig::standMinMs, 0, 10000, "STAND: shortest move to the pose, ms"},
    {"motion.stand.speed", &StandConfig::standSpeed, 0.01f, 1, "STAND: fraction of each joint's maximum velocity"},
    {"motion.stand.stiffness", &StandConfig::standStiffness, 0, 1, "STAND: stiffness"},
    {"motion.initial.min_ms", &StandConfig::initialMinMs, 0, 10000, "INITIAL: shortest move to the pose, ms"},
    {"motion.initial.speed", &StandConfig::initialSpeed, 0.01f, 1,
     "INITIAL: fraction of each joint's maximum velocity (slow: right after stiffening)"},
    {"motion.initial.stiffness", &StandConfig::initialStiffness, 0, 1, "INITIAL: stiffness"},
    {"motion.pickup.min_ms", &StandConfig::pickupMinMs, 0, 10000, "REF_PICKUP: shortest move to the pose, ms"},
    {"motion.pickup.speed", &StandConfig::pickupSpeed, 0.01f, 1, "REF_PICKUP: fraction of each joint's maximum velocity"},
    {"motion.pickup.stiffness", &StandConfig::pickupStiffness, 0, 1, "REF_PICKUP: stiffness (low, §6.8.1 step 17)"},
};

}  // namespace

void addWalkOptions(po::options_description& desc) {
  const WalkConfig d;
  auto add = desc.add_options();
  add("motion.walk", po::value<std::string>()->default_value(d.walk),
      "the walk WALK runs: Fast or Slow ([C] default Fast)");
  options::addRangeKeys(add, FAST_KEYS, d.fast);
  options::addRangeKeys(add, SLOW_KEYS, d.slow);
  options::addRangeKeys(add, KICK_KEYS, d.kick);
  options::addRangeKeys(add, STAND_KEYS, d.stand);
}

WalkConfig walkConfig(const po::variables_map& vm) {
  WalkConfig c;
  if (vm.count("motion.walk")) {
    c.walk = vm["motion.walk"].as<std::string>();
    if (c.walk != "Fast" && c.walk != "Slow")
      throw std::invalid_argument("motion.walk = '" + c.walk + "': must be Fast or Slow");
  }
  options::readRangeKeys(vm, FAST_KEYS, c.fast);
  options::readRangeKeys(vm, SLOW_KEYS, c.slow);
  options::readRangeKeys(vm, KICK_KEYS, c.kick);
  options::readRangeKeys(vm, STAND_KEYS, c.stand);
  c.kick.legBendDeg = c.fast.legBendDeg;  // walk.b is every walk's and kick's leg bend (§6.6.1)
  if (c.kick.periodBase - c.kick.periodPerPower < 0.05f)
    throw std::invalid_argument("kick.periodbase - kick.periodperpower = " +
                                std::to_string(c.kick.periodBase - c.kick.periodPerPower) +
                                ": the kick at full power must last at least 0.05 s");
  // Cross-checks: the placement window must fit in a step.
  if (c.fast.movFrac > c.fast.liftFrac + 1e-6f)
    throw std::invalid_argument("walk.fast.movfrac = " + std::to_string(c.fast.movFrac) +
                                ": the foot cannot move longer than it is lifted (walk.fast.liftfrac = " +
                                std::to_string(c.fast.liftFrac) + ")");
  return c;
}

}  // namespace walk
