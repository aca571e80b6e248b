// The motion section's payload (written by Motion every DCM cycle, §6.3): the newest sensor
// frame and the last cycles' joint angles, what Motion is doing and how far it has moved. Plain data, header-only (rs_types), so
// every reader sees it without linking Motion.
#pragma once

#include <cstdint>

#include "types/ActionCommand.hpp"
#include "types/JointHistory.hpp"
#include "types/Odometry.hpp"
#include "types/SensorValues.hpp"

struct MotionBlackboard {
  SensorValues sensors{};
  std::int64_t sensorTimestamp = 0;  // us, rstime::Microseconds (types/ includes only types/)
  std::uint64_t ticks = 0;
  std::uint64_t missedFrames = 0;  // DCM cycles Motion did not see, in total
  // The action Motion ran this tick: behaviour's request, or the fall guard's DEAD, GETUP_FRONT
  // or GETUP_BACK while it has the body (§7.4).
  ActionCommand::Body::ActionType activeAction = ActionCommand::Body::NONE;
  Odometry odometry{};  // accumulated since start
  JointHistory jointHistory{};  // the last kSize cycles' joint angles, for a frame's kinematics
};
