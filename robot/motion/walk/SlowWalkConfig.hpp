// SlowWalk's parameters (§6.7, digest M10), defaults in one place; SlowWalkGenerator.hpp says
// what they do. Requests are per step, as FastWalk's (Appendix A.3): forward and left in mm the
// robot travels per step (half a cycle), turn in rad it turns per step.
#pragma once

namespace walk {

struct SlowWalkConfig {
  // §6.7: "4.2 seconds to complete one complete cycle of the gait, spending 2.4 seconds in two
  // double support phases": per step 1.2 s of rock (double support) and 0.9 s on one foot.
  float rockS = 1.2f;   // weight from one foot to the other (and the hips forward)
  float liftS = 0.25f;  // swing foot up
  float moveS = 0.4f;   // swing foot to its new place (forward, left, turn)
  float lowerS = 0.25f; // swing foot down ("replaces it")
  float liftMm = 20;    // swing foot lift
  // §6.7 step 2: the lift drops in proportion to left and turn (sideways and turning steps
  // want reach rather than height): by these fractions at the limits.
  float liftDropLeft = 0.3f;
  float liftDropTurn = 0.3f;
  // §6.7 step 1: limits of an "ambitious" request, per step.
  float maxForwardMm = 60;  // the trailing leg is near straight beyond (30 deg crouch)
  float maxBackwardMm = 50;
  float maxLeftMm = 30;
  float maxTurnRad = 0.3f;
  // Where the centre of mass is put over the support foot, in that sole's frame (mm): forward
  // of the ankle (the foot's box runs from 60 mm behind it to 100 mm ahead) and inwards.
  float comForwardMm = 10;
  float comInwardMm = 5;
  // With the feet apart sideways the support leg's hip roll reaches its inward limit (21.7 deg)
  // before the CoM is over the foot: the CoM target moves inwards by this much per mm of spread.
  float comInwardPerSpread = 0.4f;
  // Odometry from what the stance foot did (§6.7 step 3), times these.
  float slipForward = 1.0f;
  float slipLeft = 1.0f;
  float slipTurn = 1.0f;
  float legStiffness = 1.0f;
  float armStiffness = 0.4f;
  float blendS = 0.5f;  // from the pose the walk was entered in to its stance
};

}  // namespace walk
