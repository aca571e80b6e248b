// Offline replay (issue 18): a short run recorded in the simulator (the real runswift and
// libagent.so, the rendered camera, lockstep) is replayed twice through runswift with
// --camera replay --touch Replay --effector Null, each replay recording what Perception made of
// it. Both replays must give the same detections, kinematics, estimates and commands, on the
// recording's clock; a recording cut mid-record replays up to the cut. How fast the replay went
// (frames a second through vision and localisation) is printed, never asserted.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../support/ReplayCommand.hpp"
#include "SimLoopSupport.hpp"
#include "recording/RecordCodec.hpp"
#include "recording/RecordingFile.hpp"
#include "../support/TextFile.hpp"

namespace {

using namespace recording;

struct Replayed {
  int exitCode = -1;
  std::string output;
  double wallSeconds = 0;
  std::vector<json> perception;  // the replay's perception records
};


Replayed replay(const std::string& recording, const std::string& out, const std::string& dir,
                const std::string& extra = "") {
  const std::string log = out + ".out";
  const std::string cmd = testsupport::replayCommand(RUNSWIFT_PATH, SOURCE_DIR, recording, out, dir, extra);
  Replayed r;
  const auto t0 = std::chrono::steady_clock::now();
  const int status = std::system(cmd.c_str());
  r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.output = testsupport::readText(log);
  if (std::filesystem::exists(out)) {
    RecordingReader reader(out);
    while (auto rec = reader.next())
      if (rec->type == "perception") r.perception.push_back(rec->body);
  }
  return r;
}

// The parts of a perception record replays must agree on.
json outputs(const json& p) {
  return {{"us", p.at("us")},          {"newFrame", p.at("newFrame")},     {"frameUs", p.at("frameUs")},
          {"motion", p.at("motion")}, {"kinematics", p.at("kinematics")}, {"detections", p.at("detections")},
          {"localisation", p.at("localisation")}, {"action", p.at("action")}};
}

TEST(Replay, ASimulatorRecordingReplaysTwiceToTheSameDetectionsAndEstimates) {
  // 1. Record 3 simulated seconds: one robot standing at (-1.5 m, 0) facing along the field, its
  // selected (top) camera rendered.
  sim::Scenario sc = simloop::scenario("cameras.scn");
  sc.duration = 3;
  sim::SimulationOptions o = simloop::options("replay");
  const std::string dir = o.runDir;
  const std::string rec = dir + "/sim.rsrec";
  for (const char* a : {"--record.path", rec.c_str()}) o.runswiftArgs.emplace_back(a);
  {
    sim::Simulation s(simloop::config(), sc, o);
    s.run();
  }
  ASSERT_TRUE(std::filesystem::exists(rec)) << testsupport::readText(dir + "/robot0/runswift.out");
  std::int64_t firstUs = INT64_MAX, lastUs = 0;
  int frames = 0, sensors = 0;
  std::vector<json> recorded;  // the run's own perception records
  {
    RecordingReader r(rec);
    while (auto x = r.next()) {
      if (x->type == "camera") ++frames;
      if (x->type == "perception") recorded.push_back(x->body);
      if (x->type != "sensors") continue;
      ++sensors;
      const std::int64_t us = x->body.at("us").get<std::int64_t>();
      firstUs = std::min(firstUs, us);
      lastUs = std::max(lastUs, us);
    }
  }
  std::printf("recorded %.1f simulated s: %d sensor frames, %d camera frames, %llu bytes\n", sc.duration, sensors,
              frames, static_cast<unsigned long long>(std::filesystem::file_size(rec)));
  ASSERT_GT(frames, 60);
  ASSERT_GT(sensors, 200);

  // 2. Replay it twice.
  const Replayed a = replay(rec, dir + "/replay1.rsrec", dir);
  const Replayed b = replay(rec, dir + "/replay2.rsrec", dir);
  ASSERT_EQ(a.exitCode, 0) << a.output;
  ASSERT_EQ(b.exitCode, 0) << b.output;
  EXPECT_NE(a.output.find("replay: " + rec + ", " + std::to_string(sensors) + " sensor frames and " +
                          std::to_string(frames) + " camera frames played; end of the recording"),
            std::string::npos)
      << a.output;
  ASSERT_EQ(a.perception.size(), b.perception.size());
  int withFrame = 0, posts = 0, linePoints = 0, differing = 0;
  for (std::size_t i = 0; i < a.perception.size(); ++i) {
    const json x = outputs(a.perception[i]), y = outputs(b.perception[i]);
    if (x != y && differing++ < 3) ADD_FAILURE() << "perception record " << i << " differs:\n" << x.dump() << "\n" << y.dump();
    if (x["newFrame"].get<bool>()) ++withFrame;
    posts += static_cast<int>(x["detections"]["posts"].size());
    linePoints += static_cast<int>(x["detections"]["linePoints"].size());
    // On the recording's clock (the simulator's), not this machine's.
    const std::int64_t us = x["us"].get<std::int64_t>();
    EXPECT_GE(us, firstUs);
    EXPECT_LE(us, lastUs);
  }
  EXPECT_EQ(differing, 0);
  EXPECT_EQ(withFrame, frames);  // vision ran on every recorded frame, once
  // How close the replay comes to the run itself (printed: the recorded run's Perception read
  // Motion's section at moments a replay does not reproduce exactly).
  int sameAsRecorded = 0;
  for (std::size_t i = 0; i < a.perception.size() && i < recorded.size(); ++i)
    if (a.perception[i].at("detections") == recorded[i].at("detections")) ++sameAsRecorded;
  std::printf("replay: %zu perception cycles (%d on a frame: %d goal posts, %d field-line points) in %.2f s and "
              "%.2f s of wall time (start-up included): %.0f and %.0f frames/s; detections as in the recorded run "
              "in %d of %zu cycles\n",
              a.perception.size(), withFrame, posts, linePoints, a.wallSeconds, b.wallSeconds, withFrame / a.wallSeconds,
              withFrame / b.wallSeconds, sameAsRecorded, recorded.size());
  // The robot stands looking along the field at the far goal (its top camera: the ball near its feet
  // is out of view): vision must have found the posts and field lines in the replayed frames.
  EXPECT_GT(posts, withFrame / 2);
  EXPECT_GT(linePoints, withFrame);

  // 3. At the recording's pace: never faster than the recording took (a loaded machine only makes
  // it slower, so only the lower bound is checked; the figure is printed).
  const Replayed rt = replay(rec, dir + "/replay-rt.rsrec", dir, "--replay.realtime true");
  ASSERT_EQ(rt.exitCode, 0) << rt.output;
  const double spanS = static_cast<double>(lastUs - firstUs) / 1e6;
  std::printf("replay.realtime: %.2f s of recording in %.2f s of wall time\n", spanS, rt.wallSeconds);
  EXPECT_GE(rt.wallSeconds, 0.95 * spanS);
  ASSERT_EQ(rt.perception.size(), a.perception.size());
  for (std::size_t i = 0; i < a.perception.size(); ++i)
    EXPECT_EQ(outputs(rt.perception[i]), outputs(a.perception[i])) << "cycle " << i << " at real time";

  // 4. Cut inside its last record: the replay plays every whole record and says where it stopped.
  const std::uintmax_t size = std::filesystem::file_size(rec);
  std::filesystem::resize_file(rec, size - 1000);
  const Replayed c = replay(rec, dir + "/replay3.rsrec", dir);
  EXPECT_EQ(c.exitCode, 0) << c.output;
  EXPECT_NE(c.output.find("record cut short"), std::string::npos) << c.output;
  EXPECT_NE(c.output.find(rec), std::string::npos);
  EXPECT_GE(c.perception.size() + 2, a.perception.size());
}

TEST(Replay, WithoutAFileOrWithANonRecordingRunswiftSaysSoAndStops) {
  const std::string dir = simloop::options("replaybad").runDir;
  std::filesystem::create_directories(dir);
  const std::string junk = dir + "/junk.rsrec";
  std::ofstream(junk) << "not a recording at all";
  const Replayed r = replay(junk, dir + "/x.rsrec", dir);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("recording " + junk + ": at byte 0: not a runswift recording"), std::string::npos) << r.output;
  const Replayed m = replay(dir + "/absent.rsrec", dir + "/y.rsrec", dir);
  EXPECT_EQ(m.exitCode, 2);
  EXPECT_NE(m.output.find("absent.rsrec: at byte 0: no such file"), std::string::npos) << m.output;
}

}  // namespace
