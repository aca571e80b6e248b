// runswift's recorder (issue 18, report §3.2.2): what Perception and Motion see and decide,
// into a recording file (RecordingFormat.hpp) bounded in size, without ever making either
// thread wait for the disk.
//  - Motion (RecordingTouch) hands in every sensor frame, Perception (as a PerceptionTap) every
//    cycle's camera frame, kinematics, detections, localisation, ActionCommand and game state.
//    They encode the record on their own thread and queue it; a writer thread of the recorder's
//    own writes the queue out. A queue over record.queuemb drops the record and counts it.
//  - A file stops at record.maxmb, always on a whole record; a full disk or a failed write ends
//    it the same way. With record.files=1 (the default) the recording ends there.
//  - With record.files=N > 1 the recording is a ring of files (the Nao's disk is small and a
//    game is long): PATH-0001.rsrec, -0002, ... (the number before PATH's extension); when one
//    is full the next one opens and the oldest beyond N is deleted, files a run before this one
//    left included (numbering goes on after the highest there is). Every file starts with its
//    own magic and header (with "ring": {"index", "files"}), so each is a recording on its own
//    for the replay and recording_dump; the newest N hold the last N x record.maxmb.
//  - Never fills the disk: all the ring's files together get at most half of what was free
//    when the recording started (a file's cap is lowered to fit, said once).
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
  std::uint64_t files = 0;               // files this recording opened (record.files > 1: the ring)
  std::uint64_t deleted = 0;             // old ring files deleted to keep record.files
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
  // The ring's next file (writer thread, outside the lock): the oldest files beyond
  // record.files - 1 deleted, then the new one opened. Throws RecordingError.
  std::unique_ptr<RecordingWriter> openRingFile(std::uint64_t* deleted);

  bool ring() const { return config_.files > 1; }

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
  // The ring: PATH split around its number, the next number, each file's cap.
  std::string ringStem_, ringExt_;
  std::uint64_t ringNext_ = 1, fileCap_ = 0;
  bool quit_ = false;
  std::thread thread_;
};

}  // namespace recording
