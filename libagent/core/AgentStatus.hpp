// What an Agent reports about itself: its mode (shown on the chest LED, §3.1.1) and counters of
// everything it refused or corrected. Plain data, safe to copy across the dlopen() boundary.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace libagent {

enum class AgentMode : std::uint8_t {
  NoContact,  // no runswift in control (boot, or after the safety sit): limp, chest red
  Runswift,   // runswift's commands are forwarded (after checks): chest as runswift sets it
  Limp,       // made limp by the user (2 clicks): chest blinks green
  SafetySit,  // runswift missed agent.max_skips cycles: sitting down, relaxing, then holding the
              // crouch (agent.sit_hold_stiffness) until runswift is back or 2 clicks; chest blinks red
};
std::string_view name(AgentMode m);

struct AgentCounters {
  std::uint64_t cycles = 0;             // post-cycles
  std::uint64_t commandsTaken = 0;      // command frames taken from the block (any mode)
  std::uint64_t commandsForwarded = 0;  // pre-cycles that sent runswift's newest command (re-sent while late)
  std::uint64_t missedCycles = 0;       // pre-cycles in Runswift mode without a new command
  std::uint64_t nanDropped = 0;         // joint values that were NaN: previous value held
  std::uint64_t rangeClamped = 0;       // angles outside the joint's range: clamped
  std::uint64_t velocityClamped = 0;    // angle steps faster than the joint's limit: clamped
  std::uint64_t stiffnessClamped = 0;   // stiffness above 1: clamped
  std::uint64_t safetySits = 0;
  std::uint64_t grants = 0;             // control handed (back) to runswift
  std::uint64_t refusedClients = 0;     // runswifts of another block layout
  std::uint64_t ignoredCommands = 0;    // command frames from a runswift that was not accepted
  std::uint64_t passedClicks = 0;       // chest clicks handed to runswift
  std::uint64_t systemCommands = 0;     // commands given to the CommandRunner
  std::uint64_t refusedSignals = 0;     // StopRunswift not run: the block's pid was not the lock holder's
  std::uint64_t warningsSpoken = 0;     // hot joints, low battery, lost contact, refusals
  std::uint64_t internalErrors = 0;     // exceptions caught inside a cycle (should stay 0)
};

struct AgentStatus {
  AgentMode mode = AgentMode::NoContact;
  bool headLimp = false;
  bool sitRelaxing = false;  // SafetySit: the pose is reached, stiffness is ramping down
  std::int32_t runswiftPid = 0;  // the attached runswift, 0 if none
  std::uint64_t sequence = 0;    // the newest published sensor frame
  std::uint64_t lastCommandLatencyNs = 0;  // AgentEffector write -> this pre-cycle's read
  AgentCounters counters;
  std::array<char, 320> lastRefusal{};  // why the newest refused runswift was refused
};

}  // namespace libagent
