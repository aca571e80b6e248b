// The blackboard (architecture.md): the only place runswift's threads meet. Each section has
// exactly one writing thread (checked by Section) and readers take consistent snapshots.
// A section's comment names its writer. The payloads are plain data in header-only type
// targets (blackboard/CMakeLists.txt), so this header links no subsystem's code; a module
// takes only the sections it reads (const Section<T>&, or a pointer when optional) and writes
// (Section<T>&), never the whole Blackboard (MotionAdapter, PerceptionAdapter,
// GameControllerReceiver).
#pragma once

#include "blackboard/Section.hpp"
#include "gamecontroller/GameInfo.hpp"
#include "perception/PerceptionBlackboard.hpp"
#include "perception/localisation/LocalisationTypes.hpp"
#include "receiver/TeamData.hpp"
#include "transmitter/OwnState.hpp"
#include "types/BehaviourBlackboard.hpp"
#include "types/ButtonPresses.hpp"
#include "types/MotionBlackboard.hpp"

struct Blackboard {
  Section<MotionBlackboard> motion{"motion"};  // Motion, every DCM cycle (§6.3)
  Section<ButtonPresses> buttons{"buttons"};  // Motion, on each chest gesture libagent passes on
  Section<PerceptionBlackboard> perception{"perception"};  // Perception, every cycle (§4.3-4.15)
  Section<BehaviourBlackboard> behaviour{"behaviour"};  // Perception (behaviour's output, §3.3)
  Section<loc::LocalisationState> localisation{"localisation"};  // Perception (chapter 5)
  Section<OwnState> own{"own"};                  // Perception: what we tell the team (§3.4.2)
  Section<gc::GameInfo> game{"game"};            // GameController thread (§3.4.1)
  Section<teamcomm::TeamData> team{"team"};      // Nao Receiver thread (§3.4.2)
};
