// What Perception hands out at the end of every cycle, for whoever records or streams it (the
// Recorder, the Off-Nao transmitter's frame slot), and the Off-Nao remote control's hook into
// behaviour's command (steer). A tap runs on the Perception thread, so it must never block: it
// copies what it wants or drops it and counts (issue 18).
#pragma once

#include <memory>
#include <vector>

#include "blackboard/Blackboard.hpp"
#include "perception/vision/camera/Camera.hpp"

namespace recording {

struct PerceptionTick {
  const vision::CameraFrame& frame;  // pixels valid during the call (none without a camera)
  bool newFrame;                     // vision (or perfect perception) ran on it
  const MotionBlackboard& motion;    // Motion's section as this cycle read it
  const PerceptionBlackboard& perception;
  const loc::LocalisationState& localisation;
  const ActionCommand::All& action;  // behaviour's request this cycle
  const gc::GameInfo& game;
  const teamcomm::TeamData& team;     // the team section as this cycle read it
  rstime::Microseconds teamNowUs;     // the injected clock's time the cycle aged it by
};

class PerceptionTap {
 public:
  virtual ~PerceptionTap() = default;
  virtual void perceptionTick(const PerceptionTick& t) = 0;
  // The one hook that changes what Perception hands on: called with behaviour's command just
  // before it goes to Motion through the blackboard, with this cycle's game state. Only the
  // Off-Nao remote control (transmitter/RemoteControl.hpp) replaces anything; taps leave it.
  virtual void steer(ActionCommand::All& command, const gc::GameInfo& game) {
    (void)command;
    (void)game;
  }
};

// Where a replay's Perception takes the team and game from (issue 18): the team-mates' data and
// the GameController's state recorded with each frame, handed to behaviour and localisation in
// place of what the receiver threads hear now, so a replay decides on what the robot heard then.
// Called on the Perception thread after the camera's read() of the cycle's frame.
class RecordedInputs {
 public:
  virtual ~RecordedInputs() = default;
  // False when the recording has none for this frame (a 1.0 file has no team; a perception
  // record dropped by a full queue): the caller keeps what it had.
  virtual bool teamAndGame(teamcomm::TeamData& team, gc::GameInfo& game, rstime::Microseconds& nowUs) const = 0;
};

// Several taps as one.
class TapList final : public PerceptionTap {
 public:
  void add(std::shared_ptr<PerceptionTap> t) {
    if (t) taps_.push_back(std::move(t));
  }
  bool empty() const { return taps_.empty(); }
  void perceptionTick(const PerceptionTick& t) override {
    for (const auto& tap : taps_) tap->perceptionTick(t);
  }
  void steer(ActionCommand::All& command, const gc::GameInfo& game) override {
    for (const auto& tap : taps_) tap->steer(command, game);
  }

 private:
  std::vector<std::shared_ptr<PerceptionTap>> taps_;
};

}  // namespace recording
