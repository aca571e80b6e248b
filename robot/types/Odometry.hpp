// Odometry (§6.3.3): how far the robot has moved by its own account, accumulated in the
// robot-relative frame (Appendix A.2). Localisation takes differences between two readings.
#pragma once

struct Odometry {
  float forward = 0;  // mm
  float left = 0;     // mm
  float turn = 0;     // rad, anticlockwise

  Odometry& operator+=(const Odometry& o) {
    forward += o.forward;
    left += o.left;
    turn += o.turn;
    return *this;
  }
};
