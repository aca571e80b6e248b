// What the motion tests ask of the generator tree and how they read the result: one ActionCommand
// per body action (Appendix A.3/A.4 parameters; SLOW with power > 0.01 is a kick, §6.10, so SlowWalk
// walks ask for power 0) and the robot's true displacement in its own starting frame.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "GroundTruth.hpp"
#include "types/ActionCommand.hpp"

namespace motiontest {

inline ActionCommand::All request(ActionCommand::Body::ActionType a, double f = 0, double l = 0, double t = 0,
                                  float power = 1) {
  ActionCommand::All r;
  r.body.actionType = a;
  r.body.forward = static_cast<std::int32_t>(f);
  r.body.left = static_cast<std::int32_t>(l);
  r.body.turn = static_cast<float>(t);
  r.body.power = power;
  return r;
}

// The displacement from `a` to `b` (mm) in a's robot frame: forward fx, left fy.
inline void displacement(const sim::ObjectTruth& a, const sim::ObjectTruth& b, double& fx, double& fy) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  fx = dx * std::cos(a.heading) + dy * std::sin(a.heading);
  fy = -dx * std::sin(a.heading) + dy * std::cos(a.heading);
}

// After a walk forward from `a`: the robot stands at `b` (not fallen, torso above 250 mm) and
// moved forward at least minForwardMm, more than twice as far as sideways. `what` names the walk
// in a failure.
inline void expectUprightAndMovedForward(bool fallen, const sim::ObjectTruth& a, const sim::ObjectTruth& b,
                                         double minForwardMm, const char* what) {
  EXPECT_FALSE(fallen) << what;
  EXPECT_GT(b.z, 250) << what;
  double fx, fy;
  displacement(a, b, fx, fy);
  EXPECT_GT(fx, minForwardMm) << what << " moves the robot forward";
  EXPECT_LT(std::abs(fy), 0.5 * fx) << what;
}

}  // namespace motiontest
