// A single-producer, single-consumer triple buffer that lives in shared memory (§3.1: libagent
// and runswift hand frames over "a block of shared memory and a semaphore").
//
// Why one packed state word instead of three indices: each side's slot index and the hand-over
// slot all change in a single compare-and-swap, so the three indices are a permutation of
// {0, 1, 2} at every instant. A process killed at any instruction (SIGKILL mid-write, mid-read)
// therefore leaves a state the next process can continue from: there is no lock to be left
// held and no window in which two indices point at the same slot. The CAS is acq_rel, so the
// hand-over is correct on a multi-core CPU, not only on the uniprocessor Geode of 2010.
//
// The producer writes into writeSlot() and then publish()es it; the consumer take()s the newest
// published slot (older unread ones are simply overwritten: a reader always gets the newest
// frame) and reads readSlot() until its next take().
#pragma once

#include <atomic>
#include <cstdint>
#include <type_traits>

namespace agentblock {

template <typename T>
class TripleBuffer {
  static_assert(std::is_trivially_copyable_v<T>, "frames cross process boundaries as bytes");

 public:
  // bits 0-1: the producer's slot; 2-3: the hand-over ("middle") slot; 4-5: the consumer's
  // slot; bit 6: the middle slot holds a frame the consumer has not taken yet.
  static constexpr std::uint32_t kFresh = 1u << 6;

  static constexpr std::uint32_t back(std::uint32_t s) { return s & 3u; }
  static constexpr std::uint32_t middle(std::uint32_t s) { return (s >> 2) & 3u; }
  static constexpr std::uint32_t front(std::uint32_t s) { return (s >> 4) & 3u; }
  static constexpr std::uint32_t pack(std::uint32_t b, std::uint32_t m, std::uint32_t f,
                                      bool fresh) {
    return b | (m << 2) | (f << 4) | (fresh ? kFresh : 0u);
  }
  // A state is valid when the three indices are a permutation of {0, 1, 2}.
  static constexpr bool valid(std::uint32_t s) {
    const std::uint32_t b = back(s), m = middle(s), f = front(s);
    return (s >> 7) == 0 && b < 3 && m < 3 && f < 3 && b != m && m != f && b != f;
  }

  // Only the creator (libagent) calls this, before anyone else maps the block.
  void init() { state_.store(pack(0, 1, 2, false), std::memory_order_relaxed); }

  // Producer side.
  T& writeSlot() { return slots_[back(state_.load(std::memory_order_relaxed))]; }
  void publish() {
    std::uint32_t s = state_.load(std::memory_order_relaxed);
    // Swap back and middle and mark the middle fresh. Only the consumer races with us and it
    // only ever changes middle/front, so this loop runs at most twice in practice.
    while (!state_.compare_exchange_weak(s, pack(middle(s), back(s), front(s), true),
                                         std::memory_order_acq_rel, std::memory_order_relaxed)) {
    }
  }

  // Consumer side: takes the newest published frame; false if nothing new since the last take.
  bool take() {
    std::uint32_t s = state_.load(std::memory_order_relaxed);
    do {
      if (!(s & kFresh)) return false;
    } while (!state_.compare_exchange_weak(s, pack(back(s), front(s), middle(s), false),
                                           std::memory_order_acq_rel, std::memory_order_relaxed));
    return true;
  }
  const T& readSlot() const { return slots_[front(state_.load(std::memory_order_acquire))]; }

  bool hasFresh() const { return state_.load(std::memory_order_acquire) & kFresh; }
  std::uint32_t state() const { return state_.load(std::memory_order_acquire); }
  // The word a waiter can block on with a futex (it changes on every publish and take).
  std::atomic<std::uint32_t>& stateWord() { return state_; }

 private:
  std::atomic<std::uint32_t> state_{pack(0, 1, 2, false)};
  T slots_[3]{};
};

}  // namespace agentblock
