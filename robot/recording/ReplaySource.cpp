#include "recording/ReplaySource.hpp"

#include <chrono>
#include <utility>

#include "utils/llog.hpp"
#include "utils/time.hpp"

namespace recording {

ReplaySource::ReplaySource(Settings s) : settings_(std::move(s)), reader_(settings_.path) {
  std::lock_guard<std::mutex> lock(mutex_);
  readAhead();
}

void ReplaySource::readAhead() {
  pending_.reset();
  pendingInputs_.reset();
  pendingKind_ = Kind::None;
  while (!stats_.ended) {
    std::optional<Record> r;
    try {
      r = nextRecord();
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
      if (settings_.inputs) {
        std::int64_t us = -1;
        const auto it = r->body.find("us");
        if (it != r->body.end() && it->is_number_integer()) us = it->get<std::int64_t>();
        findInputs(us);
      }
    } else {
      ++stats_.skipped;  // perception records (outputs), unknown types of a newer minor version
      continue;
    }
    pending_ = std::move(r);
    return;
  }
}

std::optional<Record> ReplaySource::nextRecord() {
  if (!ahead_.empty()) {
    Record r = std::move(ahead_.front());
    ahead_.pop_front();
    return r;
  }
  if (aheadError_) std::rethrow_exception(std::exchange(aheadError_, nullptr));
  return reader_.next();
}

// The Recorder queues a frame and then its cycle's perception record from one call, so that
// record is the next perception record in the file, after at most the sensor records Motion
// queued meanwhile (a few; 64 is far more than a 70 ms cycle's 7). One whose frameUs is not the
// frame's (its record was dropped) gives no inputs.
void ReplaySource::findInputs(std::int64_t frameUs) {
  pendingInputs_.reset();
  constexpr std::size_t kMaxAhead = 64;
  for (std::size_t i = 0; i < kMaxAhead; ++i) {
    if (i == ahead_.size()) {
      if (aheadError_) return;
      std::optional<Record> r;
      try {
        r = reader_.next();
      } catch (const RecordingError&) {
        aheadError_ = std::current_exception();  // met again, and reported, when its turn comes
        return;
      }
      if (!r) return;
      ahead_.push_back(std::move(*r));
    }
    const Record& r = ahead_[i];
    if (r.type == "camera") return;
    if (r.type != "perception") continue;
    try {
      const PerceptionRecord p = decodePerception(r.body);
      if (p.frameUs == frameUs) pendingInputs_ = Inputs{p.team, p.game, p.teamNowUs};
    } catch (const FieldError& e) {
      llog(WARNING) << "replay: recording " << settings_.path << ": at byte " << r.offset << ": " << e.what()
                    << ": no team and game for the frame before it";
    }
    return;
  }
}

bool ReplaySource::teamAndGame(teamcomm::TeamData& team, gc::GameInfo& game, rstime::Microseconds& nowUs) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!inputs_) return false;
  team = inputs_->team;
  game = inputs_->game;
  nowUs = inputs_->nowUs;
  return true;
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
      if (k == Kind::Frame) {
        inputs_ = std::move(pendingInputs_);
        if (inputs_) ++stats_.inputs;
      }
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

// The next record of kind k that decodes (a damaged one is logged and skipped), counted in
// stats_.*count.
template <typename T, typename Decode>
std::optional<T> ReplaySource::nextDecoded(Kind k, std::uint64_t Stats::*count, const std::function<bool()>& stop,
                                           Decode decode) {
  Record r;
  while (take(k, stop, r)) {
    try {
      T value = decode(std::move(r.body));
      std::lock_guard<std::mutex> lock(mutex_);
      ++(stats_.*count);
      return value;
    } catch (const FieldError& e) {
      llog(WARNING) << "replay: recording " << settings_.path << ": at byte " << r.offset << ": " << e.what()
                    << ": record skipped";
    }
  }
  return std::nullopt;
}

std::optional<TouchFrame> ReplaySource::nextSensors(const std::function<bool()>& stop) {
  return nextDecoded<TouchFrame>(Kind::Sensors, &Stats::sensors, stop,
                                 [](json body) { return decodeSensors(body); });
}

std::optional<CameraRecord> ReplaySource::nextFrame(const std::function<bool()>& stop) {
  return nextDecoded<CameraRecord>(Kind::Frame, &Stats::frames, stop,
                                   [](json body) { return decodeCamera(std::move(body)); });
}

ReplaySource::Stats ReplaySource::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

}  // namespace recording
