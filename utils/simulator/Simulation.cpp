#include "Simulation.hpp"

#include <signal.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "DcmHost.hpp"
#include "core/SystemCommandRunner.hpp"
#include "Match.hpp"
#include "PerfectVision.hpp"

namespace sim {

namespace {
constexpr rstime::Microseconds kCycleUs = 10'000;  // §3.1.1: the DCM's 10 ms cycle
// Before a runswift has control, a lockstep cycle waits only this long for it: it may not be
// running yet, and libagent needs the cycles to see it attach.
constexpr rstime::Microseconds kStartupWaitUs = 20'000;

// A process that is still running: not gone and not a zombie (a runswift started by hand from a
// test or a shell stays a zombie until its parent reaps it).
bool alive(pid_t pid) {
  if (pid <= 0 || ::kill(pid, 0) != 0) return false;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  std::getline(stat, text);
  const auto close = text.rfind(')');
  return close == std::string::npos || close + 2 >= text.size() || text[close + 2] != 'Z';
}

// The pid a `runswift = button` robot's start script recorded (0: none yet).
pid_t pidInFile(const std::string& path) {
  if (path.empty()) return 0;
  std::ifstream in(path);
  long pid = 0;
  return in >> pid && pid > 0 ? static_cast<pid_t>(pid) : 0;
}

std::string lastLines(const std::string& path, int n) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::string out;
  for (std::size_t i = lines.size() > static_cast<std::size_t>(n) ? lines.size() - n : 0; i < lines.size(); ++i)
    out += "    " + lines[i] + "\n";
  return out;
}
}  // namespace

struct Simulation::Robot {
  Robot(SimWorld& w, int i) : dcm(w, i) {}
  ScenarioRobot setup;
  SimDcm dcm;
  dcmhost::RecordingRunner runner;
  // runswift = button: libagent's own runner, the robot's, starting the image's script (§3.1.1).
  std::unique_ptr<libagent::SystemCommandRunner> systemRunner;
  bool held = false;  // button: held standing by the simulator until its runswift has control
  std::string pidFile;  // button: where the image's start-runswift records its runswift's pid
  libagent::Speaker speaker;
  libagent::Logger logger;
  dcmhost::AgentLibrary::AgentPtr agent;
  agentblock::BlockNames names;
  std::unique_ptr<RunswiftProcess> process;
  std::unique_ptr<CameraFeed> camera;
  bool everFallen = false;
  double minTorso = 1e9;
  ObjectTruth start;  // the true pose at t = 0
  double lastHeading = 0, turned = 0;  // rad; turned: the heading unwrapped, summed since t = 0
  std::optional<ObjectTruth> half;     // the true pose half-way through the scenario
  double turnedAtHalf = 0;
  std::int64_t halfUs = 0;
  // Start-up: this robot's runswift has control and its first command is through; its Agent
  // is not cycled (so its runswift waits, its state frozen) until every robot is this far, so
  // that each runswift begins the scenario in the same state whatever the others' start-up.
  bool parked = false;
};

namespace {
// Issue 20: a simulator that was killed (SIGKILL, a crash) leaves its blocks in /dev/shm
// (rs-sim-<pid>-r<i>-memory, sem.rs-sim-<pid>-r<i>-semaphore, rs-sim-<pid>-r<i>-camera), and
// with the default tag (its pid) no later simulator reuses the names. Each start removes those
// of simulators that are no longer running; named tags (--tag, tests) are left to their owner.
void removeStaleBlocks() {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/dev/shm", ec)) {
    std::string name = e.path().filename().string();
    const std::string prefix = name.rfind("sem.", 0) == 0 ? "sem.rs-sim-" : "rs-sim-";
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const std::size_t dash = rest.find('-');
    if (dash == 0 || dash == std::string::npos) continue;
    const std::string tag = rest.substr(0, dash);
    if (tag.find_first_not_of("0123456789") != std::string::npos || tag.size() > 9) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(tag));
    if (pid <= 0 || ::kill(pid, 0) == 0 || errno != ESRCH) continue;  // alive (or not ours to judge)
    std::filesystem::remove(e.path(), ec);
  }
}
// Two UDP ports no socket on this host holds now, different from each other (both are held
// until both are chosen). The kernel hands out ephemeral ports at random, so the next
// simulation's are others.
std::pair<std::uint16_t, std::uint16_t> freeUdpPorts() {
  int fds[2] = {-1, -1};
  std::uint16_t ports[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    fds[i] = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    if (fds[i] < 0 || ::bind(fds[i], reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
        ::getsockname(fds[i], reinterpret_cast<sockaddr*>(&a), &len) != 0) {
      const int err = errno;
      for (int fd : fds)
        if (fd >= 0) ::close(fd);
      throw std::runtime_error(std::string("simulator: no free UDP port for the GameController and team packets: ") +
                               std::strerror(err));
    }
    ports[i] = ntohs(a.sin_port);
  }
  for (int fd : fds) ::close(fd);
  return {ports[0], ports[1]};
}
}  // namespace

