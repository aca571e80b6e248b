// Perception's stage switching (debug.perception.off, robot/perception/PerceptionStages.hpp): the
// real stages, made by makePerceptionStages with some left out and run as PerceptionAdapter runs
// them (in order, on one PerceptionCycle, after the frame and Motion's section), produce every
// output of the stages that are on and none of those that are off. A stage's outputs are what
// its comment in PerceptionStages.hpp names: a cycle field or the blackboard section it writes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "blackboard/Blackboard.hpp"
#include "perception/PerceptionStages.hpp"
#include "utils/Clock.hpp"

namespace {

const std::vector<std::string> kStages = {"kinematics",   "vision",     "perception", "teamandgame",
                                          "localisation", "teamreport", "behaviour",  "taps"};
constexpr std::uint64_t kCycles = 5;
constexpr int kSecsRemaining = 321;  // the game section's marker, as TeamAndGame hands it on

// The taps' side: counts the cycles it is shown.
class CountingTap final : public recording::PerceptionTap {
 public:
  void perceptionTick(const recording::PerceptionTick&) override { ++ticks; }
  std::uint64_t ticks = 0;
};

// One run of kCycles cycles with `off` left out; for each stage, whether its outputs appeared.
std::map<std::string, bool> produced(const std::vector<std::string>& off) {
  Blackboard bb;
  MotionBlackboard m;
  m.ticks = 1;
  m.sensorTimestamp = 1'000'000;
  bb.motion.write(m);
  gc::GameInfo g;
  g.secsRemaining = kSecsRemaining;
  bb.game.write(g);
  rstime::SensorClock clock;
  clock.advanceTo(2'000'000);

  PerceptionStageSettings settings;
  auto tap = std::make_shared<CountingTap>();
  settings.tap = tap;
  settings.off = off;
  auto stages = makePerceptionStages(bb, clock, settings);
  EXPECT_EQ(stages.size(), kStages.size() - off.size());

  // The frame a detections camera (the simulator's perfect perception) delivers: a ball ahead.
  vision::VisionFrame detections;
  detections.ballSeen = true;
  detections.ball.rrValid = true;
  detections.ball.rr.distance = 1500;
  PerceptionCycle c;
  for (const auto& s : stages) s->resume(c);
  for (std::uint64_t i = 0; i < kCycles; ++i) {
    c.frame = {};
    c.frame.detections = &detections;
    c.frame.timestampUs = 1'000'000 + static_cast<std::int64_t>(i) * 33'333;
    c.newFrame = false;
    c.motion = bb.motion.read();
    for (const auto& s : stages) s->run(c);
  }

  const auto writes = [](const auto& section) { return section.version() == kCycles; };
  const auto untouched = [](const auto& section) { return section.version() == 0; };
  std::map<std::string, bool> out;
  // Each output either all there or all absent: a half-made one fails both expectations below.
  const auto both = [&](const std::string& stage, bool there, bool absent) {
    EXPECT_NE(there, absent) << stage << ": its outputs are neither all there nor all absent";
    out[stage] = there;
  };
  const float heightMm = c.perception.geometry.camera[0].heightMm();
  both("kinematics", heightMm > 100, heightMm == 0);
  both("vision", c.newFrame && c.perception.vision.ballSeen && c.perception.frames == kCycles,
       !c.newFrame && !c.perception.vision.ballSeen && c.perception.frames == 0);
  both("perception", writes(bb.perception) && bb.perception.read().cycles == kCycles, untouched(bb.perception));
  both("teamandgame", c.game.secsRemaining == kSecsRemaining && c.nowUs == 2'000'000,
       c.game.secsRemaining != kSecsRemaining && c.nowUs == 0);
  both("localisation", writes(bb.localisation), untouched(bb.localisation));
  both("teamreport", writes(bb.own), untouched(bb.own));
  both("behaviour", writes(bb.behaviour) && bb.behaviour.read().cycles == kCycles, untouched(bb.behaviour));
  both("taps", tap->ticks == kCycles, tap->ticks == 0);
  return out;
}

void expectOnlyTheseOff(const std::vector<std::string>& off) {
  const auto got = produced(off);
  for (const std::string& stage : kStages) {
    const bool isOff = std::find(off.begin(), off.end(), stage) != off.end();
    ASSERT_TRUE(got.count(stage)) << stage;
    EXPECT_EQ(got.at(stage), !isOff) << stage << (isOff ? " is off but its outputs were produced"
                                                        : " is on but its outputs are missing");
  }
}

}  // namespace

TEST(PerceptionStages, AllOnProduceEveryOutput) { expectOnlyTheseOff({}); }

TEST(PerceptionStages, VisionAndBehaviourOffLeaveTheirOutputsOnly) { expectOnlyTheseOff({"vision", "behaviour"}); }

TEST(PerceptionStages, KinematicsLocalisationAndTeamAndGameOff) {
  expectOnlyTheseOff({"kinematics", "localisation", "teamandgame"});
}

TEST(PerceptionStages, PublishingTeamReportAndTapsOff) { expectOnlyTheseOff({"perception", "teamreport", "taps"}); }

TEST(PerceptionStages, EachStageOffOnItsOwn) {
  for (const std::string& stage : kStages) {
    SCOPED_TRACE(stage);
    expectOnlyTheseOff({stage});
  }
}

TEST(PerceptionStages, AnUnknownStageIsAnErrorNamingItAndTheStages) {
  Blackboard bb;
  rstime::SensorClock clock;
  PerceptionStageSettings settings;
  settings.off = {"vision", "locaisation"};
  try {
    makePerceptionStages(bb, clock, settings);
    FAIL() << "a misspelt stage was taken";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("debug.perception.off"), std::string::npos) << what;
    EXPECT_NE(what.find("'locaisation'"), std::string::npos) << what;
    EXPECT_NE(what.find("localisation"), std::string::npos) << what;
  }
}
