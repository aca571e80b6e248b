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
  // leg's joint speed limit makes the foot lag the swing). Issue 16: under the realistic
  // profile the motors' torque-speed line makes the 0.2 s swing lag too (0.80 m); 0.6 per power
  // (0.3 s) kicks 1.37 m there (median of 10 robots; 1.72 m ideal, was 2.21) and the sideways
  // kick 0.68 m (was 0.34; ideal 0.71, was 1.05). 0.55 made the ideal robot fall 4 of 4.
  float periodBase = 0.9f;
  float periodPerPower = 0.6f;
  float torsoLeanDeg = 0;
  float armCounter = 0.006f;  // rad of shoulder pitch per mm of the kicking foot's forward
  // Backward kick (§6.10.2: the other foot moves next to the ball, the kicking foot steps over
  // it): the support foot steps forward until the ball is backBallMm ahead of the hips (the
  // step clamped to backStepMaxMm; the trailing leg is straight at its 27.7 deg hip extension
  // by then), the kicking foot lifts backOverMm to clear the 56 mm ball (the toe droops: the
  // ankle is at its pitch limit), moves backFrontMm ahead of the support ankle so its heel (60 mm
  // behind the ankle) is past the ball even at the far end of the +-15 mm placement, comes down
  // to backKickZMm (the heel's face near the ball's centre height) while both knees bend
  // backCrouchMm deeper for the reach, and sweeps backSwingMm back: the heel meets the ball early
  // and pushes it (a long contact, like the report's passing kick) until the swing's peak speed.
  float backBallMm = 45;
  float backStepMaxMm = 88;
  float backOverMm = 85;
  float backFrontMm = 185;
  float backSwingMm = 200;
  float backKickZMm = 25;
  float backCrouchMm = 25;
  float backRiseMm = 8;  // ... and stretch this much taller while the foot passes over the ball
  float backSagPerMm = 0.15f;  // extra lift per mm the foot is ahead of the hips (servo sag)
  // The CoM this far inwards of the support sole's centre during the backward kick.
  float backComInwardMm = 5;
  // ... and this far ahead of the ankle (the sole reaches 100 mm ahead) while the foot passes
  // over the ball, comes down and sweeps: with the hips over the support foot's toes the leg
  // reaches backFrontMm at all (at 10 mm the foot 150 mm ahead was out of the IK's reach, held
  // high, and dropped onto the ball once the sweep brought it back within reach).
  float backComForwardMm = 35;
  // The kicking foot moves at most this far in towards the other foot to line up on the ball
  // (the feet are 100 mm apart, 88 mm wide); a foot out under its shifted hip leaves the
  // support leg's hip roll at its 21.7 deg limit before the CoM is over the foot.
  float backInwardMaxMm = 10;
  // The hips' sideways shift over the support foot at most this (mm) while on one foot: beyond
  // the hip roll's limit the CoM controller ran away to 100 mm, twisting the ankles.
  float backMaxShiftMm = 68;
  // The backward kick's own timing (the forward and sideways kicks keep theirs): lift, come
  // down and replace take backLiftS each (passing over the ball twice that), the heel's sweep
  // backPeriodBase - backPeriodPerPower * power, never shorter than backPeriodMin, and the foot
  // is put down in backLowerS. In the simulator (motion_scenarios kick --kick backward, 20
  // tries each): a 0.3 s sweep falls 5 in 10, 0.4 s 1 in 20, 0.45 s and longer none; 0.5 s rolls
  // the ball 1.6 m, 0.65 s 0.9 m, 0.8 s 0.6 m. Put down in 0.25 s the foot landed hard and the
  // robot rolled off the support foot's outer edge in the following Centre, every time.
  // Issue 16, realistic profile (40 ms latency, torque-speed line), 10 randomised robots x 20:
  // with 0.5 s two robots (variation seeds 6 and 8) fell 3 of 20 each, always after the sweep
  // (kick.backlowertime 1.0 alone ended the falls and left every distance as it was), and the
  // foot lagging its 0.5 s moves struck the ball off line (seed 6: 23.5 deg +- 18 off straight
  // back, 0.14-0.98 m). At 0.8 s no robot fell (ideal and realistic), seed 6 kicks 10.5 +- 12
  // deg off and 0.86-1.55 m, and the realistic per-robot medians' worst went 0.85 -> 1.19 m;
  // the kick takes 1.5 s longer (utils/motion/README.md, *Kicks over 10 robots x 20*).
  // Kicked with the left foot (the same 10 x 20), robot 4 still fell once after the sweep with
  // the foot put down in 0.6 s; in 1.0 s none fell with either foot, every distance unchanged.
  float backLiftS = 0.8f;
  float backPeriodBase = 0.8f;
  float backPeriodPerPower = 0.3f;
  float backPeriodMin = 0.45f;
  float backLowerS = 1.0f;
};

}  // namespace walk