Simulation::Simulation(const SimConfig& config, Scenario scenario, SimulationOptions options)
    : config_(config), scenario_(std::move(scenario)), options_(std::move(options)) {
  config_.sensors.seed = scenario_.seed;
  config_.camera.seed = scenario_.seed;
  if (options_.tag.empty()) {
    options_.tag = std::to_string(::getpid());
    removeStaleBlocks();
  }
  if (scenario_.match && scenario_.robots.empty()) addMatchLineup(scenario_, config_.field);
  std::vector<RobotSetup> setups;
  for (const ScenarioRobot& r : scenario_.robots) {
    RobotSetup s;
    s.team = r.team;
    s.x = r.x;
    s.y = r.y;
    s.theta = r.headingDeg * M_PI / 180.0;
    setups.push_back(s);
  }
  world_ = std::make_unique<SimWorld>(config_, setups);
  world_->placeBall(scenario_.ballX, scenario_.ballY, scenario_.ballVx, scenario_.ballVy);
  // The GameController's and the team's ports: this simulation's own unless the scenario names
  // them. On the fixed 3838 and 13371 a tour running beside someone's match took that match's
  // GameController packets (its goal colours: the tour then localised at the mirrored spot)
  // and its robots' team packets as its team-mates'.
  const auto [freeGc, freeTeam] = freeUdpPorts();
  gcPort_ = freeGc;
  teamPort_ = freeTeam;
  if (scenario_.match) {
    MatchSetup& m = *scenario_.match;
    if (m.gcPort) gcPort_ = m.gcPort;
    if (m.teamPort) teamPort_ = m.teamPort;
    m.gcPort = gcPort_;
    m.teamPort = teamPort_;
    match_ = std::make_unique<Match>(m, config_.field, config_.ball.radius, scenario_);
  }
  if (scenario_.cameras && scenario_.cameraMode == CameraMode::Perfect)
    perfect_ = std::make_unique<PerfectVision>(config_.field, config_.ball.radius, PerfectVisionModel{}, scenario_.seed);
  library_ = std::make_unique<dcmhost::AgentLibrary>(options_.agentLibrary);
  dcmNowUs_ = options_.dcmStartUs;
  if (scenario_.cameras) frameClock_.emplace(config_.camera.fps);
  for (int i = 0; i < static_cast<int>(scenario_.robots.size()); ++i) {
    auto r = std::make_unique<Robot>(*world_, i);
    r->setup = scenario_.robots[static_cast<std::size_t>(i)];
    r->names = names(i);
    r->dcm.setNowUs(dcmNowUs_);
    r->dcm.setFrozen(true);
    const std::string who = "robot" + std::to_string(i);
    const bool verbose = options_.verbose;
    r->speaker = [who, verbose](std::string_view text) {
      if (verbose) std::printf("  %s says \"%.*s\"\n", who.c_str(), static_cast<int>(text.size()), text.data());
    };
    const bool echo = options_.echoAgentLog;
    r->logger = [who, echo](libagent::LogLevel level, std::string_view line) {
      if (echo || level == libagent::LogLevel::Error)
        std::fprintf(stderr, "  %s %.*s\n", who.c_str(), static_cast<int>(line.size()), line.data());
    };
    libagent::AgentConfig ac = options_.agent;
    ac.names = r->names;
    libagent::CommandRunner* runner = &r->runner;
    if (r->setup.runswift == RunswiftMode::Button) {
      // Issue 19: the robot's way. Three clicks with no runswift attached run start_runswift;
      // the other gestures' commands (NaoQi, init levels, halt) are the robot's, not this host's.
      const std::string dir = options_.runDir + "/robot" + std::to_string(i);
      r->pidFile = dir + "/runswift.pid";
      libagent::SystemCommandConfig c;
      c.startRunswift = buttonStartLine(options_.sourceDir + "/image/home/nao/bin/start-runswift",
                                        runswiftCommand(i), r->pidFile, dir + "/runswift.out");
      c.restartNaoqi = c.restartNetworking = c.flashChestBoard = c.halt = c.flashAll = "";
      r->systemRunner = std::make_unique<libagent::SystemCommandRunner>(c);
      runner = r->systemRunner.get();
    }
    r->agent = library_->create(r->dcm, *runner, r->speaker, r->logger, ac);
    if (scenario_.cameras)
      r->camera = std::make_unique<CameraFeed>(cameraName(i), config_.camera.width, config_.camera.height,
                                               scenario_.cameraMode == CameraMode::Both     ? CameraFeed::Mode::Both
                                               : scenario_.cameraMode == CameraMode::Perfect ? CameraFeed::Mode::Detections
                                                                                             : CameraFeed::Mode::Selected);
    robots_.push_back(std::move(r));
  }
}

