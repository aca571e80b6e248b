// The behaviour stage of the Perception thread (§3.1.2, §7.3), after localisation.
// Reads: the motion, perception, localisation, game, team and buttons sections (as copied by
// the adapter this cycle) and its own last command. Writes: the Request the adapter puts on the
// behaviour section (the ActionCommand Motion executes) and the camera it streams next.
//  - With Python (behaviour.skill not none and the folder present): PythonBehaviour.
//  - Without: the default.* action ("what Motion does while behaviour is not running", §3.5)
//    and the camera left as it is.
#pragma once

#include <memory>

#include "perception/behaviour/BehaviourConfig.hpp"
#include "perception/behaviour/Snapshot.hpp"

namespace behaviour {

class PythonBehaviour;

struct StageSettings {
  bool python = false;      // run config's Python skill; false: the default.* action
  BehaviourConfig config{};
  int playerNumber = 0, teamNumber = 0;
};

class BehaviourStage {
 public:
  BehaviourStage(const StageSettings& settings, const ActionCommand::Body& defaultBody);
  ~BehaviourStage();
  BehaviourStage(const BehaviourStage&) = delete;
  BehaviourStage& operator=(const BehaviourStage&) = delete;

  // `in.lastCommand` and the player numbers are filled here.
  Request tick(SnapshotInputs in);
  bool python() const { return python_ != nullptr; }
  const PythonBehaviour* pythonBehaviour() const { return python_.get(); }

 private:
  StageSettings settings_;
  ActionCommand::Body defaultBody_;
  std::unique_ptr<PythonBehaviour> python_;
  Snapshot snapshot_{};
  ActionCommand::All last_{};
};

}  // namespace behaviour
