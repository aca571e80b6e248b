// runswift's recorder (issue 18, report §3.2.2): what Perception and Motion see and decide,
// into a recording file (RecordingFormat.hpp) bounded in size, without ever making either
// thread wait for the disk.
//  - Motion (RecordingTouch) hands in every sensor frame, Perception (as a PerceptionTap) every
//    cycle's camera frame, kinematics, detections, localisation, ActionCommand and game state.
//    They encode the record on their own thread and queue it; a writer thread of the recorder's
//    own writes the queue out. A queue over record.queuemb drops the record and counts it.
//  - The file stops at record.maxmb (or below half the disk's free space when it started),
//    always on a whole record; a full disk or a failed write ends the file the same way.
//  - start()/stop() at any time (record.path at start-up, the Off-Nao command later).
// Reads: nothing of the blackboard (it is handed what the threads have). Writes: the file.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "motion/touch/Touch.hpp"
#include "recording/PerceptionTap.hpp"
#include "recording/RecordingConfig.hpp"

namespace recording {

class RecordingWriter;

struct RecorderStats {
  std::string path;        // the current or last file
  bool active = false;
  std::uint64_t records = 0, bytes = 0;  // written to the current or last file
  std::uint64_t dropped = 0;             // records dropped because the queue was full
  std::uint64_t capped = 0;              // records not written because the file was full
  std::uint64_t frames = 0;              // camera frames written
  std::string error;                     // why the last file stopped early, if it did
};

class Recorder final : public PerceptionTap {
 public:
  Recorder(RecordingConfig config, std::string robotName);
  ~Recorder() override;
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Opens `path` (a new file; "" = record.path) and records from now on. Throws RecordingError
  // naming the file when it cannot be created. A running recording is stopped first.
  void start(const std::string& path = {});
  // Writes out what is queued and closes the file.
  void stop();
  bool active() const { return active_.load(std::memory_order_relaxed); }
  RecorderStats stats() const;

  // Motion thread, every DCM cycle.
  void sensors(const TouchFrame& f);
  // Perception thread, every cycle.
  void perceptionTick(const PerceptionTick& t) override;

 private:
  void enqueue(std::vector<std::uint8_t> payload, bool frame);
  void writerLoop();

  const RecordingConfig config_;
  const std::string robot_;
  std::atomic<bool> active_{false};
  std::atomic<std::uint64_t> frameCount_{0};  // Perception's frames seen while active (for record.frameevery)

  mutable std::mutex mutex_;  // queue_, writer_, stats_
  std::condition_variable cv_;
  std::condition_variable drained_;
  struct Item {
    std::vector<std::uint8_t> payload;
    bool frame;
  };
  std::deque<Item> queue_;
  std::size_t queuedBytes_ = 0;
  bool writing_ = false;  // the writer thread holds an item outside the lock
  std::unique_ptr<RecordingWriter> writer_;
  RecorderStats stats_;
  bool quit_ = false;
  std::thread thread_;
};

}  // namespace recording
