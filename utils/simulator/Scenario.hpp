// Scenario files (issue 4, "Running it"): which robots, their teams, player numbers and start
// poses, where the ball is, what happens when (button presses, pushes, a runswift killed), how
// long it runs and on which clock. Files live under config/simulator/scenarios/.
//
//   # comments start with '#' (also after a value)
//   [scenario]
//   duration = 10          # simulated seconds (> 0)
//   clock = lockstep       # lockstep | realtime
//   cameras = off          # off | on | both | perfect, into each robot's SimCamera block at camera.fps:
//                          # on: render only the camera each runswift selected (the Nao V3 streams one);
//                          # both: render both cameras every frame time;
//                          # perfect: no rendering; detections from ground truth (PerfectVision.hpp)
//   seed = 1               # sensor and camera noise
//   red_team = 19          # team numbers given to runswift (player.team)
//   blue_team = 20
//
//   [robot]                # one section per robot, indices 0, 1, ... in file order
//   team = red             # red | blue
//   player = 2             # 1..4 (§3.5: player.number)
//   pose = -1500 0 0       # x mm, y mm, heading degrees (field frame, +x to the yellow goal)
//   runswift = start       # start: the simulator runs build/robot/runswift; attach: one started
//                          # by hand (see `simulator --help`); none: libagent alone, limp;
//                          # button: not started: three chest clicks make libagent start it
//                          # through the robot image's script (§3.1.1, §6.13; issue 19)
//   args = --default.body STAND    # extra runswift arguments (start only), split at spaces
//
//   [ball]
//   position = 0 0         # mm
//   velocity = 0 0         # mm/s
//
//   [events]               # one per line: TIME(s) WHAT ROBOT ...
//   2.0 press 0 chest 0.1  # hold a button (chest, lfoot_left, lfoot_right, rfoot_left, rfoot_right) for s
//   3.0 push 0 4 0         # impulse IX IY [IZ] in N s, world frame
//   5.0 kill 0             # SIGKILL robot 0's runswift (libagent's safety sit takes over)
//   5.0 term 0             # SIGTERM it (runswift shuts down cleanly)
//   6.0 limp 0             # every joint of the robot to stiffness 0 from now on (as if hardware failed)
//   4.0 lift 0 -1000 500   # pick the robot up and hold it in the air at X Y mm (a referee, a kidnap)
//   6.0 place 0 1000 500 90   # put it down standing at X Y mm, heading degrees
//   8.0 ball -1200 0 -1500 300  # the ball to X Y mm, rolling with VX VY mm/s (a shot; no robot)
//
// Every error names the file and line: "stand.scn:7: unknown key 'duraton' in [scenario]".
#pragma once

#include <stdexcept>
#include <optional>
#include <string>
#include <vector>

#include "MatchSetup.hpp"
#include "Pose.hpp"
#include "RobotXml.hpp"
#include "SimWorld.hpp"

namespace sim {

enum class ClockMode { Lockstep, RealTime };
// Button: libagent starts runswift on three chest clicks as on the robot, through its real
// SystemCommandRunner and image/home/nao/bin/start-runswift (Simulation.cpp). Until that runswift
// has control the simulator holds the robot in its placed stand, as it holds every robot during
// start-up, so a scenario shows the start, not a limp robot falling.
enum class RunswiftMode { Start, Attach, None, Button };
// What a robot's camera block carries (cameras = on | both | perfect).
enum class CameraMode { Selected, Both, Perfect };

struct ScenarioRobot {
  Team team = Team::Red;
  int player = 2;
  double x = 0, y = 0, headingDeg = 0;
  RunswiftMode runswift = RunswiftMode::Start;
  std::vector<std::string> args;
  int line = 0;
};

struct ScenarioEvent {
  enum class Kind { Press, Push, Kill, Term, Limp, Lift, Place, Ball };
  double at = 0;  // s of simulated time
  Kind kind = Kind::Press;
  int robot = 0;
  Button button = Button::Chest;
  double seconds = 0;  // press
  Vec3 impulse{};      // push
  double x = 0, y = 0, headingDeg = 0;  // lift (x, y), place (x, y, heading), ball (x, y): mm, degrees
  double vx = 0, vy = 0;                // ball: mm/s
  int line = 0;
};

// The runswift options that choose where packets go and come from (network = loopback sets them).
inline constexpr const char* kNetworkKeys[] = {"transmitter.address", "receiver.address",
                                               "gamecontroller.address", "network.field"};

// The longest run a scenario or --duration may ask for: 11.5 simulated days (its cycle count
// must fit an int64 with room to spare).
inline constexpr double kMaxDurationS = 1e6;

struct Scenario {
  std::string path;
  double duration = 10;
  ClockMode clock = ClockMode::Lockstep;
  bool cameras = false;  // a camera block per robot, of cameraMode
  CameraMode cameraMode = CameraMode::Selected;
  unsigned seed = 1;
  // network = loopback (default): the simulator gives every runswift loopback addresses for team
  // packets and the GameController, and refuses robot args that set them. network = real: the
  // robots' args choose (runswift's own defaults are loopback too, unless network.field=true).
  bool realNetwork = false;
  // [match]: a whole SPL match refereed by the simulator (Match.hpp); without [robot] sections
  // its robots are the line-up of both teams (addMatchLineup).
  std::optional<MatchSetup> match;
  int redTeam = 19, blueTeam = 20;
  std::vector<ScenarioRobot> robots;
  double ballX = 0, ballY = 0, ballVx = 0, ballVy = 0;
  std::vector<ScenarioEvent> events;  // sorted by time (stable: file order within a time)
};

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws ScenarioError "<path>:<line>: what" (or "<path>: what" for the whole file).
Scenario loadScenario(const std::string& path);
Scenario parseScenario(const std::string& text, const std::string& path);

const char* name(ClockMode c);
const char* name(RunswiftMode m);
const char* name(CameraMode m);
// "off", "on", "both" or "perfect" into the scenario; false for any other word.
bool setCameras(Scenario& s, const std::string& word);

}  // namespace sim
