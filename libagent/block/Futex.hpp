// Blocking on a 32-bit word in shared memory (Linux futex, process-shared: C++20's
// std::atomic::wait uses private futexes in libstdc++, which do not work across processes).
// A lockstep host waits on the commands' triple-buffer state for runswift's next command.
#pragma once

#include <atomic>
#include <cstdint>

namespace agentblock {

// Sleeps while `word` still holds `expected`, at most timeoutUs; returns on a wake-up, a change,
// a signal or the timeout (callers re-check their condition).
void futexWait(std::atomic<std::uint32_t>& word, std::uint32_t expected, std::int64_t timeoutUs);
void futexWakeAll(std::atomic<std::uint32_t>& word);

}  // namespace agentblock
