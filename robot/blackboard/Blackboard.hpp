// The blackboard (architecture.md): the only place runswift's threads meet. Each section has
// exactly one writing thread (checked by Section) and readers take consistent snapshots.
// A section's comment names its writer.
#pragma once

#include <cstdint>

#include "blackboard/Section.hpp"
#include "types/ActionCommand.hpp"
#include "types/ButtonPresses.hpp"
#include "types/Odometry.hpp"
#include "types/SensorValues.hpp"
#include "utils/time.hpp"

// Written by Motion, every DCM cycle.
struct MotionBlackboard {
  SensorValues sensors{};
  ButtonPresses buttons{};  // clicks libagent passed on this cycle
  rstime::Microseconds sensorTimestamp = 0;
  std::uint64_t ticks = 0;
  std::uint64_t missedFrames = 0;  // DCM cycles Motion did not see, in total
  ActionCommand::Body::ActionType activeAction = ActionCommand::Body::NONE;
  Odometry odometry{};  // accumulated since start
};

// Written by Perception (behaviour's output), every perception cycle.
struct BehaviourBlackboard {
  ActionCommand::All request{};
  std::uint64_t cycles = 0;
};

struct Blackboard {
  Section<MotionBlackboard> motion{"motion"};
  Section<BehaviourBlackboard> behaviour{"behaviour"};
};
