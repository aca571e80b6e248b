#include "perception/behaviour/BehaviourStage.hpp"

#include "perception/behaviour/PythonBehaviour.hpp"

namespace behaviour {

BehaviourStage::BehaviourStage(const StageSettings& settings, const ActionCommand::Body& defaultBody)
    : settings_(settings), defaultBody_(defaultBody) {
  if (settings_.python)
    python_ = std::make_unique<PythonBehaviour>(settings_.config, settings_.playerNumber, settings_.teamNumber);
}

BehaviourStage::~BehaviourStage() = default;

Request BehaviourStage::tick(SnapshotInputs in) {
  Request r;
  if (!python_) {
    r.command.body = defaultBody_;
    last_ = r.command;
    return r;
  }
  in.lastCommand = &last_;
  in.playerNumber = settings_.playerNumber;
  in.teamNumber = settings_.teamNumber;
  fillSnapshot(in, snapshot_);
  r = python_->tick(snapshot_);
  last_ = r.command;
  return r;
}

}  // namespace behaviour
