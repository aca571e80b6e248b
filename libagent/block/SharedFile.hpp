// Small RAII pieces for the POSIX objects behind the block: the shared-memory file descriptor,
// its mapping, the named semaphore, and open-file-description (OFD) locks on single bytes.
//
// Why OFD locks (fcntl F_OFD_SETLK) and not a pthread mutex in the block: the kernel releases
// an OFD lock when the last descriptor of its open file description is closed, which includes
// the holder being SIGKILLed, so a crashed runswift can never block the next one. Unlike classic
// POSIX record locks they conflict between two descriptors of the same process too (so an
// in-process test sees the same refusal a second process would), and F_OFD_GETLK lets libagent
// ask "is a runswift attached?" without taking the lock (no window where a runswift starting at
// that moment would be refused).
#pragma once

#include <semaphore.h>
#include <sys/types.h>

#include <cstddef>
#include <string>

namespace agentblock {

class UniqueFd {
 public:
  UniqueFd() = default;
  explicit UniqueFd(int fd) : fd_(fd) {}
  ~UniqueFd();
  UniqueFd(UniqueFd&& o) noexcept : fd_(o.release()) {}
  UniqueFd& operator=(UniqueFd&& o) noexcept;
  UniqueFd(const UniqueFd&) = delete;
  UniqueFd& operator=(const UniqueFd&) = delete;
  int get() const { return fd_; }
  int release() { int f = fd_; fd_ = -1; return f; }
  explicit operator bool() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

class Mapping {
 public:
  Mapping() = default;
  Mapping(int fd, std::size_t size, const std::string& what);  // PROT_READ|WRITE, MAP_SHARED
  ~Mapping();
  Mapping(Mapping&& o) noexcept : addr_(o.addr_), size_(o.size_) { o.addr_ = nullptr; o.size_ = 0; }
  Mapping& operator=(Mapping&& o) noexcept;
  Mapping(const Mapping&) = delete;
  Mapping& operator=(const Mapping&) = delete;
  void* get() const { return addr_; }
  std::size_t size() const { return size_; }

 private:
  void* addr_ = nullptr;
  std::size_t size_ = 0;
};

class NamedSemaphore {
 public:
  NamedSemaphore() = default;
  explicit NamedSemaphore(sem_t* s) : sem_(s) {}
  ~NamedSemaphore();
  NamedSemaphore(NamedSemaphore&& o) noexcept : sem_(o.sem_) { o.sem_ = nullptr; }
  NamedSemaphore& operator=(NamedSemaphore&& o) noexcept;
  NamedSemaphore(const NamedSemaphore&) = delete;
  NamedSemaphore& operator=(const NamedSemaphore&) = delete;
  sem_t* get() const { return sem_; }

 private:
  sem_t* sem_ = nullptr;
};

// Tries to take a write lock on byte `byte` of `fd` without blocking; false if another open
// file description holds it.
bool tryLockByte(int fd, long byte);
// Whether some other open file description holds a lock on byte `byte` (takes nothing).
bool byteLockedByOther(int fd, long byte);

// Whether process `pid` (> 0) holds an OFD lock covering byte `byte` of the file `fd` refers
// to, as /proc/<pid>/fdinfo/* shows it. F_OFD_GETLK cannot say who holds a lock (it reports
// l_pid -1), and a pid read from the shared block is only a claim: libagent signals a pid only
// after this check (issue 20: a pid of -1 or 0 made "kill {pid}" signal every process or its
// own group). False for pid <= 0, an unreadable /proc entry (another user's process) or any
// doubt.
bool processHoldsLockByte(pid_t pid, int fd, long byte);

// strerror(errno) as a std::string, prefixed with what failed.
std::string errnoText(const std::string& what);

}  // namespace agentblock
