// The names of the shared-memory block and of its semaphore (digest §1.3.1: /libagent-memory
// and /libagent-semaphore). They are settable so that the simulator can serve one robot per
// pair of names and tests can run side by side with a unique suffix each.
#pragma once

#include <string>
#include <string_view>

namespace agentblock {

struct BlockNames {
  std::string shm = "/libagent-memory";
  std::string sem = "/libagent-semaphore";
};

// Throws std::invalid_argument naming `what` when `name` is not a portable POSIX IPC name:
// a leading '/', no other '/', 2..250 characters.
void checkName(std::string_view what, const std::string& name);
inline void checkNames(const BlockNames& n) {
  checkName("shared-memory name", n.shm);
  checkName("semaphore name", n.sem);
}

}  // namespace agentblock