Simulation::~Simulation() {
  try {
    stop();
  } catch (...) {
  }
}

agentblock::BlockNames Simulation::names(int robot) const {
  const std::string base = "/rs-sim-" + options_.tag + "-r" + std::to_string(robot);
  return {base + "-memory", base + "-semaphore"};
}

std::string Simulation::cameraName(int robot) const {
  return "/rs-sim-" + options_.tag + "-r" + std::to_string(robot) + "-camera";
}

std::vector<std::string> Simulation::runswiftCommand(int robot) const {
  const ScenarioRobot& r = scenario_.robots.at(static_cast<std::size_t>(robot));
  const agentblock::BlockNames n = names(robot);
  const std::string dir = options_.runDir + "/robot" + std::to_string(robot);
  std::vector<std::string> a = {options_.runswift,
                                "--config-dir", options_.sourceDir + "/config",
                                "--touch", "Agent", "--effector", "Agent",
                                "--agent.shm_name", n.shm, "--agent.sem_name", n.sem,
                                // a lockstep simulator may be slower than real time (cameras)
                                "--agent.timeout_ms", "30000",
                                // runswift runs on the DCM clock, the simulation's (utils/Clock.hpp)
                                "--motion.clock", "dcm",
                                "--player.number", std::to_string(r.player),
                                "--player.team", std::to_string(r.team == Team::Red ? scenario_.redTeam : scenario_.blueTeam),
                                "--motion.path", options_.sourceDir + "/config/pos",
                                "--debug.logpath", dir + "/log",
                                "--speech.output", "log"};
  // The GameController and team packets on this simulation's own ports (with or without a
  // match), so that two simulations or tests on one host do not hear each other.
  std::vector<std::pair<const char*, int>> net = {{"--gamecontroller.port", gcPort_},
                                                  {"--gamecontroller.returnport", gcPort_},
                                                  {"--transmitter.port", teamPort_}};
  if (scenario_.match) {
    net.emplace_back("--gamecontroller.version", scenario_.match->rules.gcVersion);
    net.emplace_back("--receiver.players", scenario_.match->rules.playersPerTeam);
  }
  for (const auto& [k, v] : net) {
    a.emplace_back(k);
    a.push_back(std::to_string(v));
  }
  if (!scenario_.realNetwork) {
    // Issue 22: nothing a simulated robot sends may leave this machine, and nothing from the
    // LAN may steer it. 127.255.255.255 reaches every process on this host (as 192.168.0.255
    // reaches every robot on the field); sockets bound to it hear only loopback broadcasts.
    for (const char* k : {"--transmitter.address", "--receiver.address", "--gamecontroller.address"}) {
      a.emplace_back(k);
      a.emplace_back("127.255.255.255");
    }
  }
  // Each simulated robot's Off-Nao stream on its own port, 10125 (§3.4.3) for robot 0, 10126
  // for robot 1, ..., so a desktop tool reaches every robot of a match (all on 127.0.0.1 by
  // runswift's default); one shared port left all but the first without a stream.
  a.emplace_back("--offnao.port");
  a.push_back(std::to_string(10125 + robot));
  // Localisation's field edge is the carpet's end: the simulated carpet's borders, not the
  // robot's defaults (the 2010 lab's 80 mm beside the side lines), or every field-edge
  // observation of a simulated robot is 600 mm off. A robot's own args may still override.
  a.emplace_back("--localisation.edge.lengthoffset");
  a.push_back(std::to_string(config_.field.borderLength));
  a.emplace_back("--localisation.edge.widthoffset");
  a.push_back(std::to_string(config_.field.borderWidth));
  // A sensor frame's joint angles are latency.sensor_ms older than its stamp here (SimDcm), so
  // that is the delay runswift's kinematics must look a frame's joints up with; the robot's
  // default (10 ms) is the realistic profile's, the ideal profile has none.
  a.emplace_back("--kinematics.joint_delay_ms");
  a.push_back(std::to_string(config_.latency.sensorMs));
  if (scenario_.cameras && scenario_.cameraMode == CameraMode::Perfect) {
    for (const char* s : {"--camera", "perfect", "--vision.sim_shm_name"}) a.emplace_back(s);
    a.push_back(cameraName(robot));
  } else if (scenario_.cameras) {
    for (const char* s : {"--camera", "sim", "--vision.sim_shm_name"}) a.emplace_back(s);
    a.push_back(cameraName(robot));
    a.emplace_back("--vision.colour_table");
    a.push_back(options_.sourceDir + "/config/vision/sim.ctable");
  } else {
    a.emplace_back("--camera");
    a.emplace_back("none");
  }
  if (scenario_.cameras) {
    // As agent.timeout_ms above: a lockstep simulator may go seconds without a frame (a loaded
    // machine, a sanitizer build: issue 23), which is not the simulator gone. Shutdown does not
    // wait for it (SimCamera asks the thread watcher's stop).
    a.emplace_back("--vision.sim_timeout_ms");
    a.emplace_back("30000");
  }
  // "{source}" in a scenario's args is the checkout the simulator runs from (--source-dir),
  // so a scenario can name the repository's behaviours/ or config/ wherever it is cloned.
  auto expand = [&](std::string s) {
    for (std::size_t at; (at = s.find("{source}")) != std::string::npos;) s.replace(at, 8, options_.sourceDir);
    return s;
  };
  for (const std::string& s : r.args) a.push_back(expand(s));
  for (const std::string& s : options_.runswiftArgs) a.push_back(expand(s));
  // A camera calibration sent from Off-Nao is saved on the simulated robot's own disk, its run
  // folder: by default it would land in the checkout's config/ (the host's name is the robot's)
  // and every later simulation on that host would read it back. A restart within this
  // simulation (a kill event) still finds it, as a robot would.
  const bool named = std::any_of(a.begin(), a.end(), [](const std::string& s) {
    return s.rfind("--kinematics.offsetsfile", 0) == 0;
  });
  if (!named) {
    a.emplace_back("--kinematics.offsetsfile");
    a.push_back(dir + "/camera-offsets.cfg");
  }
  return a;
}

