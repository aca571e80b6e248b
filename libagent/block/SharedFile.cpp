#include "block/SharedFile.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace agentblock {

UniqueFd::~UniqueFd() {
  if (fd_ >= 0) ::close(fd_);
}

UniqueFd& UniqueFd::operator=(UniqueFd&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.release();
  }
  return *this;
}

Mapping::Mapping(int fd, std::size_t size, const std::string& what) : size_(size) {
  void* p = ::mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  if (p == MAP_FAILED) throw std::runtime_error(errnoText("cannot map " + what));
  addr_ = p;
}

Mapping::~Mapping() {
  if (addr_) ::munmap(addr_, size_);
}

Mapping& Mapping::operator=(Mapping&& o) noexcept {
  if (this != &o) {
    if (addr_) ::munmap(addr_, size_);
    addr_ = o.addr_;
    size_ = o.size_;
    o.addr_ = nullptr;
    o.size_ = 0;
  }
  return *this;
}

NamedSemaphore::~NamedSemaphore() {
  if (sem_) ::sem_close(sem_);
}

NamedSemaphore& NamedSemaphore::operator=(NamedSemaphore&& o) noexcept {
  if (this != &o) {
    if (sem_) ::sem_close(sem_);
    sem_ = o.sem_;
    o.sem_ = nullptr;
  }
  return *this;
}

namespace {
struct flock byteLock(long byte, short type) {
  struct flock fl {};
  fl.l_type = type;
  fl.l_whence = SEEK_SET;
  fl.l_start = byte;
  fl.l_len = 1;
  fl.l_pid = 0;  // must be 0 for OFD locks
  return fl;
}
}  // namespace

bool tryLockByte(int fd, long byte) {
  struct flock fl = byteLock(byte, F_WRLCK);
  if (::fcntl(fd, F_OFD_SETLK, &fl) == 0) return true;
  if (errno == EAGAIN || errno == EACCES) return false;
  throw std::runtime_error(errnoText("cannot lock byte " + std::to_string(byte)));
}

bool byteLockedByOther(int fd, long byte) {
  struct flock fl = byteLock(byte, F_WRLCK);
  if (::fcntl(fd, F_OFD_GETLK, &fl) != 0) return false;
  return fl.l_type != F_UNLCK;
}

std::string errnoText(const std::string& what) {
  const int e = errno;
  return what + ": " + std::strerror(e);
}

}  // namespace agentblock
