// The Touch of a robot and of the simulator (§6.3.2): sensor frames from libagent's shared
// block. read() waits on libagent's semaphore, so the Motion thread ticks once per DCM cycle
// (libagent is its clock), and always returns the newest frame; frames it was too slow for are
// skipped and reported in TouchFrame::missedFrames, never queued.
//
// Buttons and "standing" arrive as counters in the block, so a read that skipped frames still
// sees each passed-on chest click and each "stiffness was just enabled" exactly once.
//
//   auto client = std::make_shared<agentblock::AgentClient>(agentConnectionConfig(vm));
//   AgentTouch touch(client);  AgentEffector effector(client);
//
// One AgentClient per process: it holds the runswift lock, so a second one (or a second
// runswift) is refused. If Motion's module is rebuilt after a crash, reuse the client.
#pragma once

#include <cstdint>
#include <memory>

#include "block/AgentClient.hpp"
#include "motion/touch/Touch.hpp"
#include "utils/ProgramOptionsFwd.hpp"

class AgentTouch final : public Touch {
 public:
  explicit AgentTouch(std::shared_ptr<agentblock::AgentClient> client);
  // Throws agentblock::AgentTimeout when libagent sends nothing for the client's timeout.
  TouchFrame read() override;

  std::uint64_t totalMissed() const { return totalMissed_; }

 private:
  std::shared_ptr<agentblock::AgentClient> client_;
  bool first_ = true;
  std::uint64_t lastSequence_ = 0;
  std::uint64_t lastClicks_ = 0;
  std::uint64_t lastStanding_ = 0;
  std::uint64_t totalMissed_ = 0;
};

// Keys agent.shm_name, agent.sem_name (the same keys libagent reads) and agent.timeout_ms.
void addAgentConnectionOptions(boost::program_options::options_description& desc);
agentblock::AgentClientConfig agentConnectionConfig(const boost::program_options::variables_map& vm);
