// libagent's side of the block (§3.1.1): creates the shared memory and the semaphore, publishes
// one sensor frame per DCM cycle and takes runswift's newest commands.
//
// Creating: a block left behind by a libagent that died (NaoQi crashed) is replaced; a block
// whose libagent is alive (it holds the agent lock byte) is not, and the constructor says which
// pid serves it. Destroying unlinks both names if they still refer to this block.
// Not thread-safe: one DCM thread calls everything.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>

#include "block/AgentBlock.hpp"
#include "block/BlockNames.hpp"
#include "block/SharedFile.hpp"

namespace agentblock {

struct Hello {
  std::uint32_t count = 0;
  std::uint32_t layoutVersion = 0;
  std::uint32_t blockSize = 0;
  std::int32_t pid = 0;
};

class AgentEndpoint {
 public:
  // Throws std::invalid_argument for a bad name and std::runtime_error (with the reason and the
  // name) when the block or the semaphore cannot be created.
  explicit AgentEndpoint(const BlockNames& names);
  ~AgentEndpoint();
  AgentEndpoint(const AgentEndpoint&) = delete;
  AgentEndpoint& operator=(const AgentEndpoint&) = delete;

  // Fill sensorSlot(), then publishSensors(): publishes it, stamps publishedNs and posts the
  // semaphore (at most one pending post: runswift always takes the newest frame anyway).
  SensorFrame& sensorSlot() { return block_->sensors.writeSlot(); }
  void publishSensors();

  // The newest command frame published since the last call, or nullptr. The pointer is valid
  // until the next call.
  const CommandFrame* takeCommands();
  // Blocks until runswift has published a command frame not yet taken, or timeoutUs passes.
  bool waitForCommands(std::int64_t timeoutUs);

  Hello hello() const;
  // The pid the block's header names as the lock holder: written by runswift, so only a claim
  // (it may be stale, 0, -1 or any process). Never signal it; use lockHolderPid().
  std::int32_t ownerPid() const { return block_->header.ownerPid.load(std::memory_order_acquire); }
  // ownerPid() if that process really holds the runswift lock on this block right now
  // (processHoldsLockByte), else 0. Costs a scan of its /proc/<pid>/fdinfo.
  pid_t lockHolderPid() const;
  // The same, re-checked only when the claim changes or every 100th call: for status(), which
  // hosts call every cycle. Never the basis of a signal.
  pid_t lockHolderPidCached() const;
  // Whether a runswift holds the runswift lock right now (a live process: a dead one's lock is
  // gone). Costs one fcntl().
  bool runswiftAttached() const;
  std::uint64_t runswiftLastRead() const {
    return block_->runswiftLastRead.load(std::memory_order_acquire);
  }

  const BlockNames& names() const { return names_; }
  Block& block() { return *block_; }

 private:
  BlockNames names_;
  UniqueFd fd_;
  Mapping map_;
  NamedSemaphore sem_;
  Block* block_ = nullptr;
  ino_t inode_ = 0;
  mutable std::int32_t cachedClaim_ = 0;
  mutable pid_t cachedHolder_ = 0;
  mutable unsigned cachedUses_ = 0;
};

}  // namespace agentblock
