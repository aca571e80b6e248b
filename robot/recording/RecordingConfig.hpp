// The recording and replay options (issue 18): record.* and replay.*.
#pragma once

#include <cstdint>
#include <string>

#include "utils/options.hpp"

namespace recording {

struct RecordingConfig {
  std::string path;           // record.path: record from the start to this file ("" = not)
  int maxMb = 200;            // record.maxmb: a file's size cap (the Nao has little disk)
  int files = 1;              // record.files: 1, one file that stops at its cap; N > 1, a ring of
                              // N files (Recorder.hpp): the oldest is deleted when a new one opens
  int frameEvery = 1;         // record.frameevery: every n-th camera frame (0: none)
  bool sensors = true;        // record.sensors: Motion's every DCM cycle
  int queueMb = 16;           // record.queuemb: what may wait for the disk before records are dropped

  std::string replayPath;     // replay.path: the recording --camera replay / --touch Replay read
  bool replayRealTime = false;  // replay.realtime: at the recording's pace (else as fast as it can)
  bool replayTeamAndGame = true;  // replay.teamandgame: Perception gets the recorded team and game
};

void addRecordingOptions(options::po::options_description& desc);
// std::invalid_argument naming the key on a bad value.
RecordingConfig recordingConfig(const options::po::variables_map& vm);

}  // namespace recording
