#include "block/SharedFile.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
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

namespace {
// One "lock:" line of /proc/<pid>/fdinfo/<fd>, e.g. "lock:\t1: OFDLCK ADVISORY  WRITE -1 00:1b:2 1 1"
// (fs/locks.c lock_get_status: id, class, kind, mode, pid, major:minor:inode, start, end|EOF).
bool lockLineCovers(const std::string& line, const std::string& devIno, long byte) {
  std::istringstream in(line.substr(5));
  std::string id, cls, kind, mode, pid, file, start, end;
  if (!(in >> id >> cls >> kind >> mode >> pid >> file >> start >> end)) return false;
  if (cls != "OFDLCK" || mode != "WRITE" || file != devIno) return false;
  try {
    if (std::stol(start) > byte) return false;
    return end == "EOF" || std::stol(end) >= byte;
  } catch (const std::exception&) {
    return false;
  }
}
}  // namespace

bool processHoldsLockByte(pid_t pid, int fd, long byte) {
  if (pid <= 0) return false;
  struct stat st{};
  if (::fstat(fd, &st) != 0) return false;
  char devIno[64];
  std::snprintf(devIno, sizeof devIno, "%02x:%02x:%lu", ::major(st.st_dev), ::minor(st.st_dev),
                static_cast<unsigned long>(st.st_ino));
  const std::string dir = "/proc/" + std::to_string(pid) + "/fdinfo";
  DIR* d = ::opendir(dir.c_str());
  if (!d) return false;
  bool found = false;
  while (const dirent* e = ::readdir(d)) {
    if (e->d_name[0] == '.') continue;
    std::ifstream info(dir + "/" + e->d_name);
    for (std::string line; !found && std::getline(info, line);)
      found = line.rfind("lock:", 0) == 0 && lockLineCovers(line, devIno, byte);
    if (found) break;
  }
  ::closedir(d);
  return found;
}

std::string errnoText(const std::string& what) {
  const int e = errno;
  return what + ": " + std::strerror(e);
}

}  // namespace agentblock
