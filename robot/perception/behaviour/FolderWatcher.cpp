#include "perception/behaviour/FolderWatcher.hpp"

#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace behaviour {

namespace {
// §3.3.1's mask, plus the end of a write (an editor's save) and files created in place.
constexpr std::uint32_t kMask = IN_MODIFY | IN_ATTRIB | IN_MOVED_FROM | IN_MOVED_TO | IN_DELETE |
                                IN_CLOSE_WRITE | IN_CREATE | IN_DELETE_SELF;

bool ignoredDir(const std::string& name) { return name.empty() || name[0] == '.' || name == "__pycache__"; }
bool isPython(const std::string& name) {
  return name.size() > 3 && name.compare(name.size() - 3, 3, ".py") == 0 && name[0] != '.';
}
}  // namespace

FolderWatcher::FolderWatcher(std::string folder) : folder_(std::move(folder)) {
  fd_ = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error("behaviour: inotify_init1: " + std::string(std::strerror(errno)));
  try {
    watchTree(folder_);
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

FolderWatcher::~FolderWatcher() {
  if (fd_ >= 0) ::close(fd_);
}

void FolderWatcher::watchTree(const std::string& dir) {
  const int wd = ::inotify_add_watch(fd_, dir.c_str(), kMask);
  if (wd < 0)
    throw std::runtime_error("behaviour: cannot watch " + dir + ": " + std::strerror(errno));
  dirs_[wd] = dir;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_directory(ec) && !entry.is_symlink(ec) && !ignoredDir(name)) watchTree(entry.path().string());
  }
}

bool FolderWatcher::changed() {
  std::vector<std::string> changes;
  alignas(inotify_event) char buffer[8192];
  while (true) {
    const ssize_t n = ::read(fd_, buffer, sizeof buffer);
    if (n <= 0) break;  // EAGAIN: nothing more pending
    for (ssize_t off = 0; off < n;) {
      const auto* e = reinterpret_cast<const inotify_event*>(buffer + off);
      off += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
      const auto dir = dirs_.find(e->wd);
      if (dir == dirs_.end()) continue;
      if (e->mask & IN_IGNORED) {  // the folder went away
        dirs_.erase(dir);
        continue;
      }
      const std::string name = e->len ? std::string(e->name) : std::string();
      if ((e->mask & IN_ISDIR) && (e->mask & (IN_CREATE | IN_MOVED_TO)) && !ignoredDir(name)) {
        try {
          watchTree(dir->second + "/" + name);
        } catch (const std::runtime_error&) {
          // gone again already; its files are picked up if it comes back
        }
        changes.push_back(dir->second + "/" + name + "/");
        continue;
      }
      if (isPython(name)) changes.push_back(dir->second + "/" + name);
    }
  }
  if (changes.empty()) return false;
  lastChanges_ = std::move(changes);
  return true;
}

}  // namespace behaviour
