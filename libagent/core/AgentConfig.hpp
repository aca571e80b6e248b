// Everything an Agent can be told, with its defaults in one place. Numbers from the report
// (§3.1.1, §6.13) and its code release (digest §3.2: MAX_SKIPS 50, MAX_CLICK_INTERVAL 18,
// shutdown hold 300 cycles) are marked; the rest are this implementation's choices.
#pragma once

#include <cstdint>
#include <string>

#include "block/BlockNames.hpp"
#include "core/ProgramOptionsFwd.hpp"

namespace libagent {

struct AgentConfig {
  agentblock::BlockNames names;  // digest §1.3.1: /libagent-memory, /libagent-semaphore
  float cycleSeconds = 0.01f;    // the DCM cycle (§3.1.1: 10 ms)

  // Safety stop (§3.1.1; [C] MAX_SKIPS 50 = 0.5 s).
  int maxSkips = 50;                 // consecutive pre-cycles without a new runswift command
  float sitMinSeconds = 2.0f;        // the sit takes at least this long ...
  float sitVelocityFraction = 0.25f; // ... and no joint moves faster than this x its limit
  float sitStiffness = 0.6f;         // held while sitting
  float relaxSeconds = 1.0f;         // then stiffness ramps down over this time ...
  // ... to this on the joints with no end stop to rest on (hips, ankle rolls; SafetySit.hpp),
  // held until runswift is back or 2 clicks make the robot limp: no limp crouch stays up (the
  // simulator, issue 4). 0: end limp everywhere.
  float sitHoldStiffness = 0.3f;

  // Chest button (§6.13: clicks end after 180 ms of release; [C] 300 cycles hold = 3 s).
  int clickIntervalCycles = 18;
  int holdCycles = 300;

  // Warnings (§3.1.1: joints over 70 °C; current is limited from 75 °C).
  float hotJointC = 70.0f;
  float hotHysteresisC = 5.0f;     // a joint warns again only after cooling below 65 °C
  float lowBattery = 0.20f;        // charge 0..1
  float batteryHysteresis = 0.05f;
};

// Throws std::invalid_argument naming the key when a value is out of range.
void validate(const AgentConfig& c);

// Keys "agent.*", each with its default and help.
void addAgentOptions(boost::program_options::options_description& desc);
AgentConfig agentConfig(const boost::program_options::variables_map& vm);

}  // namespace libagent
