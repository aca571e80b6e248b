#include "utils/speech.hpp"

#include <flite/flite.h>
#include <semaphore.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <thread>

#include "utils/llog.hpp"

extern "C" cst_voice* register_cmu_us_kal(const char* voxdir);

namespace speech {
namespace {

// A slot is Free -> (caller claims) Writing -> Queued -> (speech thread) Free.
enum SlotState : int { Free, Writing, Queued };
constexpr std::size_t kSlots = 8;

struct Slot {
  std::atomic<int> state{Free};
  std::atomic<std::uint64_t> order{0};
  std::array<char, kMaxChars + 1> text{};
};

class Speaker {
 public:
  Speaker() { sem_init(&pending_, 0, 0); }
  ~Speaker() { stop(); sem_destroy(&pending_); }

  void configure(const Config& c) {
    std::lock_guard<std::mutex> lock(configMutex_);
    config_ = c;
    startLocked();
  }

  void say(std::string_view text) {
    ensureStarted();
    for (Slot& s : slots_) {
      int expected = Free;
      if (!s.state.compare_exchange_strong(expected, Writing, std::memory_order_acquire)) continue;
      const std::size_t n = std::min(text.size(), kMaxChars);
      std::memcpy(s.text.data(), text.data(), n);
      s.text[n] = '\0';
      s.order.store(nextOrder_.fetch_add(1), std::memory_order_relaxed);
      queued_.fetch_add(1);
      s.state.store(Queued, std::memory_order_release);
      sem_post(&pending_);  // never blocks; async-signal-safe
      return;
    }
    dropped_.fetch_add(1);
  }

  void waitIdle() {
    std::unique_lock<std::mutex> lock(idleMutex_);
    idle_.wait(lock, [&] { return done_.load() >= queued_.load(); });
  }

  void stop() {
    {
      std::lock_guard<std::mutex> lock(configMutex_);
      if (!thread_.joinable()) return;
      running_ = false;
    }
    sem_post(&pending_);
    thread_.join();
  }

  std::atomic<std::uint64_t> done_{0}, dropped_{0}, queued_{0};

 private:
  void ensureStarted() {
    if (started_.load(std::memory_order_acquire)) return;
    std::lock_guard<std::mutex> lock(configMutex_);
    startLocked();
  }

  void startLocked() {
    if (thread_.joinable()) return;
    running_ = true;
    thread_ = std::thread([this] { run(); });
    started_.store(true, std::memory_order_release);
  }

  void run() {
    // Low priority: speech must never compete with Motion or Perception (§3.2.3).
    setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 19);
    flite_init();
    cst_voice* voice = register_cmu_us_kal(nullptr);
    while (true) {
      sem_wait(&pending_);
      bool running;
      {
        std::lock_guard<std::mutex> lock(configMutex_);
        running = running_;
      }
      // Speak the oldest queued utterance (slots are claimed in any order).
      Slot* oldest = nullptr;
      for (Slot& s : slots_)
        if (s.state.load(std::memory_order_acquire) == Queued &&
            (!oldest || s.order.load() < oldest->order.load()))
          oldest = &s;
      if (oldest) {
        speak(voice, oldest->text.data());
        oldest->state.store(Free, std::memory_order_release);
        done_.fetch_add(1);
        std::lock_guard<std::mutex> lock(idleMutex_);
        idle_.notify_all();
      }
      if (!running && !oldest) break;
    }
  }

  void speak(cst_voice* voice, const char* text) {
    Config c;
    {
      std::lock_guard<std::mutex> lock(configMutex_);
      c = config_;
    }
    llog(INFO) << "SAY: " << text;
    switch (c.output) {
      case Output::Speaker:
        flite_text_to_speech(text, voice, "play");
        break;
      case Output::Wav: {
        namespace fs = std::filesystem;
        std::error_code ec;
        fs::create_directories(c.wavDirectory, ec);
        char name[64];
        std::snprintf(name, sizeof name, "say-%06llu.wav",
                      static_cast<unsigned long long>(++wavCount_));
        const fs::path final = fs::path(c.wavDirectory) / name;
        const fs::path tmp = final.string() + ".part";
        // Write then rename: a reader never sees a half-written WAV.
        if (flite_text_to_speech(text, voice, tmp.c_str()) > 0) fs::rename(tmp, final, ec);
        if (ec) llog(ERROR) << "speech: cannot write " << final << ": " << ec.message();
        break;
      }
      case Output::Log:
      case Output::None:
        break;
    }
  }

  std::array<Slot, kSlots> slots_{};
  std::atomic<std::uint64_t> nextOrder_{0};
  sem_t pending_;
  std::mutex configMutex_, idleMutex_;
  std::condition_variable idle_;
  Config config_;
  bool running_ = false;
  std::atomic<bool> started_{false};
  std::thread thread_;
  std::uint64_t wavCount_ = 0;
};

Speaker& speaker() {
  static Speaker s;
  return s;
}

}  // namespace

void configure(const Config& c) { speaker().configure(c); }
void shutdown() {
  speaker().waitIdle();
  speaker().stop();
}
void say(std::string_view text) { speaker().say(text); }
std::uint64_t spokenCount() { return speaker().done_.load(); }
std::uint64_t droppedCount() { return speaker().dropped_.load(); }
void waitIdle() { speaker().waitIdle(); }

}  // namespace speech
