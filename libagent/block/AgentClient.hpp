// runswift's side of the block (§3.1.2, §6.3.2, §6.3.4). One AgentClient per runswift process;
// AgentTouch and AgentEffector share it.
//
// Attaching, in this order, so that every refusal is explained on both sides:
//   1. open the block (missing: libagent is not running, or uses other names);
//   2. check the magic (not a libagent block, or libagent still initialising);
//   3. write our hello (pid, layout version, size) into the frozen header;
//   4. compare layouts: on a mismatch refuse (libagent sees the hello and refuses too);
//   5. take the runswift lock (an OFD lock on byte 1 of the block's file): held by another
//      live runswift -> refuse naming its pid. A runswift that died, even by SIGKILL, holds
//      nothing: the kernel dropped its lock with its descriptors.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "block/AgentBlock.hpp"
#include "block/BlockNames.hpp"
#include "block/SharedFile.hpp"

namespace agentblock {

struct AgentClientConfig {
  BlockNames names;
  std::int64_t timeoutMs = 1000;  // no sensor frame for this long: libagent is gone
  bool requestControl = true;     // command frames ask libagent for control of the joints
};

// Why runswift could not attach (missing block, layout mismatch, another runswift attached).
class AgentRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// The block's runswift lock is held by another live runswift.
class AgentBusy : public AgentRefused {
 public:
  using AgentRefused::AgentRefused;
};
// No sensor frame within the timeout: libagent stopped (NaoQi died) or replaced the block.
class AgentTimeout : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class AgentClient {
 public:
  explicit AgentClient(const AgentClientConfig& config);  // throws AgentRefused
  ~AgentClient();
  AgentClient(const AgentClient&) = delete;
  AgentClient& operator=(const AgentClient&) = delete;

  // Blocks on the semaphore until a sensor frame newer than the last one taken is there and
  // returns the newest (frames published meanwhile are skipped, never queued). The reference
  // is valid until the next call. Throws AgentTimeout.
  const SensorFrame& waitForFrame();
  std::uint64_t lastReadSequence() const { return lastRead_; }
  // The frame the newest waitForFrame() returned (valid until the next call).
  const SensorFrame& lastFrame() const { return block_->sensors.readSlot(); }

  // Fill commandSlot(), then publishCommands() (stamps sequence, basedOnSequence, writtenNs,
  // flags and pid, publishes and wakes a lockstep host).
  CommandFrame& commandSlot() { return block_->commands.writeSlot(); }
  void publishCommands();

  const AgentClientConfig& config() const { return config_; }

  // Whether the libagent this client attached to is gone for good (issue 20: NaoQi or the
  // simulator restarted): it no longer holds its lock on the block (it died or closed it), or
  // the name now names another block (a new libagent made one) or none. A new AgentClient then
  // attaches to the new block. Costs an fcntl() and an shm_open().
  bool replaced() const;
  std::int32_t agentPid() const { return block_->header.agentPid.load(std::memory_order_relaxed); }

 private:
  AgentClientConfig config_;
  UniqueFd fd_;
  Mapping map_;
  NamedSemaphore sem_;
  Block* block_ = nullptr;
  std::uint64_t lastRead_ = 0;
  std::uint64_t commandsWritten_ = 0;
};

}  // namespace agentblock
