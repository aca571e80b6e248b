// Odometry against the ground truth (§6.8.1 step 12), shared by `motion_scenarios odometry`
// and variation_bench: several legs — forward, backward, sideways both ways, turning on the
// spot, an arc and an omni-directional mix — each from standing, FastWalk; per leg, the error
// of the odometry's end point relative to the true one, over the path walked, and the heading
// error against the true turn. Also the slip each component really had (true / commanded-by-
// the-walk travel), which is what walk.fast.slip* should be (issue 16: calibrated on some
// randomised robots, judged on others).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "SimRig.hpp"

namespace motiontools {

struct OdometryLeg {
  std::string name;
  double forward = 0, left = 0, turn = 0;  // the request: mm/step, rad/step
  double trueX = 0, trueY = 0, trueTurnRad = 0;  // start's robot frame
  double odoX = 0, odoY = 0, odoTurnRad = 0;
  double pathMm = 0;   // the path walked, sampled every 0.5 s (the steps' sway does not count)
  double errorMm = 0;  // |odometry - true| end point
  double rawForward = 0, rawLeft = 0, rawTurn = 0;  // the walk's travel before the slip factors
  double compensationRad = 0;  // the sideways steps' turn compensation (turnPerLeft) in odoTurnRad
  bool fell = false;
};

struct OdometryResult {
  std::vector<OdometryLeg> legs;
  double errorMm = 0, pathMm = 0;            // summed over the legs
  double headingErrorRad = 0, turnedRad = 0;  // |odometry - true| turn and |true| turn, summed
  // true / walked per component: forward from the forward leg, backward from the backward
  // one, left from the sideways ones, turn on the spot from the turning legs, turn while
  // walking from the arc and omni (walk.fast.slipforward, slipbackward, slipleft,
  // slipturnspot, slipturn).
  double slipForward = 0, slipBackward = 0, slipLeft = 0, slipTurnSpot = 0, slipTurnWalking = 0;
  bool fell = false;
  double errorPerMetre() const { return 1000 * errorMm / pathMm; }      // mm per m
  double headingPer100() const { return 100 * headingErrorRad / turnedRad; }  // deg per 100 deg
};

// The legs from o.x = -1500 (the robot's start), each in a fresh rig; `prepare` is called on
// each rig before it runs (a recorder).
OdometryResult runOdometryLegs(RigOptions o, const std::function<void(SimRig&)>& prepare = {});

}  // namespace motiontools