libagent::AgentStatus Simulation::agentStatus(int robot) const {
  return robots_.at(static_cast<std::size_t>(robot))->agent->status();
}

pid_t Simulation::runswiftPid(int robot) const {
  const Robot& r = *robots_[static_cast<std::size_t>(robot)];
  if (r.process) return r.process->pid();
  return r.agent->status().runswiftPid;
}

void Simulation::killRunswift(int robot, int sig) {
  Robot& r = *robots_.at(static_cast<std::size_t>(robot));
  if (r.process) {
    r.process->signal(sig);
    if (sig == SIGKILL) r.process->waitFor(1000);  // reaped: lockstep stops waiting for it
  } else if (const pid_t pid = r.agent->status().runswiftPid; pid > 0) {
    ::kill(pid, sig);
  }
}

void Simulation::start() {
  if (started_) return;
  std::filesystem::create_directories(options_.runDir);
  wallStartUs_ = rstime::nowUs();
  for (int i = 0; i < robotCount(); ++i) {
    Robot& r = *robots_[static_cast<std::size_t>(i)];
    std::filesystem::create_directories(options_.runDir + "/robot" + std::to_string(i));
    if (r.setup.runswift == RunswiftMode::Start) {
      r.process = std::make_unique<RunswiftProcess>(runswiftCommand(i),
                                                    options_.runDir + "/robot" + std::to_string(i) + "/runswift.out");
      if (options_.verbose)
        std::printf("  robot%d: started runswift pid %d (output in %s)\n", i, r.process->pid(),
                    r.process->logPath().c_str());
    } else if (r.setup.runswift == RunswiftMode::Attach) {
      std::printf("  robot%d: waiting for a runswift started by hand, e.g.\n   ", i);
      for (const std::string& s : runswiftCommand(i)) std::printf(" %s", s.c_str());
      std::printf("\n");
    }
  }
  std::fflush(stdout);
  bool attach = false;
  for (const auto& r : robots_) attach |= r->setup.runswift == RunswiftMode::Attach;
  while (true) {
    bool ready = true;
    for (int i = 0; i < robotCount(); ++i) {
      Robot& r = *robots_[static_cast<std::size_t>(i)];
      if (r.setup.runswift == RunswiftMode::None || r.setup.runswift == RunswiftMode::Button) continue;
      if (r.process && !r.process->running())
        throw std::runtime_error("robot" + std::to_string(i) + ": runswift ended during start-up (" +
                                 r.process->describeStatus() + "); the end of " + r.process->logPath() + ":\n" +
                                 lastLines(r.process->logPath(), 15));
      if (r.agent->status().counters.commandsForwarded == 0) ready = false;
      else r.parked = true;
    }
    if (ready) break;
    if (options_.interrupted && *options_.interrupted) throw std::runtime_error("interrupted during start-up");
    const double limit = attach ? options_.attachTimeoutS : options_.startupTimeoutS;
    if (limit > 0 && (rstime::nowUs() - wallStartUs_) / 1e6 > limit) {
      std::string who;
      for (int i = 0; i < robotCount(); ++i)
        if (robots_[static_cast<std::size_t>(i)]->agent->status().counters.commandsForwarded == 0 &&
            robots_[static_cast<std::size_t>(i)]->setup.runswift != RunswiftMode::None &&
            robots_[static_cast<std::size_t>(i)]->setup.runswift != RunswiftMode::Button)
          who += " robot" + std::to_string(i);
      throw std::runtime_error("start-up: no command from the runswift of" + who + " after " +
                               std::to_string(limit) + " s (see the logs in " + options_.runDir + ")");
    }
    dcmCycle(false);
  }
  startupCycles_ = dcmCycles_;
  for (auto& r : robots_) {
    r->dcm.setFrozen(false);
    r->parked = false;
    r->held = r->setup.runswift == RunswiftMode::Button;
  }
  // The DCM clock is dcmNowUs_ now and world time 0, and both go on 10 ms a cycle: the file
  // says by how much they differ, so estimates compare with ground truth exactly.
  if (!options_.truthPath.empty()) world_->recordGroundTruth(options_.truthPath, dcmNowUs_ - world_->timeUs());
  if (!options_.cameraTruthPath.empty()) {
    cameraTruth_ = std::make_unique<std::ofstream>(options_.cameraTruthPath);
    if (!*cameraTruth_) throw std::runtime_error("cannot write the camera truth file " + options_.cameraTruthPath);
    *cameraTruth_ << "dcm_us,robot,camera,x_mm,y_mm,z_mm,pitch_rad,roll_rad,yaw_rad\n";
  }
  {
    const GroundTruthFrame f = world_->groundTruth();
    for (int i = 0; i < robotCount(); ++i) {
      Robot& r = *robots_[static_cast<std::size_t>(i)];
      r.start = f.objects.at(static_cast<std::size_t>(i));
      r.lastHeading = r.start.heading;
    }
    if (const ObjectTruth* ball = f.find("ball")) ballStart_ = *ball;
  }
  wallScenarioUs_ = rstime::nowUs();
  paceCycles_ = 0;  // real time: the scenario is paced from its own start
  started_ = true;
  if (options_.verbose)
    std::printf("  every runswift has control after %llu start-up cycles (%.2f s wall): t = 0\n",
                static_cast<unsigned long long>(startupCycles_), (wallScenarioUs_ - wallStartUs_) / 1e6);
  if (options_.verbose)
    std::printf("  GameController packets on UDP port %u, team packets on %u (gc_listener --port %u)\n", gcPort_,
                teamPort_, gcPort_);
}

