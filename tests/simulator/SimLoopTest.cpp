// The whole loop (issue 4): the real runswift process and the real libagent.so in the simulator,
// on the lockstep clock, so the outcome does not depend on how loaded the machine is.
#include <gtest/gtest.h>

#include <algorithm>

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <atomic>
#include <thread>

#include "../support/RunswiftSummary.hpp"
#include "../support/TextFile.hpp"
#include "GroundTruth.hpp"
#include "SimLoopSupport.hpp"

namespace {

std::string runLog(const sim::SimulationOptions& o) { return "runswift's output: " + o.runDir + "/robot0/runswift.out"; }

// The perception thread's row of runswift's exit summary (printed when it ends): its ticks and
// restarts; none if it printed no such row.
std::optional<testsupport::ThreadRow> perceptionRow(const sim::SimulationOptions& o) {
  const auto rows = testsupport::threadRows(testsupport::readText(o.runDir + "/robot0/runswift.out"));
  const auto it = rows.find("perception");
  if (it == rows.end()) return std::nullopt;
  return it->second;
}

TEST(SimLoop, RealRunswiftHoldsTheRobotStandingForTenSeconds) {
  sim::Scenario sc = simloop::scenario("stand.scn");
  sc.duration = 10;
  const sim::SimulationOptions o = simloop::options("stand");
  sim::Simulation s(simloop::config(), sc, o);
  const sim::SimulationSummary r = s.run();
  ASSERT_EQ(r.robots.size(), 1u);
  const sim::RobotSummary& rs = r.robots[0];
  EXPECT_DOUBLE_EQ(r.simulatedSeconds, 10.0);
  EXPECT_EQ(rs.status.mode, libagent::AgentMode::Runswift) << runLog(o);
  EXPECT_FALSE(rs.everFallen) << runLog(o);
  EXPECT_GT(rs.minTorsoHeight, 0.28) << "the torso sagged: lowest " << rs.minTorsoHeight << " m";
  // Lockstep: runswift answered every one of the 1000 cycles (libagent counts the misses).
  EXPECT_GE(rs.status.counters.commandsForwarded, 1000u);
  EXPECT_EQ(rs.status.counters.missedCycles, 0u);
  EXPECT_EQ(rs.status.counters.safetySits, 0u);
  EXPECT_EQ(rs.runswift, "exit code 0") << "runswift ended badly when stopped; " << runLog(o);
}

TEST(SimLoop, KillingRunswiftMakesLibagentSitTheRobotDownWithoutFalling) {
  const sim::Scenario sc = simloop::scenario("kill.scn");  // SIGKILL at 3 s, 12 s in all
  sim::SimulationOptions o = simloop::options("kill");
  o.truthPath = o.runDir + "/truth.csv";
  auto sp = std::make_unique<sim::Simulation>(simloop::config(), sc, o);
  sim::Simulation& s = *sp;
  s.start();
  double standingTorso = 0, crouchedTorso = 0, lowestWhileSitting = 1;
  std::int64_t sitFrom = 0, relaxFrom = 0, limpFrom = 0;
  const float sitStiffness = o.agent.sitStiffness;
  while (s.world().timeUs() < 12'000'000) {
    s.cycle();
    const std::int64_t t = s.world().timeUs();
    const libagent::AgentStatus st = s.agentStatus(0);
    const float knee = s.world().sensors(0).jointStiffnesses[body::Joints::LKneePitch];
    if (t == 2'990'000) {
      standingTorso = s.world().torsoHeight(0);
      ASSERT_EQ(st.mode, libagent::AgentMode::Runswift) << runLog(o);
    }
    if (st.mode == libagent::AgentMode::SafetySit && !sitFrom) sitFrom = t;
    // The sit proper: the crouch is approached and held at agent.sit_stiffness; then the
    // stiffness ramps down (relax): the knees (and all but the hips and ankle rolls, which keep
    // agent.sit_hold_stiffness) end limp, resting on their end stops.
    if (sitFrom && !relaxFrom && knee < sitStiffness - 1e-3f) {
      relaxFrom = t;
      crouchedTorso = s.world().torsoHeight(0);
    }
    if (relaxFrom && !limpFrom && knee == 0.0f) limpFrom = t;
    if (sitFrom) {
      lowestWhileSitting = std::min(lowestWhileSitting, s.world().torsoHeight(0));
      ASSERT_FALSE(s.world().fallen(0)) << "fell after libagent took over, at " << t << " us";
    }
  }
  s.stop();
  const sim::SimulationSummary r = s.summary();
  const sim::RobotSummary& rs = r.robots[0];
  EXPECT_EQ(rs.runswift, "killed by Killed");
  EXPECT_EQ(rs.status.counters.safetySits, 1u);
  // agent.max_skips (50) cycles after the kill, libagent took over (§3.1.1).
  EXPECT_GE(sitFrom, 3'500'000);
  EXPECT_LE(sitFrom, 3'530'000);
  ASSERT_GE(relaxFrom, sitFrom + 2'000'000) << "the sit takes at least agent.sit_min_seconds";
  ASSERT_GT(limpFrom, relaxFrom);
  // Sat down, relaxed, holding the crouch until a runswift is back (or 2 clicks).
  EXPECT_EQ(rs.status.mode, libagent::AgentMode::SafetySit);
  EXPECT_GT(s.world().sensors(0).jointStiffnesses[body::Joints::LHipPitch], 0.0f);
  // It really went down into the crouch, and the torso stayed well off the carpet.
  EXPECT_LT(crouchedTorso, standingTorso - 0.05) << "standing " << standingTorso << " m";
  EXPECT_GT(lowestWhileSitting, 0.19) << "lowest torso while sitting " << lowestWhileSitting << " m";
  // The ground truth file agrees: upright every cycle, to the end (5 s after it went limp).
  sp.reset();  // closes the file
  const auto truth = sim::readGroundTruth(o.truthPath);
  ASSERT_GE(truth.size(), 1190u);
  for (const auto& f : truth) {
    const sim::ObjectTruth* robot = f.find("robot0");
    ASSERT_NE(robot, nullptr);
    ASSERT_FALSE(robot->fallen) << "fallen at " << f.timeUs << " us";
  }
  std::printf("  [kill] standing torso %.3f m, crouched %.3f m (sit %lld..%lld us, limp from %lld us); "
              "at the end: torso %.3f m, %s\n",
              standingTorso, crouchedTorso, static_cast<long long>(sitFrom), static_cast<long long>(relaxFrom),
              static_cast<long long>(limpFrom), rs.finalTorsoHeight, rs.fallen ? "fallen" : "not fallen");
}

// Two lockstep runs of the same scenario: the same trajectory, bit for bit (MuJoCo's whole state,
// every cycle), and the same ground-truth file.
TEST(SimLoop, ALockstepRunRepeatedGivesTheSameTrajectory) {
  sim::Scenario sc = simloop::scenario("stand.scn");
  sc.duration = 3;
  sc.events.push_back({});  // a push at 1.5 s, so there is motion to compare
  sc.events.back().at = 1.5;
  sc.events.back().kind = sim::ScenarioEvent::Kind::Push;
  sc.events.back().impulse = {0.8, 0.3, 0};
  std::vector<std::vector<double>> states[2];
  std::vector<sim::GroundTruthFrame> truths[2];
  for (int k = 0; k < 2; ++k) {
    sim::SimulationOptions o = simloop::options("repeat");
    o.truthPath = o.runDir + "/truth.csv";
    auto sp = std::make_unique<sim::Simulation>(simloop::config(), sc, o);
    sim::Simulation& s = *sp;
    s.start();
    const mjModel* m = s.world().model();
    for (int c = 0; c < 300; ++c) {
      s.cycle();
      const mjData* d = s.world().data();
      std::vector<double> x(d->qpos, d->qpos + m->nq);
      x.insert(x.end(), d->qvel, d->qvel + m->nv);
      states[k].push_back(std::move(x));
    }
    s.stop();
    ASSERT_EQ(s.summary().robots[0].status.counters.missedCycles, 0u) << "a lockstep wait timed out; " << runLog(o);
    ASSERT_EQ(s.summary().robots[0].status.mode, libagent::AgentMode::Runswift);
    sp.reset();  // closes the ground-truth file
    truths[k] = sim::readGroundTruth(o.truthPath);
  }
  ASSERT_EQ(states[0].size(), states[1].size());
  double moved = 0;
  for (std::size_t c = 0; c < states[0].size(); ++c) {
    ASSERT_EQ(states[0][c].size(), states[1][c].size());
    for (std::size_t i = 0; i < states[0][c].size(); ++i)
      ASSERT_EQ(states[0][c][i], states[1][c][i]) << "state " << i << " differs at cycle " << c;
  }
  ASSERT_EQ(truths[0].size(), truths[1].size());
  ASSERT_GE(truths[0].size(), 299u);
  for (std::size_t i = 0; i < truths[0].size(); ++i) {
    const auto& a = truths[0][i];
    const auto& b = truths[1][i];
    ASSERT_EQ(a.timeUs, b.timeUs);
    ASSERT_EQ(a.objects.size(), b.objects.size());
    for (std::size_t j = 0; j < a.objects.size(); ++j) {
      const auto& p = a.objects[j];
      const auto& q = b.objects[j];
      ASSERT_EQ(p.object, q.object);
      for (auto [u, v] : {std::pair{p.x, q.x}, {p.y, q.y}, {p.z, q.z}, {p.heading, q.heading}, {p.vx, q.vx}, {p.vy, q.vy}})
        ASSERT_EQ(u, v) << p.object << " at " << a.timeUs << " us";
      if (p.object == "robot0") moved = std::max(moved, std::hypot(p.vx, p.vy));
    }
  }
  EXPECT_GT(moved, 5.0) << "the push should have moved the robot (mm/s)";
}

// Two robots, two runswifts: each may get control at a different start-up cycle, yet the runs
// repeat bit for bit from t = 0, when every runswift has control (a robot whose runswift is ready
// waits for the other, not cycled).
TEST(SimLoop, TwoRobotsInLockstepRepeatBitForBit) {
  sim::Scenario sc = simloop::scenario("push.scn");  // red pushed at 3 s; blue stands
  sc.duration = 1.5;
  sc.events[0].at = 0.5;
  // Robot 1's runswift is "started by hand" (attach) some wall time after the simulator, so robot
  // 0's runswift gets control a number of start-up cycles before it. How many depends on how fast
  // the machine is (a slow start-up, e.g. under TSan, can take longer than a short delay), so the
  // later runs start it later and later until their start-up is clearly longer than the first
  // run's: each of them must repeat the first run bit for bit.
  sc.robots[1].runswift = sim::RunswiftMode::Attach;
  struct Run {
    std::uint64_t startupCycles = 0;
    std::vector<std::vector<double>> states;
  };
  auto runOnce = [&](int delayMs, Run& run) {
    const sim::SimulationOptions o = simloop::options("two");
    sim::Simulation s(simloop::config(), sc, o);
    // The "hand" is a thread that lives until the run is over (the child dies with the thread
    // that forked it, RunswiftProcess.hpp).
    std::unique_ptr<sim::RunswiftProcess> byHand;
    std::atomic<bool> started{false}, over{false};
    std::thread hand([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(delayMs));
      byHand = std::make_unique<sim::RunswiftProcess>(s.runswiftCommand(1), o.runDir + "/robot1.out");
      started = true;
      while (!over) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    });
    struct Join {
      std::atomic<bool>& over;
      std::thread& t;
      ~Join() {
        over = true;
        t.join();
      }
    } join{over, hand};
    ::testing::internal::CaptureStdout();  // the attach hint
    s.start();
    ::testing::internal::GetCapturedStdout();
    ASSERT_TRUE(started);
    run.startupCycles = s.summary().startupCycles;
    const mjModel* m = s.world().model();
    for (int c = 0; c < 150; ++c) {
      s.cycle();
      const mjData* d = s.world().data();
      run.states.emplace_back(d->qpos, d->qpos + m->nq);
    }
    s.stop();
    for (const auto& rs : s.summary().robots) {
      ASSERT_EQ(rs.status.counters.missedCycles, 0u) << runLog(o);
      ASSERT_EQ(rs.status.mode, libagent::AgentMode::Runswift);
    }
    ASSERT_TRUE(byHand->waitFor(5000)) << "the attached runswift is stopped with the others";
  };
  auto sameStates = [](const Run& a, const Run& b) {
    ASSERT_EQ(a.states.size(), 150u);
    ASSERT_EQ(b.states.size(), a.states.size());
    for (std::size_t c = 0; c < a.states.size(); ++c) {
      ASSERT_EQ(a.states[c].size(), b.states[c].size());
      for (std::size_t i = 0; i < a.states[c].size(); ++i)
        ASSERT_EQ(a.states[c][i], b.states[c][i]) << "qpos " << i << " differs at cycle " << c;
    }
  };
  Run first;
  runOnce(100, first);
  if (HasFatalFailure()) return;
  std::uint64_t longest = 0;
  for (const int delayMs : {600, 1500, 3500}) {
    Run later;
    runOnce(delayMs, later);
    if (HasFatalFailure()) return;
    std::printf("  [two] start-up cycles: %llu with robot 1 started after 100 ms, %llu after %d ms\n",
                static_cast<unsigned long long>(first.startupCycles),
                static_cast<unsigned long long>(later.startupCycles), delayMs);
    sameStates(first, later);
    if (HasFatalFailure()) return;
    longest = std::max(longest, later.startupCycles);
    if (later.startupCycles > first.startupCycles + 10) break;
  }
  EXPECT_GT(longest, first.startupCycles + 10) << "no later run had a clearly longer start-up to compare with";
}

