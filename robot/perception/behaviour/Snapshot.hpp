// Builds behaviour's Snapshot from the blackboard sections Perception has read this cycle
// (the stage's explicit inputs; see BehaviourSnapshot.hpp for what each part is).
#pragma once

#include "blackboard/Blackboard.hpp"
#include "perception/behaviour/BehaviourSnapshot.hpp"

namespace behaviour {

struct SnapshotInputs {
  const MotionBlackboard* motion = nullptr;
  const PerceptionBlackboard* perception = nullptr;
  bool newFrame = false;
  const loc::LocalisationState* localisation = nullptr;
  const gc::GameInfo* game = nullptr;
  const teamcomm::TeamData* team = nullptr;
  const ButtonPresses* buttons = nullptr;
  const ActionCommand::All* lastCommand = nullptr;
  int playerNumber = 0, teamNumber = 0;
  rstime::Microseconds teamClockNowUs = 0;  // the injected clock (utils/Clock.hpp): the receiver stamps with it
};

// Fills `out` in place (a Snapshot is a few kB; Perception keeps one).
void fillSnapshot(const SnapshotInputs& in, Snapshot& out);

}  // namespace behaviour