void Simulation::dcmCycle(bool stepWorld) {
  if (scenario_.clock == ClockMode::RealTime) {
    // Paced from the last (re)start; a simulator that fell more than 100 ms behind (rendering,
    // a slow start-up) starts afresh rather than sprinting to catch up.
    if (paceCycles_ == 0) paceBaseUs_ = rstime::nowUs();
    const rstime::Microseconds due = paceBaseUs_ + static_cast<rstime::Microseconds>(paceCycles_) * kCycleUs;
    if (rstime::nowUs() > due + 100'000) {
      paceBaseUs_ = rstime::nowUs();
      paceCycles_ = 0;
    } else {
      rstime::sleepUntilUs(due);
    }
    ++paceCycles_;
  } else if (dcmCycles_ > 0) {
    for (int i = 0; i < robotCount(); ++i) {
      Robot& r = *robots_[static_cast<std::size_t>(i)];
      if (r.setup.runswift == RunswiftMode::None || r.parked) continue;
      // Its commands are there already (most robots most cycles: they came while the simulator
      // waited for an earlier one): the wait below would return at once whatever its timeout,
      // so the checks that choose the timeout (a waitpid, libagent's lock test: system calls,
      // 1.4 % of a perfect-perception match's simulator thread) are not made.
      if (r.agent->waitForCommands(0)) continue;
      if (r.process && !r.process->running()) continue;  // nobody to wait for
      // A button robot is waited for from the moment its start script has run (the clicks).
      if (r.setup.runswift == RunswiftMode::Button && !alive(r.agent->status().runswiftPid) &&
          !alive(pidInFile(r.pidFile)))
        continue;
      const libagent::AgentStatus s = r.agent->status();
      const bool inControl = s.mode == libagent::AgentMode::Runswift && s.runswiftPid > 0 &&
                             (r.process || alive(s.runswiftPid));
      // A button robot's runswift that the clicks started but that has no control yet is waited
      // for as at start-up (its boot takes wall time), so its control comes at the same
      // simulated time on a fast machine and on a slow one.
      const bool booting = r.setup.runswift == RunswiftMode::Button && !inControl && alive(pidInFile(r.pidFile));
      r.agent->waitForCommands((inControl || booting) && !stopped_ ? options_.lockstepTimeoutUs : kStartupWaitUs);
    }
  }
  // A `runswift = button` robot has no runswift until its chest is clicked, and libagent keeps
  // a robot without one limp (§3.1.1): the simulator holds it in its placed stand meanwhile, its
  // DCM frozen, as every robot is held during start-up, until its runswift is in control and
  // its commands are through (issue 19).
  for (int i = 0; i < robotCount(); ++i) {
    Robot& r = *robots_[static_cast<std::size_t>(i)];
    if (!r.held) continue;
    const libagent::AgentStatus s = r.agent->status();
    if (s.mode == libagent::AgentMode::Runswift && alive(s.runswiftPid) && s.counters.commandsForwarded > 0) {
      r.held = false;
      r.dcm.setFrozen(false);
      if (options_.verbose)
        std::printf("  t = %.2f s: robot%d's runswift (pid %d, started by libagent) has control\n",
                    world_->timeUs() / 1e6, i, s.runswiftPid);
      continue;
    }
    r.dcm.setFrozen(true);
    world_->command(i, standPose(1.0f));
  }
  for (auto& r : robots_) {
    if (r->parked) continue;
    r->dcm.setNowUs(dcmNowUs_);
    r->agent->preCycle();
  }
  if (stepWorld) {
    applyEvents();
    world_->step10ms();
    if (match_ && started_) match_->cycle(*world_, world_->timeUs() / 1e6);
    for (int i = 0; i < robotCount(); ++i) {
      Robot& r = *robots_[static_cast<std::size_t>(i)];
      r.everFallen |= world_->fallen(i);
      r.minTorso = std::min(r.minTorso, world_->torsoHeight(i));
      const double heading = world_->heading(i);
      if (started_) r.turned += std::remainder(heading - r.lastHeading, 2 * M_PI);
      r.lastHeading = heading;
      if (started_ && !r.half && world_->timeUs() * 2 >= static_cast<std::int64_t>(scenario_.duration * 1e6)) {
        r.half = world_->robotTruth(i);  // once
        r.turnedAtHalf = r.turned;
        r.halfUs = world_->timeUs();
      }
    }
  }
  dcmNowUs_ += kCycleUs;
  ++dcmCycles_;
  for (auto& r : robots_) {
    if (r->parked) continue;
    r->dcm.setNowUs(dcmNowUs_);
    r->agent->postCycle();
  }
  renderCameras();
}