// runswift with --camera sim: its Perception thread is clocked by the simulator's frames (one
// tick per frame of the selected camera; cameras = on renders only that one, issue 15: so one
// frame per frame time, and Perception still cycles at 30 Hz), and the robot still stands.
TEST(SimLoop, RunswiftReadsTheSimulatedCamerasThroughSimCamera) {
  sim::Scenario sc = simloop::scenario("cameras.scn");
  sc.duration = 3;
  const sim::SimulationOptions o = simloop::options("cams");
  std::uint64_t frames = 0;
  {
    sim::Simulation s(simloop::config(), sc, o);
    const sim::SimulationSummary r = s.run();
    const sim::RobotSummary& rs = r.robots[0];
    ASSERT_EQ(rs.runswift, "exit code 0") << runLog(o);
    EXPECT_EQ(rs.status.mode, libagent::AgentMode::Runswift);
    EXPECT_FALSE(rs.everFallen);
    frames = rs.cameraFrames;  // one camera rendered per frame time (start-up and stop included)
    EXPECT_GE(frames, 90u);
  }
  // runswift's own summary (printed when it ends): the perception thread's ticks and restarts.
  const auto row = perceptionRow(o);
  ASSERT_TRUE(row) << "no perception line in " << runLog(o);
  const long ticks = static_cast<long>(row->ticks);
  EXPECT_EQ(row->restarts, 0u) << "SimCamera errors restart the perception thread; " << runLog(o);
  EXPECT_GE(ticks, static_cast<long>(frames * 8 / 10)) << "one tick per frame of the selected camera";
  EXPECT_LE(ticks, static_cast<long>(frames + 3));
}

