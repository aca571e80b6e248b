// DistributedGenerator (§6.3.3): one generator per body action. When behaviour asks for a
// different action, the running generator is asked to stop and the switch happens once it
// reports inactive (a walk finishes its step); an action of higher priority switches at once
// (a get-up kills a walk); two actions one generator serves (FAST and WALK) change without
// a stop. NONE keeps whatever is running. An action with no generator in
// this build falls back to STAND, and says so once in the log.
// The HeadGenerator overrides the head unless the body generator uses the head.
#pragma once

#include "motion/walk/WalkConfig.hpp"

#include <array>
#include <memory>

#include "motion/generator/Generator.hpp"
#include "motion/generator/HeadGenerator.hpp"

class DistributedGenerator : public Generator {
 public:
  using ActionType = ActionCommand::Body::ActionType;
  DistributedGenerator();

  // Installs the generator of one action; `usesHead` stops the HeadGenerator overriding it.
  void set(ActionType action, std::shared_ptr<Generator> g, bool usesHead = false);

  JointValues makeJoints(const ActionCommand::All& request, const SensorValues& sensors,
                         Odometry& odometry) override;
  bool isActive() const override;
  void stop() override;
  void reset() override;
  ActionType current() const { return current_; }

 private:
  struct Slot {
    std::shared_ptr<Generator> generator;
    bool usesHead = false;
  };
  ActionType resolve(ActionType wanted);
  void switchTo(ActionType a);

  std::array<Slot, ActionCommand::Body::NUMBER_OF_ACTION_TYPES> slots_{};
  std::array<bool, ActionCommand::Body::NUMBER_OF_ACTION_TYPES> warned_{};
  ActionType current_ = ActionCommand::Body::DEAD;
  HeadGenerator head_;
};

// The generator tree the Motion thread runs in this build: DEAD, STAND, INITIAL,
// REF_PICKUP, and the .pos actions found in `posDirectory` (getupFront.pos, getupBack.pos,
// goalieSit.pos), behind the FallGuardGenerator (falls go limp and trigger the get-ups, §7.4),
// wrapped in a ClippedGenerator; and the walks and kicks of `walks` (walk/WalkGenerators.hpp).
std::unique_ptr<Generator> makeStandardGenerators(const std::string& posDirectory,
                                                  const walk::WalkConfig& walks = {});
