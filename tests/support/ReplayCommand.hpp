// The shell command that replays a recording through the real runswift as the recording tests
// do (offline, §3.2.2: --camera replay --touch Replay --effector Null, no network threads, the
// simulator's colour table), recording what it makes to `out` and its output to `out`.out.
// `extra`: more runswift options, appended last.
#pragma once

#include <string>

namespace testsupport {

inline std::string replayCommand(const std::string& runswift, const std::string& sourceDir,
                                 const std::string& recording, const std::string& out, const std::string& logDir,
                                 const std::string& extra) {
  return runswift + " --config-dir " + sourceDir + "/config" +
         " --camera replay --touch Replay --effector Null --replay.path " + recording + " --record.path " + out +
         " --record.frameevery 0" + " --vision.colour_table " + sourceDir + "/config/vision/sim.ctable" +
         " --debug.gamecontroller false --debug.naotransmitter false --debug.naoreceiver false"
         " --debug.offnaotransmitter false --speech.output none --debug.log WARNING"
         " --debug.logpath " + logDir + " " + extra + " > " + out + ".out 2>&1";
}

}  // namespace testsupport
