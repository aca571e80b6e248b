#include "block/Futex.hpp"

#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <climits>
#include <ctime>

namespace agentblock {

static_assert(sizeof(std::atomic<std::uint32_t>) == sizeof(std::uint32_t));

void futexWait(std::atomic<std::uint32_t>& word, std::uint32_t expected, std::int64_t timeoutUs) {
  if (timeoutUs <= 0) return;
  timespec rel{};
  rel.tv_sec = timeoutUs / 1'000'000;
  rel.tv_nsec = (timeoutUs % 1'000'000) * 1000;
  // FUTEX_WAIT without FUTEX_PRIVATE_FLAG: the word is in memory shared between processes.
  syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), FUTEX_WAIT, expected, &rel, nullptr, 0);
}

void futexWakeAll(std::atomic<std::uint32_t>& word) {
  syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), FUTEX_WAKE, INT_MAX, nullptr, nullptr, 0);
}

}  // namespace agentblock
