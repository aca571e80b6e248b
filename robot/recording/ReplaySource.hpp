// Offline replay (issue 18; architecture: "Touch = Agent | Null | Replay; Camera = ... | Replay";
// the design card's "offline replay with NullTouch/NullEffector"): one recording played to
// Motion (ReplayTouch: its sensor records) and Perception (ReplayCamera: its camera records).
//
// Determinism. Replaying the same recording twice must give the same detections and estimates,
// but Motion and Perception are two threads that meet on the blackboard: run freely, which
// sensor frame Perception's kinematics read with a camera frame would depend on the scheduler.
// So the source hands out the records in the file's order and one at a time: a thread gets its
// next record only when it is that record's turn and the thread holding the previous one has
// finished with it (called again). Motion's tick on sensor frame k and Perception's cycle on the
// camera frame that followed it in the file therefore never overlap, and every blackboard read
// sees the same writes in every replay. (As fast as it can: the two threads take turns, so a
// replay uses about one core.)
//
// Time. The records' own stamps are the clock (main makes it a SensorClock that ReplayTouch's
// frames advance, as the simulator's DCM time does); replay.realtime paces each record to its
// stamp's distance from the first one in wall time, else nothing waits.
//
// Team and game (Settings::inputs, replay.teamandgame): the perception record written right
// after a camera record (Recorder::perceptionTick queues the frame, then its cycle) holds the
// team section and the game state that cycle read; the source reads ahead to it (the sensor
// records in between wait in a short queue) and hands it out with the frame (RecordedInputs).
//
// The end, or a damaged record (the file's name and offset logged), ends the replay: `onEnd`
// runs once (main shuts runswift down) and the threads are given nothing more.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "recording/PerceptionTap.hpp"
#include "recording/RecordCodec.hpp"
#include "recording/RecordingFile.hpp"

namespace recording {

class ReplaySource final : public RecordedInputs {
 public:
  struct Settings {
    std::string path;
    bool realTime = false;
    bool sensors = true;  // a ReplayTouch takes the sensor records (else they are skipped)
    bool frames = true;   // a ReplayCamera takes the camera records
    bool inputs = true;   // each frame's recorded team and game go with it (teamAndGame)
    std::function<void()> onEnd;
  };
  // Opens the recording: RecordingError (file, offset, why) if it is not one this runswift reads.
  explicit ReplaySource(Settings s);

  // The next sensor / camera record in its turn; nullopt once the replay has ended or `stop`
  // says true (asked every 100 ms while waiting).
  std::optional<TouchFrame> nextSensors(const std::function<bool()>& stop);
  std::optional<CameraRecord> nextFrame(const std::function<bool()>& stop);
  // The team and game recorded in the cycle of the frame nextFrame handed out last.
  bool teamAndGame(teamcomm::TeamData& team, gc::GameInfo& game, rstime::Microseconds& nowUs) const override;

  struct Stats {
    std::uint64_t sensors = 0, frames = 0, skipped = 0;  // records handed out / of other types
    std::uint64_t inputs = 0;  // frames handed out with their cycle's team and game
    bool ended = false;
    std::string endReason;  // "end of the recording" or the RecordingError's message
  };
  Stats stats() const;
  const std::string& path() const { return settings_.path; }

 private:
  enum class Kind { None, Sensors, Frame };
  bool take(Kind k, const std::function<bool()>& stop, Record& out);
  template <typename T, typename Decode>
  std::optional<T> nextDecoded(Kind k, std::uint64_t Stats::*count, const std::function<bool()>& stop,
                               Decode decode);
  void readAhead();  // under mutex_: the next record a participant wants, into pending_
  std::optional<Record> nextRecord();  // ahead_ first, then the file; rethrows a read-ahead's error
  void findInputs(std::int64_t frameUs);  // under mutex_: the frame's perception record, into pendingInputs_
  void pace(std::int64_t us);

  Settings settings_;
  RecordingReader reader_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<Record> pending_;
  Kind pendingKind_ = Kind::None;
  struct Inputs {
    teamcomm::TeamData team;
    gc::GameInfo game;
    std::int64_t nowUs = 0;
  };
  std::deque<Record> ahead_;             // read past to find a frame's inputs, not yet handed out
  std::exception_ptr aheadError_;        // a damaged record met while reading ahead
  std::optional<Inputs> pendingInputs_;  // pending_'s (a frame's)
  std::optional<Inputs> inputs_;         // the frame handed out last
  Kind holder_ = Kind::None;  // who has the record handed out last and is not done with it
  Stats stats_;
  bool endCalled_ = false;
  std::int64_t firstUs_ = -1;
  std::int64_t wallStartUs_ = 0;
};

}  // namespace recording
