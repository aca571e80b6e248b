// The kicks' parameters (§6.10), defaults in one place; KickGenerator.hpp says what they do.
#pragma once

namespace walk {

struct KickConfig {
  float legBendDeg = 30;      // §6.6.1 legBend, as the walks
  float rockMm = 58;          // torso over the support foot: the feet shift this far sideways
  float rockS = 0.9f;         // time to rock over, and back
  float liftMm = 30;          // kicking foot's lift
  float liftS = 0.35f;
  float drawS = 0.14f;        // §6.10.1 draw back and replace: 0.14 s each
  // Forward swing: the text's "from 60mm behind to 140mm forward" (§6.10.1); Eq 6.12's
  // amplitude of 140 would end at 80 mm and roll the ball half as far in the simulator.
  float forwardFromMm = -60;
  float forwardSwingMm = 200;
  float sideFromMm = -10;     // sideways kick: from beside the support foot ...
  float sideSwingMm = 110;    // ... this far out (90: 0.8 m, 110: 1.0 m, 130: 0.9 m in the simulator)
  // kickPeriod = periodBase - periodPerPower * power. §6.10.1 has 0.9 - 0.5 power, tuned on
  // the 2010 robots; in the simulator 0.7 per power (0.2 s at full power) kicks furthest
  // (motion_scenarios kick: 0.5 -> 0.55 m, 0.65 -> 2.1 m, 0.7 -> 2.2 m, 0.75 -> 1.5 m, where the
  // leg's joint speed limit makes the foot lag the swing).
  float periodBase = 0.9f;
  float periodPerPower = 0.7f;
  float torsoLeanDeg = 0;
  float armCounter = 0.006f;  // rad of shoulder pitch per mm of the kicking foot's forward
  // Backward kick (§6.10.2: the other foot moves next to the ball, the kicking foot steps over
  // it): the support foot steps forward until the ball is backBallMm ahead of the hips (the
  // step clamped to backStepMaxMm, what the 30 deg crouch reaches), the kicking foot lifts
  // backOverMm to clear the 56 mm ball (the knee's 121 deg limit allows about 70), moves
  // backFrontMm ahead of the hips, comes down to backKickZMm (the heel's 20 mm face near the
  // ball's centre height) while both knees bend backCrouchMm deeper for the reach, and sweeps
  // backSwingMm back: the heel meets the ball early and pushes it until the swing's peak speed.
  float backBallMm = 45;
  float backStepMaxMm = 88;
  float backOverMm = 72;
  float backFrontMm = 150;
  float backSwingMm = 200;
  float backKickZMm = 25;
  float backCrouchMm = 25;
  float backRiseMm = 8;  // ... and stretch this much taller while the foot passes over the ball
  float backSagPerMm = 0.15f;  // extra lift per mm the foot is ahead of the hips (servo sag)
  // The CoM this far inwards of the support sole's centre during the backward kick.
  float backComInwardMm = 5;
  // ... and this far ahead of the ankle while the foot comes down, sweeps and is replaced.
  float backComForwardMm = 10;
};

}  // namespace walk
