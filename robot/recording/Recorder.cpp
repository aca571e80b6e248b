#include "recording/Recorder.hpp"

#include <sys/statvfs.h>

#include <algorithm>
#include <cstdio>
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

namespace {

struct RingFile {
  std::uint64_t index;
  std::filesystem::path path;
};

// The ring's files there are now, oldest (lowest number) first: STEM-<digits>EXT.
std::vector<RingFile> ringFiles(const std::string& stem, const std::string& ext) {
  const std::filesystem::path s(stem);
  const std::filesystem::path dir = s.parent_path().empty() ? std::filesystem::path(".") : s.parent_path();
  const std::string prefix = s.filename().string() + "-";
  std::vector<RingFile> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() <= prefix.size() + ext.size() || name.compare(0, prefix.size(), prefix) != 0 ||
        name.compare(name.size() - ext.size(), ext.size(), ext) != 0)
      continue;
    const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - ext.size());
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    std::error_code ec2;
    if (!e.is_regular_file(ec2)) continue;
    out.push_back({std::stoull(digits), e.path()});
  }
  std::sort(out.begin(), out.end(), [](const RingFile& a, const RingFile& b) { return a.index < b.index; });
  return out;
}

std::string ringName(const std::string& stem, const std::string& ext, std::uint64_t index) {
  char number[24];
  std::snprintf(number, sizeof number, "-%04llu", static_cast<unsigned long long>(index));
  return stem + number + ext;
}

}  // namespace

void Recorder::start(const std::string& requested) {
  stop();
  const std::string path = requested.empty() ? config_.path : requested;
  if (path.empty()) throw RecordingError("(none)", 0, "no file to record to (record.path is empty)");
  const auto files = static_cast<std::uint64_t>(config_.files);
  std::uint64_t cap = static_cast<std::uint64_t>(config_.maxMb) << 20;
  // Never fill the disk: all the files together at most half of what is free where they go.
  struct statvfs fs {};
  const std::filesystem::path dir = std::filesystem::absolute(path).parent_path();
  if (::statvfs(dir.c_str(), &fs) == 0) {
    const std::uint64_t freeBytes = static_cast<std::uint64_t>(fs.f_bavail) * fs.f_frsize;
    if (cap * files > freeBytes / 2) {
      llog(WARNING) << "recording " << path << ": record.maxmb=" << config_.maxMb << " x record.files=" << files
                    << " is more than half the " << (freeBytes >> 20) << " MiB free: each file capped at "
                    << (freeBytes / 2 / files >> 10) << " KiB";
      cap = freeBytes / 2 / files;
    }
  }
  std::unique_ptr<RecordingWriter> writer;
  std::uint64_t deleted = 0;
  if (ring()) {
    const std::filesystem::path p(path);
    ringExt_ = p.extension().string();
    ringStem_ = (p.parent_path() / p.stem()).string();
    const std::vector<RingFile> before = ringFiles(ringStem_, ringExt_);
    ringNext_ = before.empty() ? 1 : before.back().index + 1;  // after a run before this one
    fileCap_ = cap;
    writer = openRingFile(&deleted);
  } else {
    writer = std::make_unique<RecordingWriter>(path, cap, header(robot_, "runswift"));
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stats_ = RecorderStats{};
    stats_.path = writer->path();
    stats_.active = true;
    stats_.bytes = writer->bytes();
    stats_.files = 1;
    stats_.deleted = deleted;
    writer_ = std::move(writer);
  }
  frameCount_.store(0);
  active_.store(true);
  if (ring())
    llog(INFO) << "recording to a ring of " << files << " files " << ringStem_ << "-NNNN" << ringExt_ << " of at most "
               << (cap >> 10) << " KiB each, from " << stats().path;
  else
    llog(INFO) << "recording to " << path << " (at most " << (cap >> 10) << " KiB)";
}

std::unique_ptr<RecordingWriter> Recorder::openRingFile(std::uint64_t* deleted) {
  std::vector<RingFile> existing = ringFiles(ringStem_, ringExt_);
  // Room for the new one: the oldest go first (the Nao's disk holds record.files of them).
  while (existing.size() >= static_cast<std::size_t>(config_.files)) {
    std::error_code ec;
    if (std::filesystem::remove(existing.front().path, ec))
      ++*deleted;
    else
      llog(ERROR) << "recording: cannot delete the ring's oldest file " << existing.front().path.string() << ": "
                  << (ec ? ec.message() : "gone");
    existing.erase(existing.begin());
  }
  const std::uint64_t index = ringNext_++;
  json h = header(robot_, "runswift");
  h["ring"] = {{"index", index}, {"files", config_.files}};
  return std::make_unique<RecordingWriter>(ringName(ringStem_, ringExt_, index), fileCap_, h);
}

void Recorder::stop() {
  if (!active_.exchange(false)) return;
  std::unique_lock<std::mutex> lock(mutex_);
  drained_.wait(lock, [&] { return queue_.empty() && !writing_; });
  writer_.reset();
  stats_.active = false;
  llog(INFO) << "recording " << stats_.path << " closed: " << stats_.records << " records, " << stats_.bytes
             << " bytes in " << stats_.files << " files (" << stats_.deleted << " old ones deleted), "
             << stats_.dropped << " dropped, " << stats_.capped << " over the cap";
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
                                              t.frame.timestampUs, t.localisation, t.action, t.game, t.team, t.teamNowUs);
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
    std::uint64_t added = 0, deleted = 0;
    std::unique_ptr<RecordingWriter> next;  // the ring's next file, when this one is full
    std::string error;
    try {
      if (w) {
        const std::uint64_t before = w->bytes();
        written = w->append(item.payload);
        added = w->bytes() - before;
        // A record that fits no file (record.maxmb below a frame) is not worth a new file.
        if (!written && ring() && kFrameHeaderBytes + item.payload.size() + 4096 <= fileCap_) {
          next = openRingFile(&deleted);
          written = next->append(item.payload);
          added = next->bytes();  // its header too
        }
        full = !written;
      }
    } catch (const RecordingError& e) {
      error = e.what();
    }
    lock.lock();
    writing_ = false;
    stats_.deleted += deleted;
    if (next) {
      writer_ = std::move(next);  // the full file is closed here, complete
      stats_.path = writer_->path();
      ++stats_.files;
    }
    if (written) {
      ++stats_.records;
      stats_.bytes += added;
      if (item.frame) ++stats_.frames;
    } else if (full) {
      if (stats_.capped++ == 0)
        llog(WARNING) << "recording " << stats_.path << " reached its size cap at " << stats_.bytes
                      << " bytes: later records are not written"
                      << (ring() ? " (a record larger than a ring file: record.maxmb is too small)" : "");
    } else if (!error.empty()) {
      if (stats_.error.empty()) llog(ERROR) << error << ": recording stopped";
      stats_.error = error;
      writer_.reset();  // the file ends on its last whole record
    }
    if (queue_.empty()) drained_.notify_all();
  }
}

}  // namespace recording
