// The body generators and the switching rules of §6.3.3.
#include <gtest/gtest.h>

#include <cmath>

#include "motion/generator/ActionGenerator.hpp"
#include "motion/generator/ClippedGenerator.hpp"
#include "motion/generator/DistributedGenerator.hpp"
#include "motion/generator/Poses.hpp"
#include "motion/generator/StandGenerator.hpp"
#include "types/Coords.hpp"

using Body = ActionCommand::Body;
using namespace body::Joints;

namespace {

ActionCommand::All ask(Body::ActionType t) {
  ActionCommand::All a;
  a.body.actionType = t;
  return a;
}

// A generator that needs `stopTicks` cycles to stop once asked (a walk finishing its step).
class Slowstop : public Generator {
 public:
  explicit Slowstop(int stopTicks) : stopTicks_(stopTicks) {}
  JointValues makeJoints(const ActionCommand::All&, const SensorValues& s, Odometry&) override {
    if (stopping_ && left_ > 0) --left_;
    JointValues j;
    j.angles = s.jointAngles;
    j.stiffnesses.fill(1);
    ++ticks;
    return j;
  }
  bool isActive() const override { return !stopping_ || left_ > 0; }
  void stop() override {
    if (!stopping_) left_ = stopTicks_;
    stopping_ = true;
    ++stops;
  }
  void reset() override {
    stopping_ = false;
    ++resets;
  }
  int ticks = 0, stops = 0, resets = 0;

 private:
  int stopTicks_, left_ = 0;
  bool stopping_ = false;
};

// One cycle of `g` asked for `request`, every sensor at 0 (the odometry it writes is not looked at).
JointValues tick(Generator& g, const ActionCommand::All& request = {}) {
  SensorValues s;
  Odometry o;
  return g.makeJoints(request, s, o);
}

std::string posLine(float kneeDeg, float ms) {
  std::string s;
  for (std::size_t j = 0; j < NUM; ++j) {
    float v = 0;
    if (j == LKneePitch || j == RKneePitch) v = kneeDeg;
    if (j == LShoulderRoll) v = 10;
    if (j == RShoulderRoll) v = -10;
    if (j == LElbowRoll) v = -10;
    if (j == RElbowRoll) v = 10;
    s += std::to_string(v) + " ";
  }
  return s + std::to_string(ms) + "\n";
}

}  // namespace

TEST(PosFile, ParsesDegreesAndDurations) {
  const auto frames = parsePos("# comment\n" + posLine(60, 500) + "\n" + posLine(20, 250), "t.pos");
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_NEAR(frames[0].angles[LKneePitch], units::deg2rad(60), 1e-6);
  EXPECT_FLOAT_EQ(frames[1].durationMs, 250);
  EXPECT_FLOAT_EQ(frames[0].stiffness, 1.0f);
}

