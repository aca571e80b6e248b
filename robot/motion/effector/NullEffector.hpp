// NullEffector: drops every command (offline runs, vision replay). It only counts them, so a
// run can report that Motion produced commands.
#pragma once

#include <cstdint>

#include "motion/effector/Effector.hpp"

class NullEffector : public Effector {
 public:
  void actuate(const JointValues&, const ActionCommand::LED&) override { ++count_; }
  std::uint64_t count() const { return count_; }

 private:
  std::uint64_t count_ = 0;
};