void Simulation::cycle() {
  if (!started_) throw std::logic_error("Simulation::cycle before start()");
  dcmCycle(true);
}

void Simulation::applyEvents() {
  const auto& ev = scenario_.events;
  while (nextEvent_ < ev.size() && std::llround(ev[nextEvent_].at * 1e6) <= world_->timeUs()) {
    const ScenarioEvent& e = ev[nextEvent_++];
    switch (e.kind) {
      case ScenarioEvent::Kind::Ball: world_->placeBall(e.x, e.y, e.vx, e.vy); break;
      case ScenarioEvent::Kind::Press: world_->pressButton(e.robot, e.button, e.seconds); break;
      case ScenarioEvent::Kind::Push: world_->push(e.robot, e.impulse); break;
      case ScenarioEvent::Kind::Kill: killRunswift(e.robot, SIGKILL); break;
      case ScenarioEvent::Kind::Term: killRunswift(e.robot, SIGTERM); break;
      case ScenarioEvent::Kind::Lift: world_->liftRobot(e.robot, e.x, e.y); break;
      case ScenarioEvent::Kind::Place:
        world_->placeRobot(e.robot, e.x, e.y, e.headingDeg * M_PI / 180.0, standPose(1.0f));
        break;
      case ScenarioEvent::Kind::Limp: {
        robots_[static_cast<std::size_t>(e.robot)]->dcm.setLimp(true);
        JointValues limp;
        limp.angles = world_->sensors(e.robot).jointAngles;
        limp.stiffnesses.fill(0.0f);
        world_->command(e.robot, limp);
        break;
      }
    }
    if (!options_.verbose) continue;
    if (e.kind == ScenarioEvent::Kind::Ball)  // the one event for no robot
      std::printf("  t = %.2f s: event at line %d: the ball to (%.0f, %.0f) mm at (%.0f, %.0f) mm/s\n",
                  world_->timeUs() / 1e6, e.line, e.x, e.y, e.vx, e.vy);
    else
      std::printf("  t = %.2f s: event at line %d for robot%d\n", world_->timeUs() / 1e6, e.line, e.robot);
  }
}