// Perfect perception (cameras = perfect, runswift --camera perfect): nothing is rendered, the
// simulator's detections clock runswift's Perception thread (up to 30 per simulated second: at
// most one tick per frame) and go through to localisation; runswift ends cleanly.
TEST(SimLoop, PerfectPerceptionFeedsRunswiftsPerceptionWithoutRendering) {
  sim::Scenario sc = simloop::scenario("cameras.scn");
  sc.duration = 3;
  sc.cameraMode = sim::CameraMode::Perfect;
  const sim::SimulationOptions o = simloop::options("perfect");
  std::uint64_t frames = 0;
  {
    sim::Simulation s(simloop::config(), sc, o);
    const std::vector<std::string> cmd = s.runswiftCommand(0);
    EXPECT_NE(std::find(cmd.begin(), cmd.end(), "perfect"), cmd.end());
    const sim::SimulationSummary r = s.run();
    ASSERT_EQ(r.robots[0].runswift, "exit code 0") << runLog(o);
    frames = r.robots[0].cameraFrames;
    EXPECT_GE(frames, 90u);
  }
  const auto row = perceptionRow(o);
  ASSERT_TRUE(row) << "no perception line in " << runLog(o);
  const long ticks = static_cast<long>(row->ticks);
  EXPECT_EQ(row->restarts, 0u) << runLog(o);
  // Each tick takes a newer detections frame than the one before (SimCamera never hands the same
  // frame twice), so there are never more ticks than frames. Fewer is timing, not a defect: the
  // lockstep clock waits for Motion only, so a Perception slower than the simulation misses
  // frames (3 s simulated in 0.6 s wall: about 75 ticks for 95 frames idle, 50-55 under TSan, 12
  // under TSan beside another test), so how many is printed; it must have ticked on them at all.
  std::printf("  [perfect] %ld perception ticks for %llu detections frames\n", ticks,
              static_cast<unsigned long long>(frames));
  EXPECT_GE(ticks, 1) << "Perception never ticked on the detections; " << runLog(o);
  EXPECT_LE(ticks, static_cast<long>(frames + 3)) << "at most one tick per detections frame";
}

