// llog (report §3.2.1): stream-style logging, levels modelled after ssh, chosen at run time.
//
//   llog(INFO) << "ball at " << x;
//
// A call below the current level is a single relaxed atomic load and a branch: the stream
// expression is never evaluated, nothing is allocated and no system call is made.
// An enabled call formats one line and hands it to the caller's own lock-free ring; a
// background writer thread moves lines into one file per module directory
// (<logpath>/<dir>.log, e.g. perception/vision/x.cpp -> vision.log). No logging thread
// ever waits for the disk or for a lock, so the real-time Motion thread may log; if its
// ring is full the line is dropped and counted rather than blocking (§6.3).
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

namespace rslog {

enum class Level : int { SILENT, QUIET, ERROR, WARNING, INFO, VERBOSE, DEBUG1, DEBUG2, DEBUG3 };

std::optional<Level> levelFromName(std::string_view name);
std::string_view levelName(Level l);

namespace detail {
extern std::atomic<int> g_level;
extern thread_local int t_threadMax;  // per-thread cap (e.g. the real-time Motion thread)

struct Voidify {
  void operator&(std::ostream&) {}
};
}  // namespace detail

inline bool enabled(Level l) {
  const int v = static_cast<int>(l);
  return l != Level::SILENT && v <= detail::g_level.load(std::memory_order_relaxed) &&
         v <= detail::t_threadMax;
}

struct Config {
  Level level = Level::SILENT;
  std::string directory;      // empty: lines go to stderr
  bool echoToStderr = false;  // also copy ERROR and WARNING lines to stderr
  // Cap on each <module>.log (issue 20: the robot's log folder is a small RAM disk). A file
  // that reaches it is renamed <module>.log.1 (replacing the previous one) and started anew,
  // so the folder holds at most 2 x maxFileBytes per module, across runs too. 0: no cap.
  std::uintmax_t maxFileBytes = 1u << 20;
};

// Sets the level and log directory and starts the writer thread. Safe to call again
// (tests do); lines already queued are written before the new configuration applies.
void configure(const Config& config);
void setLevel(Level l);
// Caps the level for the calling thread only (debug.log.motion=false caps Motion at ERROR).
void setThreadMaxLevel(Level l);
Level level();

// Writes everything queued so far and waits until it is on disk (used at shutdown and by
// tests). Not for the Motion thread.
void flush();
// Stops the writer thread after a final flush.
void shutdown();

// Lines dropped because a ring was full (a thread logged faster than the disk drains).
std::uint64_t droppedLines();

// The log file name for a source path: the name of the file's directory.
std::string moduleOf(std::string_view sourcePath);

// One log line; its destructor queues it.
class Line {
 public:
  Line(Level level, const char* sourceFile);
  ~Line();
  Line(const Line&) = delete;
  Line& operator=(const Line&) = delete;
  std::ostream& stream() { return out_; }

 private:
  Level level_;
  const char* file_;
  std::ostringstream out_;
};

}  // namespace rslog

// The ternary keeps llog() a single expression (safe after an unbraced `if`); `&` binds
// looser than `<<`, so the whole stream chain is on the branch taken only when enabled.
#define llog(LEVEL)                                       \
  !::rslog::enabled(::rslog::Level::LEVEL)                \
      ? (void)0                                           \
      : ::rslog::detail::Voidify() &                      \
            ::rslog::Line(::rslog::Level::LEVEL, __FILE__).stream()
