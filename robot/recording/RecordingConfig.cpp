#include "recording/RecordingConfig.hpp"

namespace po = boost::program_options;

namespace recording {

void addRecordingOptions(po::options_description& desc) {
  const RecordingConfig d;
  desc.add_options()
      ("record.path", po::value<std::string>()->default_value(d.path),
       "record Perception's and Motion's inputs and outputs to this file from the start (empty: "
       "only when an Off-Nao command asks)")
      ("record.maxmb", po::value<int>()->default_value(d.maxMb),
       "size cap of a recording file in MiB (and of all record.files together: half the disk's free space)")
      ("record.files", po::value<int>()->default_value(d.files),
       "1: one file (record.path) that stops at record.maxmb; N > 1: a ring of N files PATH-0001, -0002, ... "
       "(before PATH's extension): a full file is followed by a new one and the oldest beyond N is deleted")
      ("record.frameevery", po::value<int>()->default_value(d.frameEvery),
       "record every n-th camera frame's pixels (0: none; the other records are kept every cycle)")
      ("record.sensors", po::value<bool>()->default_value(d.sensors),
       "record Motion's sensors every DCM cycle (what --touch Replay plays)")
      ("record.queuemb", po::value<int>()->default_value(d.queueMb),
       "MiB of records that may wait for the disk; beyond it records are dropped and counted")
      ("replay.path", po::value<std::string>()->default_value(d.replayPath),
       "the recording that --camera replay and --touch Replay play")
      ("replay.realtime", po::value<bool>()->default_value(d.replayRealTime),
       "replay at the recording's pace (false: as fast as Perception and Motion go)")
      ("replay.teamandgame", po::value<bool>()->default_value(d.replayTeamAndGame),
       "with --camera replay: Perception takes the team-mates' data and the game state recorded with "
       "each frame, not what the receiver threads hear now (false: the live ones)");
}

RecordingConfig recordingConfig(const po::variables_map& vm) {
  RecordingConfig c;
  c.path = options::valueOr(vm, "record.path", c.path);
  c.maxMb = static_cast<int>(options::inRange(options::valueOr(vm, "record.maxmb", c.maxMb), 1, 65536, "record.maxmb"));
  c.files = static_cast<int>(options::inRange(options::valueOr(vm, "record.files", c.files), 1, 1000, "record.files"));
  c.frameEvery = static_cast<int>(
      options::inRange(options::valueOr(vm, "record.frameevery", c.frameEvery), 0, 1000, "record.frameevery"));
  c.sensors = options::valueOr(vm, "record.sensors", c.sensors);
  c.queueMb = static_cast<int>(options::inRange(options::valueOr(vm, "record.queuemb", c.queueMb), 1, 1024, "record.queuemb"));
  c.replayPath = options::valueOr(vm, "replay.path", c.replayPath);
  c.replayRealTime = options::valueOr(vm, "replay.realtime", c.replayRealTime);
  c.replayTeamAndGame = options::valueOr(vm, "replay.teamandgame", c.replayTeamAndGame);
  return c;
}

}  // namespace recording
