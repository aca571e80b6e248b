#include "recording/ReplaySource.hpp"

#include <chrono>

#include "utils/llog.hpp"
#include "utils/time.hpp"

namespace recording {

ReplaySource::ReplaySource(Settings s) : settings_(std::move(s)), reader_(settings_.path) {
  std::lock_guard<std::mutex> lock(mutex_);
  readAhead();
}

void ReplaySource::readAhead() {
  pending_.reset();
  pendingKind_ = Kind::None;
  while (!stats_.ended) {
    std::optional<Record> r;
    try {
      r = reader_.next();
    } catch (const RecordingError& e) {
      stats_.ended = true;
      stats_.endReason = e.what();
      llog(WARNING) << "replay: " << e.what() << " (the records before it were played)";
      break;
    }
    if (!r) {
      stats_.ended = true;
      stats_.endReason = "end of the recording";
      break;
    }
    if (r->type == "sensors" && settings_.sensors) {
      pendingKind_ = Kind::Sensors;
    } else if (r->type == "camera" && settings_.frames) {
      pendingKind_ = Kind::Frame;
    } else {
      ++stats_.skipped;  // perception records (outputs), unknown types of a newer minor version
      continue;
    }
    pending_ = std::move(r);
    return;
  }
}

void ReplaySource::pace(std::int64_t us) {
  if (!settings_.realTime) return;
  if (firstUs_ < 0) {
    firstUs_ = us;
    wallStartUs_ = rstime::nowUs();
  }
  rstime::sleepUntilUs(wallStartUs_ + (us - firstUs_));
}

bool ReplaySource::take(Kind k, const std::function<bool()>& stop, Record& out) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (holder_ == k) {  // this thread is done with its last record: the turn passes on
    holder_ = Kind::None;
    cv_.notify_all();
  }
  while (true) {
    if (stop && stop()) return false;
    if (holder_ == Kind::None && pendingKind_ == k) {
      out = std::move(*pending_);
      holder_ = k;
      readAhead();
      break;
    }
    if (stats_.ended && pendingKind_ == Kind::None) {
      if (!endCalled_) {
        endCalled_ = true;
        llog(INFO) << "replay of " << settings_.path << " ended: " << stats_.endReason << " (" << stats_.sensors
                   << " sensor frames, " << stats_.frames << " camera frames)";
        if (settings_.onEnd) {
          lock.unlock();
          settings_.onEnd();
          lock.lock();
        }
      }
      cv_.wait_for(lock, std::chrono::milliseconds(100));
      if (stop && stop()) return false;
      // Never hands out more; the caller idles until the shutdown.
      continue;
    }
    cv_.wait_for(lock, std::chrono::milliseconds(100));
  }
  lock.unlock();
  std::int64_t us = 0;
  const auto it = out.body.find("us");
  if (it != out.body.end() && it->is_number_integer()) us = it->get<std::int64_t>();
  pace(us);
  return true;
}

std::optional<TouchFrame> ReplaySource::nextSensors(const std::function<bool()>& stop) {
  Record r;
  while (take(Kind::Sensors, stop, r)) {
    try {
      TouchFrame f = decodeSensors(r.body);
      std::lock_guard<std::mutex> lock(mutex_);
      ++stats_.sensors;
      return f;
    } catch (const FieldError& e) {
      llog(WARNING) << "replay: recording " << settings_.path << ": at byte " << r.offset << ": " << e.what()
                    << ": record skipped";
    }
  }
  return std::nullopt;
}

std::optional<CameraRecord> ReplaySource::nextFrame(const std::function<bool()>& stop) {
  Record r;
  while (take(Kind::Frame, stop, r)) {
    try {
      CameraRecord c = decodeCamera(std::move(r.body));
      std::lock_guard<std::mutex> lock(mutex_);
      ++stats_.frames;
      return c;
    } catch (const FieldError& e) {
      llog(WARNING) << "replay: recording " << settings_.path << ": at byte " << r.offset << ": " << e.what()
                    << ": record skipped";
    }
  }
  return std::nullopt;
}

ReplaySource::Stats ReplaySource::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

}  // namespace recording
