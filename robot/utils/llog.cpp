#include "utils/llog.hpp"

#include <algorithm>
#include <array>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "utils/time.hpp"

namespace rslog {

namespace detail {
std::atomic<int> g_level{static_cast<int>(Level::SILENT)};
thread_local int t_threadMax = static_cast<int>(Level::DEBUG3);
}

namespace {

constexpr std::array<std::string_view, 9> kLevelNames = {
    "SILENT", "QUIET", "ERROR", "WARNING", "INFO", "VERBOSE", "DEBUG1", "DEBUG2", "DEBUG3"};

struct Entry {
  Level level;
  const char* file;  // __FILE__: a string literal, lives for the whole program
  std::string text;
};

// A single-producer single-consumer ring: the owning thread pushes, the writer pops.
// Pushing never blocks; a full ring drops the line.
class Ring {
 public:
  static constexpr std::size_t kSize = 1024;
  bool push(Entry&& e) {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    const std::size_t next = (head + 1) % kSize;
    if (next == tail_.load(std::memory_order_acquire)) return false;
    slots_[head] = std::move(e);
    head_.store(next, std::memory_order_release);
    return true;
  }
  bool pop(Entry& out) {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return false;
    out = std::move(slots_[tail]);
    tail_.store((tail + 1) % kSize, std::memory_order_release);
    return true;
  }

 private:
  std::array<Entry, kSize> slots_{};
  std::atomic<std::size_t> head_{0};
  std::atomic<std::size_t> tail_{0};
};

class Writer {
 public:
  ~Writer() { stop(); }

  Ring& ringForThisThread() {
    thread_local std::shared_ptr<Ring> ring;  // kept alive by rings_ after the thread exits
    if (!ring) {
      ring = std::make_shared<Ring>();
      std::lock_guard<std::mutex> lock(mutex_);  // once per thread, not per line
      rings_.push_back(ring);
    }
    return *ring;
  }

  void configure(const Config& c) {
    flush();
    std::lock_guard<std::mutex> lock(mutex_);
    config_ = c;
    files_.clear();
    byModule_.clear();  // a new directory (or cap) opens its files anew
    if (!config_.directory.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(config_.directory, ec);
      if (ec)
        std::cerr << "llog: cannot create log directory '" << config_.directory
                  << "': " << ec.message() << "; logging to stderr\n";
    }
    if (!thread_.joinable()) {
      running_ = true;
      thread_ = std::thread([this] { run(); });
    }
  }

  void flush() {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!thread_.joinable()) {
      drainLocked();
      return;
    }
    const std::uint64_t target = ++flushRequests_;
    wake_.notify_all();
    flushed_.wait(lock, [&] { return flushesDone_ >= target || !running_; });
  }

  void stop() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!thread_.joinable()) return;
      running_ = false;
      wake_.notify_all();
    }
    thread_.join();
    std::lock_guard<std::mutex> lock(mutex_);
    drainLocked();
  }

  std::atomic<std::uint64_t> dropped{0};

 private:
  void run() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (running_) {
      // Poll: the producers never signal (that would be a syscall on their side).
      wake_.wait_for(lock, std::chrono::milliseconds(20));
      const std::uint64_t requested = flushRequests_;
      drainLocked();
      flushesDone_ = requested;
      flushed_.notify_all();
    }
    drainLocked();
    flushesDone_ = flushRequests_;
    flushed_.notify_all();
  }

  // One module's log file and how much it holds (for the cap).
  struct Sink {
    std::filesystem::path path;
    std::ofstream out;
    std::uintmax_t bytes = 0;
  };

  void rotate(Sink& s) {
    s.out.close();
    std::error_code ec;
    std::filesystem::rename(s.path, s.path.string() + ".1", ec);  // replaces the older .1
    if (ec) std::filesystem::remove(s.path, ec);
    s.out.open(s.path, std::ios::trunc);
    s.bytes = 0;
  }

  // nullptr: stderr.
  Sink* sinkFor(const char* file) {
    if (config_.directory.empty()) return nullptr;
    auto it = files_.find(file);
    if (it == files_.end()) {
      const std::string module = moduleOf(file);
      auto byName = byModule_.find(module);
      std::shared_ptr<Sink> f;
      if (byName != byModule_.end() && byName->second->out.is_open()) {
        f = byName->second;
      } else {
        f = std::make_shared<Sink>();
        f->path = std::filesystem::path(config_.directory) / (module + ".log");
        std::error_code ec;
        const auto size = std::filesystem::file_size(f->path, ec);  // earlier runs' lines
        f->bytes = ec ? 0 : size;
        f->out.open(f->path, std::ios::app);
        if (config_.maxFileBytes > 0 && f->bytes >= config_.maxFileBytes) rotate(*f);
        byModule_[module] = f;
      }
      it = files_.emplace(file, f).first;
    }
    if (!it->second->out.is_open()) return nullptr;
    return it->second.get();
  }

  void drainLocked() {
    std::vector<std::ostream*> touched;
    Entry e;
    for (auto& ring : rings_) {
      while (ring->pop(e)) {
        Sink* sink = sinkFor(e.file);
        if (sink && config_.maxFileBytes > 0 && sink->bytes + e.text.size() + 1 > config_.maxFileBytes &&
            sink->bytes > 0)
          rotate(*sink);
        std::ostream& out = sink ? sink->out : std::cerr;
        out << e.text << '\n';
        if (sink) sink->bytes += e.text.size() + 1;
        if (config_.echoToStderr && sink && e.level <= Level::WARNING) std::cerr << e.text << '\n';
        touched.push_back(&out);
      }
    }
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    for (std::ostream* o : touched) o->flush();
  }

  std::mutex mutex_;
  std::condition_variable wake_, flushed_;
  std::thread thread_;
  bool running_ = false;
  std::uint64_t flushRequests_ = 0, flushesDone_ = 0;
  Config config_;
  std::vector<std::shared_ptr<Ring>> rings_;
  std::map<const char*, std::shared_ptr<Sink>> files_;
  std::map<std::string, std::shared_ptr<Sink>> byModule_;
};

Writer& writer() {
  static Writer w;
  return w;
}

}  // namespace

std::optional<Level> levelFromName(std::string_view name) {
  for (std::size_t i = 0; i < kLevelNames.size(); ++i)
    if (kLevelNames[i] == name) return static_cast<Level>(i);
  return std::nullopt;
}

std::string_view levelName(Level l) { return kLevelNames[static_cast<std::size_t>(l)]; }

void configure(const Config& config) {
  writer().configure(config);
  setLevel(config.level);
}

void setLevel(Level l) { detail::g_level.store(static_cast<int>(l), std::memory_order_relaxed); }
void setThreadMaxLevel(Level l) { detail::t_threadMax = static_cast<int>(l); }
Level level() { return static_cast<Level>(detail::g_level.load(std::memory_order_relaxed)); }
void flush() { writer().flush(); }
void shutdown() { writer().stop(); }
std::uint64_t droppedLines() { return writer().dropped.load(); }

std::string moduleOf(std::string_view path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string_view::npos || slash == 0) return "runswift";
  const std::string_view dir = path.substr(0, slash);
  const auto prev = dir.find_last_of('/');
  return std::string(prev == std::string_view::npos ? dir : dir.substr(prev + 1));
}

Line::Line(Level level, const char* sourceFile) : level_(level), file_(sourceFile) {
  out_ << rstime::nowUs() << ' ' << levelName(level) << ' ';
}

Line::~Line() {
  if (!writer().ringForThisThread().push(Entry{level_, file_, out_.str()}))
    writer().dropped.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace rslog
