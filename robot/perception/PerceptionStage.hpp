// The Perception thread is a fixed sequence of stages (architecture.md; §3.1.2: camera ->
// kinematics -> vision -> localisation -> behaviour), each an object whose constructor names
// the blackboard sections it reads and the one it writes, and whose comment names the fields of
// the PerceptionCycle it reads and fills. PerceptionAdapter runs the stages it is given in order
// once per cycle; a stage left out (perception/PerceptionStages.hpp, makePerceptionStages) leaves
// its fields as they were, so a stage is added or switched off without touching the others.
#pragma once

#include <cstdint>
#include <optional>

#include "gamecontroller/GameInfo.hpp"
#include "perception/PerceptionBlackboard.hpp"
#include "perception/localisation/LocalisationTypes.hpp"
#include "perception/vision/camera/Camera.hpp"
#include "receiver/TeamData.hpp"
#include "types/ActionCommand.hpp"
#include "types/ButtonPresses.hpp"
#include "types/MotionBlackboard.hpp"
#include "utils/time.hpp"

// What one cycle's stages hand on to the next. It lives in the adapter, so what a stage does not
// refill this cycle keeps its last value (vision's detections between frames, the localisation
// state the filters update in place).
struct PerceptionCycle {
  // The adapter, at the start of each cycle.
  vision::CameraFrame frame;   // this cycle's frame (none without a camera); pixels valid all cycle
  MotionBlackboard motion{};   // the motion section as this cycle read it
  // Kinematics: perception.geometry. Vision: perception.vision and .frames, newFrame.
  PerceptionBlackboard perception{};
  bool newFrame = false;       // vision (or perfect perception) ran on `frame`
  // TeamAndGame: the other threads' sections as this cycle read them; nowUs on the injected clock.
  teamcomm::TeamData team{};
  gc::GameInfo game{};
  rstime::Microseconds nowUs = 0;
  // Localisation.
  loc::LocalisationState localisation{};
  // Behaviour: the command Motion executes, the camera to stream next (none: leave it).
  ActionCommand::All request{};
  std::optional<kinematics::Camera> selectCamera;
};

class PerceptionStage {
 public:
  virtual ~PerceptionStage() = default;
  // Once, when the module is (re)built: a stage that publishes a running count takes it up from
  // its section (a Perception module rebuilt after a crash continues the counts).
  virtual void resume(PerceptionCycle&) {}
  virtual void run(PerceptionCycle& cycle) = 0;
  virtual const char* name() const = 0;
};