// One row per rendered frame, on the DCM clock the frame carries: the camera centre in the field
// (mm) and its optical axis's pitch below the horizontal, its roll about that axis (+: the
// image's left side up) and its yaw (rad), the frame runswift's CameraGeometry uses (x optical
// axis, y left, z up; MuJoCo's columns are right, up, backward).
void Simulation::writeCameraTruth(int robot, int camera) {
  const CameraPose p = world_->cameraPose(robot, camera == 0 ? Camera::Top : Camera::Bottom);
  const Mat3& m = p.rotation;  // row-major
  const double axis[3] = {-m[2], -m[5], -m[8]}, left[3] = {-m[0], -m[3], -m[6]}, up[3] = {m[1], m[4], m[7]};
  char line[256];
  std::snprintf(line, sizeof line, "%lld,%d,%d,%.1f,%.1f,%.1f,%.6f,%.6f,%.6f\n", static_cast<long long>(dcmNowUs_),
                robot, camera, 1000 * p.position[0], 1000 * p.position[1], 1000 * p.position[2],
                -std::asin(std::clamp(axis[2], -1.0, 1.0)), std::atan2(left[2], up[2]), std::atan2(axis[1], axis[0]));
  *cameraTruth_ << line;
}

void Simulation::renderCameras() {
  if (!frameClock_ || !frameClock_->due(dcmNowUs_)) return;
  for (int i = 0; i < robotCount(); ++i) {
    Robot& r = *robots_[static_cast<std::size_t>(i)];
    if (perfect_) {  // no pixels: what vision would report for the selected camera
      perfect_->detect(*world_, i, r.camera->selected() == 0 ? Camera::Top : Camera::Bottom, detections_);
      detections_.timestampUs = dcmNowUs_;
      r.camera->publishDetections(detections_, dcmNowUs_);
      continue;
    }
    for (int k = 0; k < 2; ++k) {
      // Selected: only the camera runswift chose (the V3 streams one at a time).
      if (r.camera->mode() == CameraFeed::Mode::Selected && k != r.camera->selected()) continue;
      YuvFrame f = world_->render(i, k == 0 ? Camera::Top : Camera::Bottom);
      f.timestampUs = dcmNowUs_;  // the DCM clock runswift's sensor frames carry
      if (cameraTruth_) writeCameraTruth(i, k);
      r.camera->publish(k, f);
    }
  }
}

SimulationSummary Simulation::run() {
  start();
  const auto cycles = static_cast<std::int64_t>(std::llround(scenario_.duration * 100));
  for (std::int64_t c = 0; c < cycles; ++c) {
    if (options_.interrupted && *options_.interrupted) {
      if (options_.verbose) std::printf("  interrupted at t = %.2f s\n", world_->timeUs() / 1e6);
      break;
    }
    cycle();
    if (match_ && match_->finished()) break;
  }
  wallEndUs_ = rstime::nowUs();
  stop();
  return summary();
}

