// Reading a whole file, safely (issue 20): every file runswift or a tool reads goes through
// here, so none of them can be handed /dev/zero, a FIFO, a directory or a file of gigabytes and
// hang or grow until the kernel kills the process. The rules, the same for every reader:
//   - the path must name a regular file (symlinks to one are fine): not a device, FIFO, socket
//     or directory; it is opened O_NONBLOCK, so even a FIFO cannot block the open;
//   - it must be at most `maxBytes` long, checked before reading and again while reading (a
//     file that grows meanwhile is refused, not read without end);
//   - every refusal is a FileError naming what the file is for, the path and the reason.
// Header-only, so the lowest layers (the vision library, the simulator, the tools) use it
// without a new link dependency.
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace rsfile {

struct FileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Limits of the project's files, with room to spare; one place to read them.
inline constexpr std::uintmax_t kConfigMaxBytes = 1u << 20;       // INI files, scenarios, scripts
inline constexpr std::uintmax_t kTextDataMaxBytes = 64u << 20;    // .pos, URDF, JSON, samples
inline constexpr std::uintmax_t kImageMaxBytes = 64u << 20;       // PNG frames
inline constexpr std::uintmax_t kBinaryDataMaxBytes = 256u << 20;  // colour tables, captures

namespace detail {
inline std::string kindOf(mode_t m) {
  if (S_ISDIR(m)) return "a directory";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISFIFO(m)) return "a FIFO";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}
inline std::string prefix(std::string_view what, const std::string& path) {
  return std::string(what) + (what.empty() ? "" : " ") + path + ": ";
}
inline std::string limitText(std::uintmax_t bytes) {
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= (1u << 10) && bytes % (1u << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}
inline FileError tooLarge(std::string_view what, const std::string& path, std::uintmax_t maxBytes,
                          std::string_view size) {
  return FileError(prefix(what, path) + "too large (" + std::string(size) + "; the limit is " +
                   limitText(maxBytes) + ")");
}

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

// Opens and checks; nullopt if absent and `missingOk`.
inline std::optional<std::string> read(const std::string& path, std::uintmax_t maxBytes,
                                       std::string_view what, bool missingOk) {
  Fd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) {
    const int e = errno;
    if (missingOk && e == ENOENT) return std::nullopt;
    throw FileError(prefix(what, path) + "cannot open: " + std::strerror(e));
  }
  struct stat st{};
  if (::fstat(fd.get(), &st) != 0)
    throw FileError(prefix(what, path) + "cannot stat: " + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw FileError(prefix(what, path) + kindOf(st.st_mode) + ", not a regular file");
  if (static_cast<std::uintmax_t>(st.st_size) > maxBytes)
    throw tooLarge(what, path, maxBytes, std::to_string(st.st_size) + " bytes");
  std::string out;
  out.resize(static_cast<std::size_t>(st.st_size) + 1);  // one more: a file that grew is seen
  std::size_t have = 0;
  while (true) {
    if (have == out.size()) {
      if (have > maxBytes) throw tooLarge(what, path, maxBytes, "it grew while being read");
      out.resize(std::min<std::uintmax_t>(out.size() * 2, maxBytes + 1));
    }
    const ssize_t n = ::read(fd.get(), out.data() + have, out.size() - have);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw FileError(prefix(what, path) + "read error: " + std::strerror(errno));
    }
    if (n == 0) break;
    have += static_cast<std::size_t>(n);
  }
  if (have > maxBytes) throw tooLarge(what, path, maxBytes, "it grew while being read");
  out.resize(have);
  return out;
}
}  // namespace detail

// The whole file, or FileError. `what` says what the file is for ("colour table", "scenario").
inline std::string readFile(const std::string& path, std::uintmax_t maxBytes, std::string_view what) {
  return *detail::read(path, maxBytes, what, false);
}

// The same, but nullopt when the file does not exist (an optional config layer).
inline std::optional<std::string> readFileIfExists(const std::string& path, std::uintmax_t maxBytes,
                                                   std::string_view what) {
  return detail::read(path, maxBytes, what, true);
}

// The whole file as a stream to parse line by line.
inline std::istringstream openFile(const std::string& path, std::uintmax_t maxBytes, std::string_view what) {
  return std::istringstream(readFile(path, maxBytes, what));
}

// For readers that hand the path to a library (cv::imread, MuJoCo): the same checks, nothing
// kept. The library then reads the file itself (a file swapped in between is the caller's risk).
inline void checkFile(const std::string& path, std::uintmax_t maxBytes, std::string_view what) {
  struct stat st{};
  if (::stat(path.c_str(), &st) != 0)
    throw FileError(detail::prefix(what, path) + "cannot open: " + std::strerror(errno));
  if (!S_ISREG(st.st_mode))
    throw FileError(detail::prefix(what, path) + detail::kindOf(st.st_mode) + ", not a regular file");
  if (static_cast<std::uintmax_t>(st.st_size) > maxBytes)
    throw detail::tooLarge(what, path, maxBytes, std::to_string(st.st_size) + " bytes");
}

}  // namespace rsfile
