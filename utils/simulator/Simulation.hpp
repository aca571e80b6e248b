// The simulator proper (issue 4, "The DCM, as NaoQi would run it"): a SimWorld, libagent.so
// loaded once (dcmhost::AgentLibrary, the same dlopen path NaoQi takes) and one Agent per
// robot with its own block names, each over a SimDcm; the runswift processes the scenario
// needs; the cameras' shared memory; the scenario's events; the ground truth.
//
// Each 10 ms cycle, as NaoQi's DCM does it (§3.1.1): [pace or wait] every Agent's pre-cycle
// (commands to the world), the scenario's events due, one SimWorld::step10ms(), every Agent's
// post-cycle (sensors to runswift), then the cameras if a frame is due (30 frames/s of DCM time).
//
// Clocks (ClockMode):
//   RealTime  cycles paced to the wall clock, as on a robot.
//   Lockstep  before each pre-cycle, wait (at most lockstepTimeoutUs of wall time) until every
//             live runswift has answered the last sensor frame: runs are reproducible and as
//             fast or slow as the machine allows.
//
// Start-up: a robot is placed standing, but libagent holds it limp until its runswift has
// attached and been granted control (§3.1.1); on a real field someone holds the robot meanwhile.
// So the world stays frozen (not stepped: the robot stays as placed) while Agents cycle, until
// every robot with a runswift has its first command forwarded; then the scenario's t = 0 begins.
// The DCM clock (sensor and camera timestamps) runs from dcmStartUs through the start-up too:
//   DCM time = dcmStartUs + 10 ms x (start-up cycles) + scenario time.
#pragma once

#include <cstdint>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "CameraFeed.hpp"
#include "FrameClock.hpp"
#include "LoadedAgent.hpp"
#include "RunswiftProcess.hpp"
#include "Scenario.hpp"
#include "SimDcm.hpp"
#include "SimWorld.hpp"
#include "core/AgentStatus.hpp"
#include "perception/vision/VisionTypes.hpp"

namespace sim {

class Match;
class PerfectVision;

struct SimulationOptions {
  std::string agentLibrary;  // libagent.so
  std::string runswift;      // the runswift binary (RunswiftMode::Start)
  std::string sourceDir;     // its --config-dir is sourceDir/config, its .pos files sourceDir/config/pos
  std::string runDir;        // runswift logs, one folder per robot
  std::string tag;           // IPC names: /rs-sim-<tag>-r<i>-{memory,semaphore,camera}
  std::string truthPath;     // ground truth CSV ("" none)
  // Each rendered frame's true camera pose (CSV, "" none): issue 13 compares runswift's
  // kinematic camera pose with it (utils/localisation/camera_pose_error.py).
  std::string cameraTruthPath;
  std::vector<std::string> runswiftArgs;  // for every started runswift, after the scenario's
  libagent::AgentConfig agent;            // names are set per robot
  rstime::Microseconds lockstepTimeoutUs = 2'000'000;  // generous: a loaded 2-core box
  double startupTimeoutS = 60;   // wall seconds for every runswift to take control
  double attachTimeoutS = 0;     // the same with a runswift started by hand (0: wait for ever)
  double stopTimeoutS = 5;       // wall seconds for runswift to end after SIGTERM, then SIGKILL
  rstime::Microseconds dcmStartUs = 1'000'000;
  bool echoAgentLog = false;
  bool verbose = true;  // progress lines on stdout
  const volatile int* interrupted = nullptr;  // set (by a signal handler) to stop early
};

struct RobotSummary {
  libagent::AgentStatus status;  // as the scenario ended (before the runswifts were stopped)
  bool fallen = false;
  bool everFallen = false;
  double minTorsoHeight = 0;  // m, since t = 0
  double finalTorsoHeight = 0;
  ObjectTruth start, end;     // true poses at t = 0 and at the end (mm, rad)
  double turned = 0;          // rad turned since t = 0, anticlockwise positive (not wrapped)
  // Over the second half of the scenario (start-up and stand-up over): a walk's steady speed.
  double secondHalfSeconds = 0, secondHalfMoved = 0 /* mm */, secondHalfTurned = 0 /* rad */;
  std::string runswift;       // "exit code 0", "killed by Killed", "attached (pid 123)", "none"
  std::uint64_t cameraFrames = 0;
};

struct SimulationSummary {
  double simulatedSeconds = 0;
  double wallSeconds = 0;        // of the scenario, without start-up
  double startupWallSeconds = 0;
  std::uint64_t startupCycles = 0;
  std::vector<RobotSummary> robots;
  ObjectTruth ballStart, ballEnd;  // the ball's true state at t = 0 and at the end (mm)
};

class Simulation {
 public:
  // Builds the world and the Agents. Throws std::runtime_error (ConfigError, ScenarioError...).
  Simulation(const SimConfig& config, Scenario scenario, SimulationOptions options);
  ~Simulation();  // stops whatever still runs
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Starts the runswifts and cycles until every one has control (frozen world). Throws if one
  // dies or the start-up timeout passes, naming the robot and its log.
  void start();
  // One 10 ms cycle of the running scenario.
  void cycle();
  // start(), cycles until the scenario's duration, stop().
  SimulationSummary run();
  // SIGTERMs the started runswifts (cycling the Agents meanwhile so they can shut down), SIGKILLs
  // the ones that do not end. Idempotent.
  void stop();
  SimulationSummary summary() const;

