#include "recording/Recorder.hpp"

#include <sys/statvfs.h>

#include <filesystem>

#include "recording/RecordCodec.hpp"
#include "recording/RecordingFile.hpp"
#include "utils/llog.hpp"

namespace recording {

Recorder::Recorder(RecordingConfig config, std::string robotName)
    : config_(std::move(config)), robot_(std::move(robotName)), thread_([this] { writerLoop(); }) {}

Recorder::~Recorder() {
  stop();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void Recorder::start(const std::string& requested) {
  stop();
  const std::string path = requested.empty() ? config_.path : requested;
  if (path.empty()) throw RecordingError("(none)", 0, "no file to record to (record.path is empty)");
  std::uint64_t cap = static_cast<std::uint64_t>(config_.maxMb) << 20;
  // Never fill the disk: at most half of what is free where the file goes.
  struct statvfs fs {};
  const std::filesystem::path dir = std::filesystem::absolute(path).parent_path();
  if (::statvfs(dir.c_str(), &fs) == 0) {
    const std::uint64_t freeBytes = static_cast<std::uint64_t>(fs.f_bavail) * fs.f_frsize;
    if (cap > freeBytes / 2) {
      llog(WARNING) << "recording " << path << ": record.maxmb=" << config_.maxMb << " is more than half the "
                    << (freeBytes >> 20) << " MiB free: capped at " << (freeBytes / 2 >> 20) << " MiB";
      cap = freeBytes / 2;
    }
  }
  auto writer = std::make_unique<RecordingWriter>(path, cap, header(robot_, "runswift"));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    writer_ = std::move(writer);
    stats_ = RecorderStats{};
    stats_.path = path;
    stats_.active = true;
    stats_.bytes = writer_->bytes();
  }
  frameCount_.store(0);
  active_.store(true);
  llog(INFO) << "recording to " << path << " (at most " << (cap >> 20) << " MiB)";
}

void Recorder::stop() {
  if (!active_.exchange(false)) return;
  std::unique_lock<std::mutex> lock(mutex_);
  drained_.wait(lock, [&] { return queue_.empty() && !writing_; });
  writer_.reset();
  stats_.active = false;
  llog(INFO) << "recording " << stats_.path << " closed: " << stats_.records << " records, " << stats_.bytes
             << " bytes, " << stats_.dropped << " dropped, " << stats_.capped << " over the cap";
}

RecorderStats Recorder::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

void Recorder::enqueue(std::vector<std::uint8_t> payload, bool frame) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!writer_) return;
  if (queuedBytes_ + payload.size() > static_cast<std::size_t>(config_.queueMb) << 20) {
    ++stats_.dropped;  // the disk is slower than we record: lose this one, never wait
    return;
  }
  queuedBytes_ += payload.size();
  queue_.push_back({std::move(payload), frame});
  cv_.notify_one();
}

void Recorder::sensors(const TouchFrame& f) {
  if (!active() || !config_.sensors) return;
  enqueue(encodeRecord(encode(f)), false);
}

void Recorder::perceptionTick(const PerceptionTick& t) {
  if (!active()) return;
  // The frame first, so a replay meets its pixels before the cycle that used them.
  if (t.frame.yuyv && config_.frameEvery > 0 && frameCount_.fetch_add(1) % static_cast<std::uint64_t>(config_.frameEvery) == 0)
    enqueue(encodeRecord(encode(t.frame)), true);
  const PerceptionRecord p = perceptionRecord(t.motion.sensorTimestamp, t.motion, t.perception, t.newFrame,
                                              t.frame.timestampUs, t.localisation, t.action, t.game);
  enqueue(encodeRecord(encode(p)), false);
}

void Recorder::writerLoop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    cv_.wait(lock, [&] { return quit_ || !queue_.empty(); });
    if (queue_.empty()) {
      if (quit_) return;
      continue;
    }
    Item item = std::move(queue_.front());
    queue_.pop_front();
    queuedBytes_ -= item.payload.size();
    writing_ = true;
    RecordingWriter* w = writer_.get();
    lock.unlock();  // the disk may be slow: the threads keep queueing meanwhile
    bool written = false, full = false;
    std::string error;
    try {
      if (w) {
        written = w->append(item.payload);
        full = !written;
      }
    } catch (const RecordingError& e) {
      error = e.what();
    }
    lock.lock();
    writing_ = false;
    if (written) {
      ++stats_.records;
      stats_.bytes = w->bytes();
      if (item.frame) ++stats_.frames;
    } else if (full) {
      if (stats_.capped++ == 0)
        llog(WARNING) << "recording " << stats_.path << " reached its size cap at " << stats_.bytes
                      << " bytes: later records are not written";
    } else if (!error.empty()) {
      if (stats_.error.empty()) llog(ERROR) << error << ": recording stopped";
      stats_.error = error;
      writer_.reset();  // the file ends on its last whole record
    }
    if (queue_.empty()) drained_.notify_all();
  }
}

}  // namespace recording