// A camera calibration Off-Nao sends to a simulated robot is saved in that robot's run folder,
// not in the checkout's config/ where every later simulation on the host would read it back;
// a scenario that names its own file keeps it (and the option is not given twice, which
// runswift's command line refuses).
TEST(SimLoop, CameraCalibrationsStayInTheRobotsRunFolder) {
  sim::Scenario sc = simloop::scenario("cameras.scn");
  const sim::SimulationOptions o = simloop::options("offsets");
  auto offsetsFiles = [](const std::vector<std::string>& cmd) {
    std::vector<std::string> files;
    for (std::size_t i = 0; i + 1 < cmd.size(); ++i)
      if (cmd[i] == "--kinematics.offsetsfile") files.push_back(cmd[i + 1]);
    return files;
  };
  {
    sim::Simulation s(simloop::config(), sc, o);
    EXPECT_EQ(offsetsFiles(s.runswiftCommand(0)), std::vector<std::string>{o.runDir + "/robot0/camera-offsets.cfg"});
  }
  sc.robots.at(0).args = {"--kinematics.offsetsfile", "/tmp/mine.cfg"};
  sim::Simulation s(simloop::config(), sc, o);
  EXPECT_EQ(offsetsFiles(s.runswiftCommand(0)), std::vector<std::string>{"/tmp/mine.cfg"});
}

}  // namespace