void Simulation::stop() {
  if (stopped_) return;
  stopped_ = true;
  if (!wallEndUs_) wallEndUs_ = rstime::nowUs();
  for (const auto& r : robots_) endStatus_.push_back(r->agent->status());
  bool any = false;
  std::vector<pid_t> attached(robots_.size(), 0);
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Robot& r = *robots_[i];
    if (r.process && r.process->running()) {
      r.process->signal(SIGTERM);
      any = true;
    } else if (r.setup.runswift == RunswiftMode::Attach || r.setup.runswift == RunswiftMode::Button) {
      // Started by hand (or by libagent on the chest button), but ours to stop too (issue 4:
      // "stops them all when it ends").
      pid_t pid = r.agent->status().runswiftPid;
      if (!alive(pid)) pid = pidInFile(r.pidFile);  // started by the button, not attached (yet)
      if (alive(pid) && ::kill(pid, SIGTERM) == 0) {
        attached[i] = pid;
        any = true;
      }
    }
  }
  auto anyLeft = [&] {
    bool left = false;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      left |= robots_[i]->process && robots_[i]->process->running();
      left |= alive(attached[i]);
    }
    return left;
  };
  // Keep the DCM cycling (world frozen) so the runswifts' Motion threads see frames and end.
  const rstime::Microseconds until = rstime::nowUs() + static_cast<rstime::Microseconds>(options_.stopTimeoutS * 1e6);
  for (auto& r : robots_) r->dcm.setFrozen(true);
  while (any && rstime::nowUs() < until) {
    any = anyLeft();
    if (any) dcmCycle(false);
  }
  for (std::size_t i = 0; i < robots_.size(); ++i)
    if (alive(attached[i]))
      std::fprintf(stderr, "simulator: the attached runswift pid %d did not end within %.0f s of SIGTERM\n",
                   attached[i], options_.stopTimeoutS);
  for (auto& r : robots_)
    if (r->process && r->process->running()) {
      std::fprintf(stderr, "simulator: runswift pid %d did not end within %.0f s of SIGTERM: SIGKILL\n",
                   r->process->pid(), options_.stopTimeoutS);
      r->process->signal(SIGKILL);
      r->process->waitFor(2000);
    }
}

SimulationSummary Simulation::summary() const {
  SimulationSummary s;
  s.simulatedSeconds = world_->timeUs() / 1e6;
  const rstime::Microseconds end = wallEndUs_ ? wallEndUs_ : rstime::nowUs();
  s.wallSeconds = started_ ? (end - wallScenarioUs_) / 1e6 : 0;
  s.startupWallSeconds = started_ ? (wallScenarioUs_ - wallStartUs_) / 1e6 : 0;
  s.startupCycles = startupCycles_;
  const GroundTruthFrame truth = world_->groundTruth();  // kept: rs.end and s.ballEnd are copied from it
  for (int i = 0; i < robotCount(); ++i) {
    const Robot& r = *robots_[static_cast<std::size_t>(i)];
    RobotSummary rs;
    rs.status = endStatus_.empty() ? r.agent->status() : endStatus_[static_cast<std::size_t>(i)];
    rs.fallen = world_->fallen(i);
    rs.everFallen = r.everFallen;
    rs.minTorsoHeight = r.minTorso > 1e8 ? world_->torsoHeight(i) : r.minTorso;
    rs.finalTorsoHeight = world_->torsoHeight(i);
    rs.start = r.start;
    rs.end = truth.objects.at(static_cast<std::size_t>(i));
    rs.turned = r.turned;
    if (r.half) {
      rs.secondHalfMoved = std::hypot(rs.end.x - r.half->x, rs.end.y - r.half->y);
      rs.secondHalfTurned = r.turned - r.turnedAtHalf;
      rs.secondHalfSeconds = s.simulatedSeconds - r.halfUs / 1e6;
    }
    rs.cameraFrames = r.camera ? r.camera->published() : 0;
    if (r.process) rs.runswift = r.process->describeStatus();
    else if (r.setup.runswift == RunswiftMode::Attach) rs.runswift = "attached";
    else if (r.setup.runswift == RunswiftMode::Button)
      rs.runswift = rs.status.runswiftPid > 0 ? "started by libagent (chest button), pid " +
                                                    std::to_string(rs.status.runswiftPid)
                                              : "never started (no three clicks)";
    else rs.runswift = "none";
    s.robots.push_back(rs);
  }
  s.ballStart = ballStart_;
  s.ballEnd = truth.at("ball");
  return s;
}

}  // namespace sim
