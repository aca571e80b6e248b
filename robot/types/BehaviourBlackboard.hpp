// The behaviour section's payload (written by Perception, behaviour's output, every perception
// cycle; read by Motion): the ActionCommand Motion executes (§3.3). Plain data, header-only, so
// Motion reads it without seeing any Perception type.
#pragma once

#include <cstdint>

#include "types/ActionCommand.hpp"

struct BehaviourBlackboard {
  ActionCommand::All request{};
  std::uint64_t cycles = 0;
};
