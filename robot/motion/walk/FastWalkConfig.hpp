// FastWalk's parameters (§6.8, digest M11), defaults in one place. Walk requests are per step
// (Appendix A.3: the swing foot's move; a step is half a walk cycle): forward and left in mm
// the robot travels per step, turn in rad it turns per step. Sideways and turning steps open
// the feet on one step and close them on the next, so they travel twice as far on the opening
// step and not at all relative to the stance foot on the closing one.
#pragma once

#include <algorithm>

namespace walk {

struct FastWalkConfig {
  // §6.8.2 gait timing.
  float cycleS = 0.38f;   // T: one full cycle, two steps (§6.8.4)
  float liftFrac = 0.5f;  // fraction of T spent lifting each foot (100% of its half)
  float movFrac = 0.4f;   // fraction of T spent placing it (80% of its half, centred)
  // Issue 16: 24 mm (was 14) and 80 mm/step (was 70) keep all 10 of variation_bench's
  // randomised robots up under the realistic simulator profile (14/70: 3 of 10 fell), at
  // 34.6 cm/s median there (37.5 ideal), and pass stop/start, turning at speed and the kicks
  // under both profiles (utils/motion/README.md).
  float liftMm = 24.0f;   // swing foot's lift at mid-step
  float rockMm = 0.0f;    // lateral sway of the torso over the stance foot, mm at mid-step
                          // (0: the foot lift alone rocks the robot, §6.8.3)
  float legBendDeg = 30;  // §6.6.1 legBend (walk.b): the crouch, equal to the STAND pose's
  float torsoLeanDeg = 0.0f;  // a constant forward lean
  float leanPerForward = 0.0f;  // rad of extra lean per mm/step of forward
  // §6.8.1 step 3/4/9 limits, per step ([C] limForwardPatter 60, limLeftPatter 30,
  // limTurnPatter 0.35).
  float maxForwardMm = 80;  // issue 16 (was 70; see liftMm)
  float maxBackwardMm = 25;
  float maxLeftMm = 30;
  float maxTurnRad = 0.35f;
  // A sideways step turns the robot (in the simulator 1.1 deg per 30 mm step, towards the
  // side it steps to): the walk turns back by this much per mm/step of left.
  float turnPerLeft = -0.00062f;  // rad/step per mm/step
  // §6.8.1 step 5: how fast the walk's current forward/left/turn follow the target, per second.
  float forwardAccel = 60;   // mm/step per s speeding up
  float forwardDecel = 45;   // mm/step per s slowing down (§6.8.5: slower deceleration)
  float leftAccel = 60;      // mm/step per s
  float turnAccel = 0.8f;    // rad/step per s
  // §6.8.4 coronal synchronisation: the coronal CoP filter, and how early in a step a zero
  // crossing may end it (a crossing right after a switch is sensor noise).
  float copCoronalAlpha = 0.5f;
  float minStepFrac = 0.5f;  // of T/2
  // §6.8.4 sagittal feedback, added to both hip pitches:
  //   low  = 0.99 low  + 0.01 * gainLow  * copX   (bias a robot has to lean)
  //   high = 0.8  high + 0.2  * gainHigh * copX   (unwanted rocking)
  //   acc  = 0.5  acc  + 0.5  * gainAcc  * accX   (unwanted rocking)
  //   hip pitch += low - high - acc + headPitchGain * headPitch
  // The report's gains are DEG2RAD(0.01), DEG2RAD(0.03) per CoP unit and DEG2RAD(0.2) per raw
  // accelerometer unit (64 per g), given here in rad per mm and per m/s^2.
  float copLowAlpha = 0.01f;
  float copLowGain = 0.000175f;   // rad/mm: DEG2RAD(0.01)
  float copHighAlpha = 0.2f;
  float copHighGain = 0.000524f;  // rad/mm: DEG2RAD(0.03)
  float accAlpha = 0.5f;
  float accGain = 0.0228f;        // rad per m/s^2: DEG2RAD(0.2) * 64 / 9.81
  float copTargetMm = 0.0f;       // sagittal CoP the feedback steers to (robot frame)
  float maxFeedbackRad = 0.15f;   // clamp of the summed sagittal correction
  float headPitchGain = 1.0f / 30;
  // Swing foot placement on the real ground: the fraction of the measured torso tilt (IMU
  // angles, relative to the commanded lean) by which the swing foot's target is turned, so a
  // torso swaying back does not put the foot down ahead of where the step meant it.
  float placementGain = 0.35f;     // sagittal (pitch)
  float placementRollGain = 0.0f;  // coronal (roll)
  float tiltAlpha = 0.5f;  // filter of the measured torso angles  // [C] headPitchAdj = HeadPitch / 30: the head's 476 g
  // §6.8.1 step 12: odometry slip ("generally a 0.9 slip for each of forward, left and turn"),
  // forward and left calibrated against the simulator's ground truth (motion_scenarios
  // odometry prints the true / walked ratios: 0.944, 0.920). Turning on the spot slips more
  // (0.850) than turning on an arc (~0.96), so turn keeps the report's 0.9, which gives the
  // smaller error over the scenario's mix (84 against 105 mm per metre).
  float slipForward = 0.94f;
  float slipLeft = 0.92f;
  float slipTurn = 0.9f;
  // Issue 16: under the realistic simulator profile turning on the spot slips far more than
  // turning while walking (true / walked: medians 0.591 against 0.877 over randomised robots
  // 1-5, utils/motion/README.md, *Odometry calibration*). slipTurnSpot, when > 0, is the turn slip of
  // a step with no translation, blending linearly into slipTurn as the step grows to
  // slipTurnWalkMm (forward and left, mm/step). 0 (the default): slipTurn for every step.
  float slipTurnSpot = 0.0f;
  float slipTurnWalkMm = 20.0f;
  // Issue 16: walking backwards the realistic robots' steps carry them further than walked
  // (true / walked: median 1.095 over robots 1-5, spread 0.86-1.24, against 0.94 forwards). slipBackward, when > 0, is the forward
  // slip while the walk's forward is negative; 0 (the default): slipForward both ways.
  float slipBackward = 0.0f;
  // The rules of the two "0: fall back" slips above, for the walk's odometry and for the tools
  // that undo it (OdometryTrial, variation_bench). The forward slip of a step of forwardMm:
  double forwardSlip(double forwardMm) const {
    return forwardMm < 0 && slipBackward > 0 ? slipBackward : slipForward;
  }
  // The turn slip of a step of stepMm (the length of its forward and left, mm/step):
  double turnSlip(double stepMm) const {
    if (slipTurnSpot <= 0) return slipTurn;
    const double walking = std::min(1.0, stepMm / slipTurnWalkMm);
    return slipTurnSpot + (slipTurn - slipTurnSpot) * walking;
  }
  // Arms and stiffness.
  float armSwing = 0.004f;       // rad of shoulder pitch per mm of the opposite foot's x
  float legStiffness = 1.0f;
  float armStiffness = 0.4f;
  float pickupStiffness = 0.3f;  // §6.8.1 step 17: standing at low stiffness when lifted
  float blendS = 0.4f;           // from the pose the walk was entered in to its stance
};

}  // namespace walk