  SimWorld& world() { return *world_; }
  const Scenario& scenario() const { return scenario_; }
  int robotCount() const { return static_cast<int>(robots_.size()); }
  libagent::AgentStatus agentStatus(int robot) const;
  // The DCM clock now (µs).
  rstime::Microseconds dcmNowUs() const { return dcmNowUs_; }
  // The block names and camera block of a robot (for --attach and tests).
  agentblock::BlockNames names(int robot) const;
  std::string cameraName(int robot) const;
  // The runswift command line the simulator runs for a robot (also what --attach prints).
  std::vector<std::string> runswiftCommand(int robot) const;
  // SIGKILLs robot's runswift now (as the 'kill' event).
  void killRunswift(int robot, int sig);
  // The match a [match] scenario plays (its referee, GameController and results), else null.
  const Match* match() const { return match_.get(); }

 private:
  struct Robot;
  void dcmCycle(bool stepWorld);
  void applyEvents();
  void renderCameras();
  void writeCameraTruth(int robot, int camera);
  pid_t runswiftPid(int robot) const;

  SimConfig config_;
  Scenario scenario_;
  SimulationOptions options_;
  std::unique_ptr<SimWorld> world_;
  std::unique_ptr<Match> match_;
  // This simulation's GameController and team ports (MatchSetup's, or free ones without a match).
  std::uint16_t gcPort_ = 0, teamPort_ = 0;
  std::unique_ptr<PerfectVision> perfect_;  // cameras = perfect
  vision::VisionFrame detections_{};
  std::unique_ptr<dcmhost::AgentLibrary> library_;
  std::vector<std::unique_ptr<Robot>> robots_;
  std::optional<FrameClock> frameClock_;
  std::unique_ptr<std::ofstream> cameraTruth_;  // options_.cameraTruthPath
  std::size_t nextEvent_ = 0;
  std::vector<libagent::AgentStatus> endStatus_;  // as the scenario ended, before stop()
  rstime::Microseconds dcmNowUs_ = 0;
  std::uint64_t dcmCycles_ = 0, startupCycles_ = 0;
  bool started_ = false, stopped_ = false;
  rstime::Microseconds wallStartUs_ = 0, wallScenarioUs_ = 0, wallEndUs_ = 0;
  ObjectTruth ballStart_;
  rstime::Microseconds paceBaseUs_ = 0;  // real time
  std::uint64_t paceCycles_ = 0;
};

}  // namespace sim
