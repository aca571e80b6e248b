// The shared-memory block between libagent and runswift (§3.1, §3.1.1; digest §1.3.1).
//
//   BlockHeader        fixed layout in every version: magic, layout version, size, the
//                      attaching runswift's "hello" and the pid holding the runswift lock
//   sensors            libagent -> runswift, one frame per DCM cycle (triple buffer)
//   commands           runswift -> libagent, joint and LED commands (triple buffer)
//   runswiftLastRead   the newest sensor sequence runswift has taken
//
// Who writes what: libagent creates and initialises the block and is the only writer of the
// sensors side and of the header's first fields; runswift writes the hello, the owner pid, the
// commands and runswiftLastRead. Nothing in the block is a lock: mutual exclusion between two
// runswifts is an OFD file lock on the shared-memory file itself (see AgentClient.hpp), which the
// kernel drops when the holder dies, however it dies.
//
// Change anything below the header and you must bump kLayoutVersion: a libagent and a runswift
// built from different sources then refuse each other and both say why (LayoutCheck.hpp).
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "block/TripleBuffer.hpp"
#include "types/ActionCommand.hpp"
#include "types/JointValues.hpp"
#include "types/SensorValues.hpp"

namespace agentblock {

// "RSAGENT1" read as a little-endian integer.
inline constexpr std::uint64_t kMagic = 0x31544e4547415352ULL;
inline constexpr std::uint32_t kLayoutVersion = 1;

// The OFD lock byte ranges on the shared-memory file.
inline constexpr long kAgentLockByte = 0;     // held by the libagent serving the block
inline constexpr long kRunswiftLockByte = 1;  // held by the one runswift attached to it

// Never reorder or resize these fields: every version of both programs must be able to read
// them, or a mismatch could not be reported.
struct BlockHeader {
  std::atomic<std::uint64_t> magic;          // written last by libagent (release)
  std::atomic<std::uint32_t> layoutVersion;  // libagent's kLayoutVersion
  std::atomic<std::uint32_t> blockSize;      // libagent's sizeof(Block)
  std::atomic<std::int32_t> agentPid;
  // The hello of the newest runswift to attach, written before it checks the layout, so that
  // a libagent can refuse a runswift of another version and say why. helloCount is bumped
  // after the other three fields (release).
  std::atomic<std::uint32_t> helloCount;
  std::atomic<std::uint32_t> helloLayoutVersion;
  std::atomic<std::uint32_t> helloBlockSize;
  std::atomic<std::int32_t> helloPid;
  // The runswift that holds the runswift lock (set after it got the lock; stale after it died,
  // which is harmless: the lock, not this field, decides who is attached).
  std::atomic<std::int32_t> ownerPid;
  std::uint32_t reserved[6];
};
static_assert(sizeof(BlockHeader) == 64, "the header layout is frozen");
static_assert(std::atomic<std::uint32_t>::is_always_lock_free &&
                  std::atomic<std::uint64_t>::is_always_lock_free,
              "shared-memory atomics must be lock-free to work across processes");

// One DCM cycle's sensors as libagent publishes them.
struct SensorFrame {
  SensorValues sensors;
  std::int64_t timestampUs = 0;    // the DCM cycle's time, monotonic clock (block/BlockClock.hpp)
  std::uint64_t sequence = 0;      // DCM cycle number, 1 for the first published frame
  std::uint64_t publishedNs = 0;   // CLOCK_MONOTONIC ns when libagent published it (latency)
  // Chest clicks libagent did not consume (§6.13): how many so far and the newest one's
  // length, so that a reader that skipped frames still sees every click exactly once.
  std::uint64_t clickSequence = 0;
  std::uint64_t standingSequence = 0;  // bumped when libagent hands control (back) to runswift
  std::uint8_t lastClicks = 0;
  std::uint8_t agentMode = 0;  // libagent::AgentMode, for runswift's information
  std::uint8_t headLimp = 0;
  std::uint8_t pad[5] = {};
};

inline constexpr std::uint32_t kRequestControl = 1u;  // CommandFrame::flags

// What runswift asks for, written once per Motion tick (§6.3.4).
struct CommandFrame {
  JointValues joints;
  ActionCommand::LED leds;
  std::uint64_t sequence = 0;         // runswift's write count
  std::uint64_t basedOnSequence = 0;  // the newest sensor frame runswift had taken
  std::uint64_t writtenNs = 0;        // CLOCK_MONOTONIC ns when it was published (latency)
  std::uint32_t flags = 0;            // kRequestControl: runswift wants to drive the joints
  std::int32_t writerPid = 0;
};

struct Block {
  BlockHeader header;
  alignas(64) TripleBuffer<SensorFrame> sensors;
  alignas(64) TripleBuffer<CommandFrame> commands;
  alignas(64) std::atomic<std::uint64_t> runswiftLastRead{0};
};

static_assert(std::is_standard_layout_v<BlockHeader>);
static_assert(offsetof(Block, header) == 0);
static_assert(sizeof(Block) < (1u << 31), "blockSize must fit the header field");

}  // namespace agentblock