TEST(PosFile, ErrorsNameFileAndLine) {
  auto err = [](const std::string& text) {
    try {
      parsePos(text, "bad.pos");
    } catch (const PosFileError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(err("# c\n1 2 3\n").find("bad.pos:2: expected 21 joint angles"), std::string::npos);
  EXPECT_NE(err(posLine(60, 0)).find("bad.pos:1: the duration must be positive"), std::string::npos);
  EXPECT_NE(err(posLine(400, 10)).find("KneePitch"), std::string::npos);
  std::string nan = posLine(60, 10);
  nan.replace(0, 1, "x");
  EXPECT_NE(err(nan).find("is not a number"), std::string::npos);
  EXPECT_NE(err("# only comments\n").find("no keyframes"), std::string::npos);
  EXPECT_THROW(loadPosFile("/nonexistent/x.pos"), PosFileError);
}

TEST(PosFile, ShippedScriptsParse) {
  for (const char* f : {"goalieSit.pos"})
    EXPECT_NO_THROW(loadPosFile(std::string(RUNSWIFT_POS_DIR) + "/" + f)) << f;
}

TEST(ActionGenerator, ReachesEachKeyframeOnTime) {
  ActionGenerator g("t", parsePos(posLine(60, 500) + posLine(20, 250), "t"));
  JointValues j;
  for (int i = 0; i < 50; ++i) j = tick(g);
  EXPECT_NEAR(j.angles[LKneePitch], units::deg2rad(60), 1e-4);
  EXPECT_TRUE(g.isActive());
  for (int i = 0; i < 25; ++i) j = tick(g);
  EXPECT_NEAR(j.angles[LKneePitch], units::deg2rad(20), 1e-4);
  EXPECT_FALSE(g.isActive());
  g.stop();  // ignored: scripts play to the end
  g.reset();
  j = tick(g);
  EXPECT_TRUE(g.isActive());
  EXPECT_LT(j.angles[LKneePitch], units::deg2rad(1));  // starts again from the measured pose
}

// Issue 16: a keyframe with a hold waits for the measured angles, not only for its time.
TEST(ActionGenerator, HoldWaitsUntilTheJointsArriveOrStall) {
  std::string held = posLine(60, 500);
  held.insert(held.size() - 1, " 1 800");  // stiffness 1, hold up to 800 ms
  const auto script = parsePos(held + posLine(20, 250), "t");
  ASSERT_FLOAT_EQ(script[0].holdMs, 800);
  Odometry o;
  JointValues j;
  {  // The knees lag: still 30 deg short after the 500 ms, moving: the pose is held.
    ActionGenerator g("t", script);
    SensorValues s;
    for (int i = 0; i < 50; ++i) j = g.makeJoints({}, s, o);
    for (int i = 0; i < 20; ++i) {
      s.jointAngles[LKneePitch] = s.jointAngles[RKneePitch] = units::deg2rad(30.0f + i);
      j = g.makeJoints({}, s, o);
    }
    EXPECT_EQ(g.keyframe(), 0u);
    EXPECT_NEAR(j.angles[LKneePitch], units::deg2rad(60), 1e-4);
    // Arrived (within 2.9 deg, the other joints at their 0 and +-10 deg targets): next keyframe.
    s.jointAngles[LShoulderRoll] = units::deg2rad(10);
    s.jointAngles[RShoulderRoll] = units::deg2rad(-10);
    s.jointAngles[LElbowRoll] = units::deg2rad(-10);
    s.jointAngles[RElbowRoll] = units::deg2rad(10);
    s.jointAngles[LKneePitch] = s.jointAngles[RKneePitch] = units::deg2rad(59);
    j = g.makeJoints({}, s, o);
    EXPECT_EQ(g.keyframe(), 1u);
  }
  {  // Stalled (nothing moves, far from the pose): released after the 50 ms still window.
    ActionGenerator g("t", script);
    SensorValues s;
    int ticks = 0;
    while (g.keyframe() == 0 && ticks < 200) j = g.makeJoints({}, s, o), ++ticks;
    EXPECT_GE(ticks, 50 + ActionGenerator::kStillCycles);
    EXPECT_LE(ticks, 50 + ActionGenerator::kStillCycles + 2);
  }
  {  // Still moving at the end of the hold: released by the hold's time (800 ms).
    ActionGenerator g("t", script);
    SensorValues s;
    int ticks = 0;
    while (g.keyframe() == 0 && ticks < 300) {
      s.jointAngles[LKneePitch] = units::deg2rad(0.2f * static_cast<float>(ticks % 100));  // 20 deg/s
      j = g.makeJoints({}, s, o), ++ticks;
    }
    EXPECT_EQ(ticks, 50 + 80);
  }
}

TEST(PosFile, HoldIsChecked) {
  std::string bad = posLine(60, 500);
  bad.insert(bad.size() - 1, " 1 -5");
  try {
    parsePos(bad, "h.pos");
    ADD_FAILURE() << "a negative hold parsed";
  } catch (const PosFileError& e) {
    EXPECT_NE(std::string(e.what()).find("h.pos:1: the hold"), std::string::npos) << e.what();
  }
}

TEST(StandGenerator, ReachesStandWithoutExceedingItsSpeed) {
  StandGenerator g(500, 0.5f, 1.0f);
  SensorValues s;  // all joints at 0
  Odometry o;
  JointValues prev;
  prev.angles = s.jointAngles;
  int ticks = 0;
  while (ticks < 1000) {
    const JointValues j = g.makeJoints({}, s, o);
    ++ticks;
    for (std::size_t k = 0; k < NUM; ++k)
      EXPECT_LE(std::abs(j.angles[k] - prev.angles[k]), limits[k].maxVelocity * 0.5f * 0.01f + 1e-5)
          << names[k];
    prev = j;
    if (!g.isActive()) break;
  }
  const auto stand = poses::stand();
  for (std::size_t k = 0; k < NUM; ++k) EXPECT_NEAR(prev.angles[k], stand[k], 1e-5) << names[k];
  EXPECT_GE(ticks, 50);  // at least its minimum duration
}

TEST(ClippedGenerator, ClipsRangeVelocityAndNaN) {
  class Wild : public Generator {
   public:
    JointValues makeJoints(const ActionCommand::All&, const SensorValues&, Odometry&) override {
      JointValues j;
      j.angles.fill(100.0f);  // far out of every range
      j.angles[HeadYaw] = std::nanf("");
      j.stiffnesses.fill(1);
      return j;
    }
    bool isActive() const override { return true; }
    void stop() override {}
    void reset() override {}
  };
  ClippedGenerator g(std::make_unique<Wild>());
  JointValues j = tick(g);
  EXPECT_FLOAT_EQ(j.angles[HeadYaw], 0.0f);  // NaN holds the previous (measured) angle
  for (std::size_t k = 1; k < NUM; ++k) {
    const float expected = std::clamp(0.0f, limits[k].min, limits[k].max) + limits[k].maxVelocity * 0.01f;
    EXPECT_NEAR(j.angles[k], std::min(expected, limits[k].max), 1e-5) << names[k];
  }
  for (int i = 0; i < 200; ++i) j = tick(g);
  for (std::size_t k = 1; k < NUM; ++k) EXPECT_FLOAT_EQ(j.angles[k], limits[k].max) << names[k];
  EXPECT_GT(g.clippedRange(), 0u);
  EXPECT_GT(g.clippedVelocity(), 0u);
  EXPECT_GT(g.rejectedNaN(), 0u);
}

TEST(DistributedGenerator, EqualPriorityWaitsForTheRunningActionToStop) {
  DistributedGenerator d;
  auto walk = std::make_shared<Slowstop>(5);
  d.set(Body::WALK, walk);
  d.set(Body::STAND, std::make_shared<StandGenerator>(100, 0.5f, 1));
  tick(d, ask(Body::WALK));
  EXPECT_EQ(d.current(), Body::WALK);
  int ticks = 0;
  while (d.current() == Body::WALK && ticks < 100) {
    tick(d, ask(Body::STAND));
    ++ticks;
  }
  EXPECT_EQ(d.current(), Body::STAND);
  EXPECT_GE(ticks, 5);  // it waited for the walk to finish stopping
}

TEST(DistributedGenerator, ActionsOfOneGeneratorChangeWithoutStoppingIt) {
  // FAST and WALK share the FastWalk (walk/WalkGenerators.cpp): going from one to the other
  // must neither stop the walk nor reset it, or the robot stands still and starts again.
  DistributedGenerator d;
  auto walk = std::make_shared<Slowstop>(50);
  d.set(Body::FAST, walk);
  d.set(Body::WALK, walk);
  tick(d, ask(Body::FAST));
  tick(d, ask(Body::WALK));
  EXPECT_EQ(d.current(), Body::WALK);
  EXPECT_TRUE(walk->isActive());
  EXPECT_EQ(walk->stops, 0);
  EXPECT_EQ(walk->resets, 1);  // only the first switch, from DEAD
  tick(d, ask(Body::FAST));
  EXPECT_EQ(d.current(), Body::FAST);
  EXPECT_EQ(walk->stops, 0);
  EXPECT_EQ(walk->resets, 1);
  // A different generator of the same priority still waits for the walk to stop.
  d.set(Body::KICK, std::make_shared<Slowstop>(1));
  tick(d, ask(Body::KICK));
  EXPECT_EQ(d.current(), Body::FAST);
  EXPECT_EQ(walk->stops, 1);
}

TEST(DistributedGenerator, HigherPriorityInterruptsAtOnce) {
  DistributedGenerator d;
  d.set(Body::WALK, std::make_shared<Slowstop>(1000));
  d.set(Body::GETUP_FRONT, std::make_shared<ActionGenerator>("g", parsePos(posLine(60, 500), "g")), true);
  tick(d, ask(Body::WALK));
  tick(d, ask(Body::GETUP_FRONT));
  EXPECT_EQ(d.current(), Body::GETUP_FRONT);
  // ... and DEAD interrupts even a get-up.
  tick(d, ask(Body::DEAD));
  EXPECT_EQ(d.current(), Body::DEAD);
}

TEST(DistributedGenerator, NoneKeepsTheRunningActionAndMissingOnesStand) {
  DistributedGenerator d;
  d.set(Body::STAND, std::make_shared<StandGenerator>(100, 0.5f, 1));
  tick(d, ask(Body::STAND));
  tick(d, ask(Body::NONE));
  EXPECT_EQ(d.current(), Body::STAND);
  tick(d, ask(Body::KICK));  // no kick in this tree
  EXPECT_EQ(d.current(), Body::STAND);
}

TEST(DistributedGenerator, HeadFollowsRequestUnlessTheBodyUsesIt) {
  DistributedGenerator d;
  d.set(Body::STAND, std::make_shared<StandGenerator>(100, 0.5f, 1));
  ActionCommand::All a = ask(Body::STAND);
  a.head.yaw = 0.5f;
  JointValues j;
  for (int i = 0; i < 100; ++i) j = tick(d, a);
  EXPECT_NEAR(j.angles[HeadYaw], 0.5f, 1e-5);
}

TEST(StandardGenerators, BuildFromTheShippedScripts) {
  auto g = makeStandardGenerators(RUNSWIFT_POS_DIR);
  JointValues j;
  for (int i = 0; i < 300; ++i) j = tick(*g, ask(Body::INITIAL));
  EXPECT_GT(j.angles[LKneePitch], 0.5f);  // on its way to the 60 degree stand
}
