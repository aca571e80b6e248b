// The blackboard (architecture.md): the only place runswift's threads meet. Each section has
// exactly one writing thread (checked by Section) and readers take consistent snapshots.
// A section's comment names its writer.
#pragma once

#include <cstdint>

#include "blackboard/Section.hpp"
#include "gamecontroller/GameInfo.hpp"
#include "perception/kinematics/Kinematics.hpp"
#include "perception/localisation/LocalisationTypes.hpp"
#include "perception/vision/VisionTypes.hpp"
#include "receiver/TeamData.hpp"
#include "transmitter/OwnState.hpp"
#include "types/ActionCommand.hpp"
#include "types/ButtonPresses.hpp"
#include "types/Odometry.hpp"
#include "types/SensorValues.hpp"
#include "utils/time.hpp"

// Written by Motion, every DCM cycle.
struct MotionBlackboard {
  SensorValues sensors{};
  rstime::Microseconds sensorTimestamp = 0;
  std::uint64_t ticks = 0;
  std::uint64_t missedFrames = 0;  // DCM cycles Motion did not see, in total
  ActionCommand::Body::ActionType activeAction = ActionCommand::Body::NONE;
  Odometry odometry{};  // accumulated since start
};

// Written by Perception, every perception cycle: where the body and cameras are (§4.3) and
// what vision saw in the newest frame (§4.8-4.15), robot-relative.
struct PerceptionBlackboard {
  kinematics::RobotGeometry geometry{};
  vision::VisionFrame vision{};
  std::uint64_t cycles = 0;
  std::uint64_t frames = 0;  // camera frames processed
};

// Written by Perception (behaviour's output), every perception cycle.
struct BehaviourBlackboard {
  ActionCommand::All request{};
  std::uint64_t cycles = 0;
};

struct Blackboard {
  Section<MotionBlackboard> motion{"motion"};
  Section<ButtonPresses> buttons{"buttons"};  // Motion, on each chest gesture libagent passes on
  Section<PerceptionBlackboard> perception{"perception"};
  Section<BehaviourBlackboard> behaviour{"behaviour"};
  Section<loc::LocalisationState> localisation{"localisation"};  // Perception (chapter 5)
  Section<OwnState> own{"own"};                  // Perception: what we tell the team (§3.4.2)
  Section<gc::GameInfo> game{"game"};            // GameController thread (§3.4.1)
  Section<teamcomm::TeamData> team{"team"};      // Nao Receiver thread (§3.4.2)
};
